// limbmpc view: a stored trial in a window (GLFW), re-simulated from its
// trial.yaml (checked against its steps.csv) into an in-memory state log
// that the window plays, pauses, speeds up and scrubs through.
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/trial_frames.hpp"
#include "experiment/config/scene_source.hpp"
#include "sim/render_viewer.hpp"

namespace limbmpc::cli {
namespace {

constexpr double kInterval = 0.005;  // s: smooth even in slow motion, a few MB for a long trial

struct ViewCommandOptions {
  std::string trial;
  sim::ViewerOptions viewer;
  Look look;
};

int run_view(const ViewCommandOptions& opt) {
  const experiment::TrialFolder folder = experiment::read_trial_folder(opt.trial);
  sim::require_display();  // before the re-simulation, not after
  const sim::Scene scene = experiment::load_scene(folder.config);
  const experiment::Replay replay = experiment::replay_trial(scene, folder, kInterval);
  const experiment::TrialRecording& r = replay.recording;
  std::cerr << "re-simulated " << folder.id << " (" << r.simulated_time << " s) in " << replay.wall_seconds
            << " s: it matches its steps.csv\n";

  CaptionContext caption{folder.id, folder.config.protocol.goal,
                         r.simulated_time, 1.0, &experiment::limb_description(folder.config),
                         experiment::paddle_names(folder.config)};
  sim::ViewerFrames frames;
  frames.count = r.size();
  frames.interval = r.interval;
  frames.frame = [&](std::size_t k, sim::Overlay& overlay) {
    overlay = frame_overlay(r.frames[k], caption);
    return r.qpos_at(k);
  };
  for (std::size_t k = 0; k < r.size(); ++k)
    if (k == 0 || r.frames[k].phase != r.frames[k - 1].phase)
      frames.marks.push_back({static_cast<double>(k) * r.interval, phase_colour(r.frames[k].phase)});
  sim::ViewerOptions viewer = opt.viewer;
  viewer.title = "limbmpc view: " + folder.id;
  std::vector<std::size_t> shown;
  for (std::size_t k = 0; k < r.size(); k += 20) shown.push_back(k);
  sim::run_viewer(scene.model(), view_options(opt.look, viewer.height), frames, viewer, [&](sim::SceneView& view) {
    prepare_view(view, opt.look, scene, folder.config, r, shown, double(viewer.width) / viewer.height);
  });
  return kExitOk;
}

}  // namespace

Command add_view_command(CLI::App& app) {
  auto opt = std::make_shared<ViewCommandOptions>();
  sim::ViewerOptions& v = opt->viewer;
  CLI::App* sub = app.add_subcommand("view", "Replay a stored trial in a window: play, pause, speed, scrub");
  sub->add_option("trial", opt->trial, "A trial folder: RUN/trials/ID, or a `limbmpc trial --out` folder")
      ->required();
  sub->add_option("--speed", v.speed, "Playback speed to start with (default 1)")->check(CLI::Range(0.0625, 64.0));
  sub->add_option("--start", v.start, "Trial time to start at, s (default 0)")->check(CLI::Range(0.0, 1e6));
  sub->add_flag("--paused", v.paused, "Start paused");
  sub->add_option("--width", v.width, "Window width (default 1280)")->check(CLI::Range(64, 7680));
  sub->add_option("--height", v.height, "Window height (default 720)")->check(CLI::Range(64, 4320));
  add_look_options(sub, opt->look);
  sub->add_option("--quit-after", v.quit_after, "Close by itself after this many seconds (for scripts and tests)")
      ->check(CLI::Range(0.0, 86400.0));
  sub->add_option("--screenshot", v.screenshot, "On closing, save the window's last frame to this PNG");
  sub->footer(std::string("Keys:\n") +
              "  Space play/pause, Left/Right 1 s (Shift: 10 s), comma/period one frame, Up/Down speed x2 and /2,\n"
              "  1 speed x1, Home/End, Tab fixed/free camera, Backspace reset camera, H help, Esc or Q quit.\n"
              "Mouse: click or drag the timeline to scrub; drag to rotate (left) or move (right), scroll to zoom.\n"
              "Needs a display (X11; under a headless machine: xvfb-run limbmpc view ...).\n"
              "Exit status: 0 closed, 1 no window could be opened, 2 bad input (as for limbmpc video).");
  return {sub, [opt] { return run_view(*opt); }};
}

}  // namespace limbmpc::cli
