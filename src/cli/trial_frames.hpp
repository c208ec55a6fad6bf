// How a trial's frames are drawn, for `video`, `trial --video`, `filmstrip`
// and `view`: each frame's overlay (paddle force arrows, caption), the goal
// pose as a ghost leg, phase colours, and the video writer.
#pragma once

#include <CLI/CLI.hpp>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "experiment/protocol/replay.hpp"
#include "sim/render_scene.hpp"

namespace limbmpc::cli {

struct CaptionContext {
  std::string trial_id;
  std::vector<double> goal = {0.0, 0.0};  // one angle per link
  double simulated_time = 0.0;
  double speed = 1.0;
  const sim::LimbDescription* limb = &sim::right_leg();  // names in the caption
  std::vector<std::string> paddle_names = {"thigh", "shank"};  // experiment::paddle_names
};

// The full caption (top left: time, phase, angles, paddle forces; top right:
// the trial and a legend) and a force arrow per paddle in contact.
sim::Overlay frame_overlay(const experiment::TrialFrame& frame, const CaptionContext& context);
// One line for a filmstrip panel: `name`, time and angles.
sim::Overlay panel_overlay(const experiment::TrialFrame& frame, const std::string& name,
                           const std::vector<std::string>& link_names);

std::array<float, 3> phase_colour(experiment::Phase phase);

// How frames look. quality: "fast" (no shadows, no anti-aliasing: what
// keeps a video within budget on a software renderer), "shadows" (the
// first light's) or "high" (the scene's every shadow and 4x multisampling,
// about 15 times the cost of fast under llvmpipe). view: "body" (the
// scene's side camera) or "leg" (the same direction, framed on the leg).
struct Look {
  std::string quality = "fast";
  std::string view = "body";
};
void add_look_options(CLI::App* sub, Look& look);
sim::ViewOptions view_options(const Look& look, int height);

// Sets a view up for a trial: the leg at the goal as a translucent ghost
// (the leg's geoms, whatever the scene calls them) and the camera as
// `look.view` says, framing the frames `shown` of the recording and the goal.
void prepare_view(sim::SceneView& view, const Look& look, const sim::Scene& scene, const experiment::Config& config,
                  const experiment::TrialRecording& recording, const std::vector<std::size_t>& shown, double aspect);

struct VideoSettings {
  double fps = 30.0;
  double speed = 1.0;  // s of trial time per s of video
  int width = 1280, height = 720;
  int crf = 20;
  Look look;
  std::string timing;  // a JSON file for the timings (benchmarks); empty: none
  double interval() const { return speed / fps; }
};
void add_video_options(CLI::App* sub, VideoSettings& settings);
// Throws std::invalid_argument for an output the video cannot be written to
// (no such folder) or sizes yuv420p cannot take; checked before any work.
void check_video_output(const std::filesystem::path& out, const VideoSettings& settings);

struct VideoTiming {
  long frames = 0;
  double render_seconds = 0.0;  // scene update, OpenGL, read-back
  double encode_seconds = 0.0;  // waiting on ffmpeg (the pipe and the end)
  double ffmpeg_cpu_seconds = 0.0;
};

// Renders every frame of the recording into `out` (atomically: nothing is
// there unless the whole video is).
VideoTiming write_trial_video(const sim::Scene& scene, const experiment::Config& config,
                              const experiment::TrialRecording& recording, const CaptionContext& context,
                              const VideoSettings& settings, const std::filesystem::path& out);

// Says what was written and where the time went (stderr), and writes the
// timing JSON if asked; `simulation_seconds` is the run's or re-run's wall time.
void report_video(const std::filesystem::path& out, const experiment::TrialRecording& recording,
                  const VideoSettings& settings, const VideoTiming& timing, double simulation_seconds);

}  // namespace limbmpc::cli
