// limbmpc built without GLFW (libglfw3-dev was not installed when it was
// configured): no window can be opened, and `limbmpc view` says why and what
// to do before it does any work. Off-screen rendering (render, filmstrip,
// video) needs no window library and is unaffected.
#include <stdexcept>

#include "sim/render_viewer.hpp"

namespace limbmpc::sim {
namespace {

[[noreturn]] void no_window_library() {
  throw std::runtime_error(
      "view: this limbmpc was built without GLFW, so it cannot open a window: install it "
      "(Debian: apt-get install libglfw3-dev; scripts/test.sh does) and rebuild (cmake --build build). "
      "limbmpc video and filmstrip need no window.");
}

}  // namespace

void require_display() { no_window_library(); }

void run_viewer(const mjModel*, const ViewOptions&, const ViewerFrames&, const ViewerOptions&,
                const std::function<void(SceneView&)>&) {
  no_window_library();
}

}  // namespace limbmpc::sim
