#include "sim/render.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <png.h>

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

namespace limbmpc::sim {
namespace {

// An OpenGL context without a window: EGL's surfaceless platform on Mesa.
class OffscreenContext {
 public:
  OffscreenContext() {
    auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_display == nullptr) throw std::runtime_error("render: EGL lacks eglGetPlatformDisplayEXT");
    display_ = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, &major, &minor))
      throw std::runtime_error("render: cannot initialise EGL's surfaceless display (is Mesa installed?)");
    const EGLint attributes[] = {EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                 EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8, EGL_COLOR_BUFFER_TYPE, EGL_RGB_BUFFER,
                                 EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config;
    EGLint count = 0;
    if (!eglChooseConfig(display_, attributes, &config, 1, &count) || count < 1)
      throw std::runtime_error("render: no suitable EGL configuration");
    eglBindAPI(EGL_OPENGL_API);
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, nullptr);
    if (context_ == EGL_NO_CONTEXT || !eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw std::runtime_error("render: cannot make an OpenGL context current");
  }
  ~OffscreenContext() {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

void write_png(const std::string& path, int width, int height, const std::vector<unsigned char>& rgb) {
  const std::string partial = path + ".partial";
  FILE* file = std::fopen(partial.c_str(), "wb");
  if (file == nullptr) throw std::runtime_error("render: cannot write " + path);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(file);
    std::remove(partial.c_str());
    throw std::runtime_error("render: libpng failed writing " + path);
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  // OpenGL's rows run bottom to top.
  for (int row = height - 1; row >= 0; --row)
    png_write_row(png, const_cast<png_bytep>(rgb.data() + static_cast<std::size_t>(row) * width * 3));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(file);
  if (std::rename(partial.c_str(), path.c_str()) != 0) throw std::runtime_error("render: cannot rename to " + path);
}

}  // namespace

void render_png(const mjModel* m, mjData* d, const std::string& path, const RenderOptions& options) {
  OffscreenContext gl;
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext context;
  mjv_defaultScene(&scene);
  mjv_defaultCamera(&camera);
  mjv_defaultOption(&option);
  mjr_defaultContext(&context);
  if (!options.camera.empty()) {
    const int id = mj_name2id(m, mjOBJ_CAMERA, options.camera.c_str());
    if (id < 0) throw std::runtime_error("render: the scene has no camera '" + options.camera + "'");
    camera.type = mjCAMERA_FIXED;
    camera.fixedcamid = id;
  }
  if (options.contact_forces) {
    option.flags[mjVIS_CONTACTPOINT] = 1;
    option.flags[mjVIS_CONTACTFORCE] = 1;
  }
  mjv_makeScene(m, &scene, 2000);
  mjr_makeContext(m, &context, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &context);
  const int width = std::min(options.width, context.offWidth), height = std::min(options.height, context.offHeight);
  const mjrRect viewport = {0, 0, width, height};
  mj_forward(m, d);
  mjv_updateScene(m, d, &option, nullptr, &camera, mjCAT_ALL, &scene);
  for (int i = 0; i < scene.ngeom; ++i) {
    mjvGeom& g = scene.geoms[i];
    if (g.objtype != mjOBJ_GEOM) continue;
    for (int id : options.translucent_geoms)
      if (g.objid == id) g.rgba[3] = 0.45f;
  }
  mjr_render(viewport, &scene, &context);
  std::vector<unsigned char> rgb(static_cast<std::size_t>(width) * height * 3);
  mjr_readPixels(rgb.data(), nullptr, viewport, &context);
  mjr_freeContext(&context);
  mjv_freeScene(&scene);
  write_png(path, width, height, rgb);
}

}  // namespace limbmpc::sim
