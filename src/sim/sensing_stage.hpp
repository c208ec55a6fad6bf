// Imperfect sensing between MuJoCo and the controller: what a real robot's
// joint-angle estimate and paddle force sensors would report. Every physics
// step the true reading is sampled with a constant bias and Gaussian noise
// (angles and forces apart), forces pass an optional first-order low-pass
// filter, and samples go through a delay line of whole physics steps; the
// controller reads the sample `latency` old. The true reading stays what
// the trial's metrics use.
//
// Deterministic: the noise comes from a 64-bit Mersenne Twister (a
// standard algorithm) seeded by `seed`, turned Gaussian by Box-Muller here
// (std::normal_distribution's algorithm is not specified), so the same seed
// gives the same bytes everywhere. Nothing allocates after construction.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "sim/angle_filter.hpp"
#include "sim/sensing.hpp"

namespace limbmpc::sim {

struct SensingParams {
  double angle_noise = 0.0;         // rad, sigma of each angle sample
  double force_noise = 0.0;         // N, sigma of each force component sample
  limb::JointVector angle_bias;     // rad per angle (empty: none)
  limb::ContactVector force_bias;   // N per force component, x and z per paddle (empty: none)
  double latency = 0.0;             // s, rounded to whole physics steps
  double force_filter_hz = 0.0;     // cut-off of the force low-pass filter; 0: none
  std::uint64_t seed = 1;
  // The joint-angle estimator after the delay line (sim/angle_filter.hpp):
  // none, lowpass (cut-off angle_filter_hz) or kalman (process noise
  // kalman_process_noise, measurement noise angle_noise).
  AngleFilterKind angle_filter = AngleFilterKind::none;
  double angle_filter_hz = 2.0;        // Hz
  double kalman_process_noise = 0.05;  // rad/sqrt(s); why 0.05: docs/tissue-and-sensing.md, results/robustness_filter

  // False for the perfect sensing of the paper: the stage is then skipped
  // entirely, and a trial is bit for bit what it is without it.
  bool active() const;
};

// What the controller is given.
struct SensedSample {
  limb::JointVector q;
  limb::ContactVector force;
};

class SensingStage {
 public:
  SensingStage(const SensingParams& params, double timestep);

  // Starts the stage at a reading: the delay line is filled with samples of it.
  void reset(const Measurement& now);
  // One physics step's true reading in.
  void push(const Measurement& now);
  // The sample read now (latency_steps() old), before the angle filter.
  const SensedSample& output() const { return line_[(head_ + 1) % line_.size()]; }
  // What the controller and the protocol's decisions are given: output()
  // with its angles through the angle filter (output() itself without one).
  const SensedSample& estimate() const { return filtering_ ? estimate_ : output(); }
  // The joint rates the controller commanded until its next step (rad/s):
  // the Kalman filter's process input.
  void set_commanded_rate(const limb::JointVector& rate) { filter_.set_rate(rate); }
  int latency_steps() const { return static_cast<int>(line_.size()) - 1; }

 private:
  double gaussian();
  SensedSample sample(const Measurement& now);

  SensingParams params_;
  double filter_alpha_ = 1.0;   // 1: no filter
  std::mt19937_64 rng_;
  bool have_spare_ = false;
  double spare_ = 0.0;
  limb::ContactVector filtered_;
  std::vector<SensedSample> line_;  // ring buffer; head_ is the newest
  std::size_t head_ = 0;
  AngleFilter filter_;
  bool filtering_ = false;
  SensedSample estimate_;
};

}  // namespace limbmpc::sim
