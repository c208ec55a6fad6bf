// The joint-angle estimator between the sensing stage and the controller
// (sensing.angle_filter): what a robot puts between a noisy angle sensor and
// its decisions. Runs every physics step on the stage's output sample.
//
//  - none: the sample itself.
//  - lowpass: a first-order low-pass per joint, y += a (z - y), cut-off
//    sensing.angle_filter_hz.
//  - kalman: a scalar Kalman filter per joint whose process model is the
//    motion the controller commanded: q_{k+1} = q_k + u dt + w, with u the
//    rate the controller's model predicted for this control period
//    ((q_predicted - q_estimate) / period, set by set_rate at every control
//    step) and w white with variance kalman_process_noise^2 dt; the
//    measurement is the sample, with variance angle_noise^2 (a floor of
//    1e-12 rad^2 keeps a perfect sensor's gain 1: the estimate is then the
//    sample). docs/tissue-and-sensing.md has the design.
//
// Nothing allocates after construction (fixed-capacity Eigen vectors).
#pragma once

#include <string>

#include "limb/limb_types.hpp"

namespace limbmpc::sim {

enum class AngleFilterKind { none, lowpass, kalman };
const char* to_string(AngleFilterKind kind);
// "none", "lowpass", "kalman"; false for any other text.
bool parse_angle_filter(const std::string& text, AngleFilterKind& out);

struct AngleFilterParams {
  AngleFilterKind kind = AngleFilterKind::none;
  double cutoff_hz = 2.0;              // lowpass
  double process_noise = 0.05;         // kalman: rad/sqrt(s), the commanded motion's error (docs/tissue-and-sensing.md)
  double measurement_noise = 0.0;      // kalman: rad, sigma of a sample (the stage's angle_noise)
};

class AngleFilter {
 public:
  AngleFilter(const AngleFilterParams& params, double timestep);

  // Starts at a sample (estimate = it, rate 0, variance that of one sample).
  void reset(const limb::JointVector& sample);
  // One physics step's sample in.
  void update(const limb::JointVector& sample);
  // The commanded rate of each joint until the next control step (rad/s);
  // used by kalman only.
  void set_rate(const limb::JointVector& rate);

  const limb::JointVector& estimate() const { return estimate_; }
  const limb::JointVector& variance() const { return variance_; }  // kalman's P per joint (rad^2)

 private:
  AngleFilterParams params_;
  double dt_;
  double alpha_ = 1.0;  // lowpass gain per step
  double q_ = 0.0, r_ = 0.0;  // kalman: process and measurement variance per step
  limb::JointVector estimate_, variance_, rate_;
};

}  // namespace limbmpc::sim
