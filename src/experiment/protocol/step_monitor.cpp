#include "experiment/protocol/step_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace limbmpc::experiment {
namespace {

// The larger of a and b, NaN if either is (std::max would drop a NaN b and
// let an unmeasured slip pass the limit).
double monitor_max_or_nan(double a, double b) {
  return std::isnan(a) || std::isnan(b) ? std::numeric_limits<double>::quiet_NaN() : std::max(a, b);
}

}  // namespace

StepMonitor::StepMonitor(int paddles, double lost_contact_time)
    : lost_contact_time_(lost_contact_time),
      max_force_(paddles, 0.0),
      max_slip_(paddles, 0.0),
      max_shift_(paddles, 0.0),
      no_contact_since_(paddles, -1.0) {
  if (paddles < 0) throw std::invalid_argument("a step monitor needs a paddle count >= 0");
}

void StepMonitor::reset() {
  std::fill(max_force_.begin(), max_force_.end(), 0.0);
  std::fill(max_slip_.begin(), max_slip_.end(), 0.0);
  std::fill(max_shift_.begin(), max_shift_.end(), 0.0);
  std::fill(no_contact_since_.begin(), no_contact_since_.end(), -1.0);
  platform_ = false;
  max_trunk_ = 0.0;
  steps_ = 0;
  lost_ = -1;
}

void StepMonitor::update(const sim::Measurement& r, double time) {
  ++steps_;
  const int n = paddle_count();
  for (int i = 0; i < n; ++i) {
    const sim::PaddleReading& p = r.paddles[i];
    max_force_[i] = std::max(max_force_[i], p.force.norm());
    max_slip_[i] = monitor_max_or_nan(max_slip_[i], p.slip);
    max_shift_[i] = monitor_max_or_nan(max_shift_[i], p.contact_shift);
    // Without contact since the first step that had none; any contact ends it.
    if (p.contacts > 0) no_contact_since_[i] = -1.0;
    else if (no_contact_since_[i] < 0.0) no_contact_since_[i] = time;
    if (lost_ < 0 && no_contact_since_[i] >= 0.0 && time - no_contact_since_[i] > lost_contact_time_) lost_ = i;
  }
  platform_ = platform_ || r.leg_touches_platform;
  max_trunk_ = std::max(max_trunk_, r.trunk_displacement);
}

double StepMonitor::max_force() const {
  double out = 0.0;
  for (const double f : max_force_) out = std::max(out, f);
  return out;
}

}  // namespace limbmpc::experiment
