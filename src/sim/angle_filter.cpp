#include "sim/angle_filter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace limbmpc::sim {

const char* to_string(AngleFilterKind kind) {
  switch (kind) {
    case AngleFilterKind::none: return "none";
    case AngleFilterKind::lowpass: return "lowpass";
    case AngleFilterKind::kalman: return "kalman";
  }
  return "none";
}

bool parse_angle_filter(const std::string& text, AngleFilterKind& out) {
  for (const AngleFilterKind k : {AngleFilterKind::none, AngleFilterKind::lowpass, AngleFilterKind::kalman})
    if (text == to_string(k)) {
      out = k;
      return true;
    }
  return false;
}

AngleFilter::AngleFilter(const AngleFilterParams& params, double timestep) : params_(params), dt_(timestep) {
  if (!(timestep > 0.0)) throw std::invalid_argument("angle filter: the timestep must be > 0");
  if (params.kind == AngleFilterKind::lowpass) {
    if (!(params.cutoff_hz > 0.0)) throw std::invalid_argument("angle filter: the cut-off must be > 0");
    const double rc = 1.0 / (2.0 * M_PI * params.cutoff_hz);
    alpha_ = timestep / (rc + timestep);
  }
  // A random walk of the rate error: variance process_noise^2 per second.
  q_ = params.process_noise * params.process_noise * timestep;
  r_ = std::max(1e-12, params.measurement_noise * params.measurement_noise);
}

void AngleFilter::reset(const limb::JointVector& sample) {
  estimate_ = sample;
  variance_ = limb::JointVector::Constant(sample.size(), r_);
  rate_ = limb::JointVector::Zero(sample.size());
}

void AngleFilter::set_rate(const limb::JointVector& rate) {
  for (Eigen::Index j = 0; j < rate_.size() && j < rate.size(); ++j) rate_[j] = std::isfinite(rate[j]) ? rate[j] : 0.0;
}

void AngleFilter::update(const limb::JointVector& z) {
  switch (params_.kind) {
    case AngleFilterKind::none: estimate_ = z; return;
    case AngleFilterKind::lowpass: estimate_ += alpha_ * (z - estimate_); return;
    case AngleFilterKind::kalman:
      for (Eigen::Index j = 0; j < estimate_.size(); ++j) {
        // Predict with the commanded motion, then correct with the sample.
        estimate_[j] += rate_[j] * dt_;
        variance_[j] += q_;
        const double gain = variance_[j] / (variance_[j] + r_);
        estimate_[j] += gain * (z[j] - estimate_[j]);
        variance_[j] *= 1.0 - gain;
      }
      return;
  }
}

}  // namespace limbmpc::sim
