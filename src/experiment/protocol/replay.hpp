// Seeing a trial again: its states at evenly spaced instants, captured by an
// observer while the trial runs. A stored trial folder is re-simulated from
// its trial.yaml rather than stored as a state log: trials are deterministic,
// so the re-simulation is the trial itself, with every MuJoCo quantity there
// to draw (contacts, forces), for any frame rate, from any existing run
// folder. It is checked against the stored steps.csv byte for byte and
// refused if it differs.
#pragma once

#include <array>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/static_vector.hpp"

#include "common/json.hpp"
#include "experiment/config/config.hpp"
#include "experiment/protocol/trial.hpp"
#include "sim/scene.hpp"
#include "sim/sensing.hpp"

namespace limbmpc::experiment {

// A folder that is not a finished trial, or one whose re-simulation differs
// from what it stores: bad input (exit 2).
class TrialFolderError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// One paddle as a frame shows it: the force it applies to the leg and where
// (world x, y, z; the planar force has no y part).
struct PaddleView {
  std::array<double, 3> point{}, force{};
  bool contact = false;
};

struct TrialFrame {
  double time = 0.0;  // s since the trial began, of the state shown
  Phase phase = Phase::lift;
  limb::JointVector q;  // each link's angle from horizontal, rad
  StaticVector<PaddleView, limb::kMaxContacts> paddles;
};

// A trial's states at times k * interval of trial time, k = 0 .. size-1.
struct TrialRecording {
  double interval = 0.0;
  int nq = 0;
  double simulated_time = 0.0;
  std::vector<TrialFrame> frames;
  std::vector<double> qpos;  // frames.size() rows of nq
  std::size_t size() const { return frames.size(); }
  const double* qpos_at(std::size_t k) const { return qpos.data() + k * static_cast<std::size_t>(nq); }
};

// Frames that show `duration` s at `interval` s each: the nearest whole
// number, at least one, so that frames x interval is duration to half a frame.
int frame_count(double duration, double interval);

// Captures the state at the first physics step at or past each frame time
// (within half a step). Allocates only when a frame is kept, into buffers
// sized up front from `expected_duration` (s of trial time; 0 if unknown).
class FrameRecorder : public TrialObserver {
 public:
  FrameRecorder(const sim::Scene& scene, double interval, double expected_duration = 0.0);
  void on_step(const sim::World& world, Phase phase, double trial_start) override;
  // The recording cut, or padded with its last state, to
  // frame_count(simulated_time, interval) frames. Throws TrialFolderError
  // if the trial never began (it failed while settling).
  TrialRecording finish(double simulated_time);

 private:
  const sim::Scene& scene_;
  sim::Sensor sensor_;
  sim::Measurement reading_;
  TrialRecording out_;
  long next_ = 0;
};

// A stored trial folder, read and checked before anything runs.
struct TrialFolder {
  std::filesystem::path dir;
  std::string id;
  Config config;
  Json summary;
  std::string steps_csv;  // the stored bytes
};

// Reads trials/<id>/: trial.yaml, summary.json and steps.csv must be there,
// the trial must not have crashed, and trial.yaml must hash to summary.json's
// config_hash (an edited trial.yaml, one from another limbmpc version or a
// changed scene file does not). Throws TrialFolderError saying which.
TrialFolder read_trial_folder(const std::filesystem::path& dir);

struct Replay {
  TrialResult result;
  TrialRecording recording;
  double wall_seconds = 0.0;  // the re-simulation's
};

// Re-simulates the folder's trial, recording at `interval`, and compares it
// with the stored trial: steps.csv byte for byte, then the simulated time and
// outcome. Throws TrialFolderError naming the first line that differs.
Replay replay_trial(const sim::Scene& scene, const TrialFolder& folder, double interval);

// qpos with the leg at the config's goal and the rest at the start: what
// the goal's ghost is drawn from.
std::vector<double> goal_qpos(const sim::Scene& scene, const Config& config);

}  // namespace limbmpc::experiment
