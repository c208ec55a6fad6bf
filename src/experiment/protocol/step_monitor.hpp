// The trial's metrics over every physics step (paper Sec. IV-E, judged at
// MuJoCo's rate, not at the 3 Hz control instants that miss every peak and
// every touch in between): per paddle the largest force, slip and contact
// shift, how long it has been without contact (the lost-contact failure),
// and whether the limb touched the platform and how far the trunk moved.
//
// Sized from the limb's paddles at construction; update() allocates nothing
// and runs after each physics step of the trial (sim::Measurement of that
// step). A NaN slip or shift stays NaN (never within a limit).
#pragma once

#include <vector>

#include "sim/sensing.hpp"

namespace limbmpc::experiment {

class StepMonitor {
 public:
  StepMonitor(int paddles, double lost_contact_time);

  // Starts counting afresh (the trial proper begins at `time`): every peak
  // zero, every paddle in contact.
  void reset();
  // One physics step's true reading, `time` the world's time after the step.
  void update(const sim::Measurement& reading, double time);

  int paddle_count() const { return static_cast<int>(max_force_.size()); }
  double max_force(int paddle) const { return max_force_[paddle]; }  // N, |f|
  double max_force() const;                                           // N, over paddles
  double max_slip(int paddle) const { return max_slip_[paddle]; }     // m
  double max_contact_shift(int paddle) const { return max_shift_[paddle]; }  // m
  bool platform_contact() const { return platform_; }
  double max_trunk_displacement() const { return max_trunk_; }  // m
  long steps() const { return steps_; }
  // The first paddle (in order) that has been without contact for longer
  // than lost_contact_time, -1 if none has.
  int lost_contact() const { return lost_; }

 private:
  double lost_contact_time_;
  std::vector<double> max_force_, max_slip_, max_shift_, no_contact_since_;
  bool platform_ = false;
  double max_trunk_ = 0.0;
  long steps_ = 0;
  int lost_ = -1;
};

}  // namespace limbmpc::experiment
