// limbmpc trial: one lift-hold-lower trial in MuJoCo; writes trial.yaml,
// steps.csv, summary.json and timing.csv, prints the summary, and with
// --video renders the run as it happens (no second simulation).
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/commands.hpp"
#include "cli/trial_frames.hpp"
#include "common/atomic_file.hpp"
#include "experiment/config/scene_source.hpp"
#include "experiment/config/config_dump.hpp"
#include "experiment/protocol/replay.hpp"
#include "experiment/sweep/run_folder.hpp"
#include "experiment/protocol/trial.hpp"
#include "experiment/protocol/trial_output.hpp"
#include "sim/render_video.hpp"

namespace limbmpc::cli {
namespace {

struct TrialOptions {
  std::string config;
  std::vector<std::string> with;  // config files laid over it, in order
  std::vector<std::string> set;
  std::string out;
  std::string video;
  VideoSettings video_settings;
};

int run_trial_command(const TrialOptions& opt) {
  const experiment::Config config = experiment::load_layered_config(opt.config, opt.with, opt.set);
  experiment::check_out_is_a_folder(opt.out);  // before the trial runs, not after
  if (!opt.video.empty()) {
    check_video_output(opt.video, opt.video_settings);
    sim::find_ffmpeg();
  }
  const sim::Scene scene = experiment::load_scene(config);
  std::optional<experiment::FrameRecorder> recorder;
  experiment::TrialHooks hooks;
  if (!opt.video.empty()) {
    const double expected = 2.0 * (experiment::allowed_time(config.protocol) + config.protocol.hold_time);
    hooks.observer = &recorder.emplace(scene, opt.video_settings.interval(), expected);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const experiment::TrialResult result = experiment::run_trial(scene, config, hooks);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // trial.yaml first: with it the folder can be re-simulated (limbmpc video, view).
  const experiment::TrialMeta meta = experiment::write_trial_folder(opt.out, config, result);
  std::ifstream summary(std::filesystem::path(opt.out) / "summary.json");
  std::cout << summary.rdbuf();
  const int status = result.metrics.success ? kExitOk : kExitFailure;
  if (!recorder) return status;
  experiment::TrialRecording recording;
  try {
    recording = recorder->finish(result.metrics.simulated_time);
  } catch (const experiment::TrialFolderError& e) {
    std::cerr << "limbmpc: no video: " << e.what() << '\n';
    return kExitFailure;
  }
  const CaptionContext caption{meta.identity.id, config.protocol.goal, recording.simulated_time,
                               opt.video_settings.speed, &experiment::limb_description(config),
                               experiment::paddle_names(config)};
  const VideoTiming timing = write_trial_video(scene, config, recording, caption, opt.video_settings, opt.video);
  report_video(opt.video, recording, opt.video_settings, timing, wall);
  return status;
}

}  // namespace

Command add_trial_command(CLI::App& app) {
  auto opt = std::make_shared<TrialOptions>();
  CLI::App* sub = app.add_subcommand("trial", "Run one lift-hold-lower trial and write its time series and metrics");
  sub->add_option("--config", opt->config, "YAML config (defaults: the paper's Goal 1, nominal settings)")
      ->check(CLI::ExistingFile);
  sub->add_option("--with", opt->with, "Lay a config file over --config (before --set), e.g. --with configs/beyond_paper.yaml")
      ->check(CLI::ExistingFile);
  sub->add_option("--set", opt->set, "Override a config key, e.g. --set protocol.goal=[0.471,-0.443]");
  sub->add_option("--out", opt->out, "Folder for trial.yaml, steps.csv, summary.json, timing.csv")->required();
  sub->add_option("--video", opt->video, "Also render the trial as it runs to this MP4 (H.264)");
  add_video_options(sub, opt->video_settings);
  sub->footer("--fps, --speed, --width, --height, --crf and --timing shape the --video.\n"
              "Exit status: 0 the trial succeeded, 1 it failed (its files say why), 2 bad input.");
  return {sub, [opt] { return run_trial_command(*opt); }};
}

}  // namespace limbmpc::cli
