// limbmpc video: a trial folder re-simulated from its trial.yaml (checked
// against its steps.csv) and rendered off-screen to H.264 MP4.
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/trial_frames.hpp"
#include "experiment/config/scene_source.hpp"
#include "sim/render_video.hpp"

namespace limbmpc::cli {
namespace {

struct VideoCommandOptions {
  std::string trial;
  std::string out;
  VideoSettings video;
};

int run_video(const VideoCommandOptions& opt) {
  check_video_output(opt.out, opt.video);
  sim::find_ffmpeg();  // before minutes of work, not after
  const experiment::TrialFolder folder = experiment::read_trial_folder(opt.trial);
  const sim::Scene scene = experiment::load_scene(folder.config);
  const experiment::Replay replay = experiment::replay_trial(scene, folder, opt.video.interval());
  CaptionContext caption{folder.id, folder.config.protocol.goal,
                         replay.recording.simulated_time, opt.video.speed,
                         &experiment::limb_description(folder.config),
                         experiment::paddle_names(folder.config)};
  const VideoTiming timing =
      write_trial_video(scene, folder.config, replay.recording, caption, opt.video, opt.out);
  report_video(opt.out, replay.recording, opt.video, timing, replay.wall_seconds);
  return kExitOk;
}

}  // namespace

Command add_video_command(CLI::App& app) {
  auto opt = std::make_shared<VideoCommandOptions>();
  CLI::App* sub = app.add_subcommand("video", "Render a stored trial to an H.264 MP4 video");
  sub->add_option("trial", opt->trial, "A trial folder: RUN/trials/ID, or a `limbmpc trial --out` folder")
      ->required();
  sub->add_option("--out", opt->out, "MP4 file to write")->required();
  add_video_options(sub, opt->video);
  sub->footer(
      "The trial is simulated again from its trial.yaml and must reproduce its steps.csv byte for byte.\n"
      "Exit status: 0 written, 1 rendering or encoding failed, 2 bad input (not a trial folder, a trial that\n"
      "no longer re-simulates to its steps.csv, bad options); nothing is written unless the whole video is.");
  return {sub, [opt] { return run_video(*opt); }};
}

}  // namespace limbmpc::cli
