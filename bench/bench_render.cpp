// Rendering benchmark: what one off-screen video frame costs, stage by stage
// (the scene: MuJoCo's update and OpenGL drawing; the caption; read-back), for each
// quality preset, on states recorded from a short trial.
//
//   build/bench/bench_render [--frames N] [--width W --height H]
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "experiment/protocol/replay.hpp"
#include "sim/render_frames.hpp"

using namespace limbmpc;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// CPU seconds of every thread of this process (llvmpipe renders on several).
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 60, width = 1280, height = 720;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--frames") frames = std::atoi(argv[i + 1]);
    if (a == "--width") width = std::atoi(argv[i + 1]);
    if (a == "--height") height = std::atoi(argv[i + 1]);
  }
  const sim::Scene scene = sim::Scene::load(sim::default_scene_path());
  const experiment::Config config =
      experiment::parse_config("", "<bench>", {"protocol.goal=[0.3,0.0]", "protocol.hold_time=0.5"});
  experiment::FrameRecorder recorder(scene, 0.1);
  experiment::TrialHooks hooks;
  hooks.observer = &recorder;
  const experiment::TrialResult result = experiment::run_trial(scene, config, hooks);
  const experiment::TrialRecording r = recorder.finish(result.metrics.simulated_time);
  const std::vector<double> goal = experiment::goal_qpos(scene, config);

  std::printf("%d frames of %dx%d, states from a %.1f s trial; ms per frame\n", frames, width, height,
              result.metrics.simulated_time);
  std::printf("%-34s %9s %9s %9s %9s %9s\n", "preset", "scene", "caption", "read", "total", "cpu");
  struct Preset {
    const char* name;
    int samples, shadow_lights, shadow_size;
  };
  for (const Preset& p : {Preset{"fast (no shadows, no MSAA)", 0, 0, 1024},
                          Preset{"shadows (1 light, 1024, no MSAA)", 0, 1, 1024},
                          Preset{"1 shadow 1024, 4x MSAA", 4, 1, 1024},
                          Preset{"high (all shadows 4096, 4x MSAA)", 4, -1, 0}}) {
    sim::ViewOptions v;
    v.samples = p.samples;
    v.shadow_lights = p.shadow_lights;
    v.shadow_size = p.shadow_size;
    sim::FrameRenderer renderer(scene.model(), width, height, v);
    sim::SceneView& view = renderer.view();
    view.set_ghost(goal.data(), scene.ids().limb_visual_geoms, {0.55f, 0.75f, 1.0f, 0.3f});
    sim::Overlay overlay;
    overlay.labels = "Time\nPhase\nThigh\nShank\nKnee\nThigh paddle\nShank paddle";
    overlay.values = "12.00 s of 30.00\nlift\n0.412 rad\n0.101 rad\n-0.311 rad\n85.2 N\n68.1 N";
    overlay.title = "trial\nghost: the goal\narrows: paddle forces";
    double draw = 0, caption = 0, read = 0, cpu = 0;
    std::vector<unsigned char> rgb(static_cast<std::size_t>(width) * height * 3);
    const mjrRect port{0, 0, width, height};
    for (int k = 0; k < frames + 1; ++k) {
      const auto t0 = Clock::now();
      const double c0 = cpu_seconds();
      sim::Overlay none;  // caption timed apart below
      none.arrows = overlay.arrows;
      view.draw(port, r.qpos_at(static_cast<std::size_t>(k) % r.size()), none);
      mjr_finish();  // OpenGL is asynchronous: wait, so that each stage is timed alone
      const double d = since(t0);
      const auto t1 = Clock::now();
      mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, port, overlay.labels.c_str(), overlay.values.c_str(),
                  &view.context());
      mjr_overlay(mjFONT_NORMAL, mjGRID_TOPRIGHT, port, overlay.title.c_str(), nullptr, &view.context());
      mjr_finish();
      const double c = since(t1);
      const auto t2 = Clock::now();
      mjr_readPixels(rgb.data(), nullptr, port, &view.context());
      const double rd = since(t2);
      if (k == 0) continue;  // warm-up
      cpu += cpu_seconds() - c0;
      draw += d;
      caption += c;
      read += rd;
    }
    const double n = frames / 1e3;
    std::printf("%-34s %9.2f %9.2f %9.2f %9.2f %9.2f\n", p.name, draw / n, caption / n, read / n,
                (draw + caption + read) / n, cpu / n);
  }
  return 0;
}
