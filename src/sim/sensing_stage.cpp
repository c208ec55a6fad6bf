#include "sim/sensing_stage.hpp"

#include <cmath>
#include <stdexcept>

namespace limbmpc::sim {

bool SensingParams::active() const {
  return angle_noise > 0.0 || force_noise > 0.0 || latency > 0.0 || force_filter_hz > 0.0 ||
         angle_filter != AngleFilterKind::none || (angle_bias.size() > 0 && angle_bias.cwiseAbs().maxCoeff() > 0.0) ||
         (force_bias.size() > 0 && force_bias.cwiseAbs().maxCoeff() > 0.0);
}

namespace {
AngleFilterParams filter_params(const SensingParams& p) {
  AngleFilterParams f;
  f.kind = p.angle_filter;
  f.cutoff_hz = p.angle_filter_hz;
  f.process_noise = p.kalman_process_noise;
  f.measurement_noise = p.angle_noise;
  return f;
}
}  // namespace

SensingStage::SensingStage(const SensingParams& params, double timestep)
    : params_(params),
      rng_(params.seed),
      filter_(filter_params(params), timestep),
      filtering_(params.angle_filter != AngleFilterKind::none) {
  if (!(timestep > 0.0)) throw std::invalid_argument("sensing: the timestep must be > 0");
  const long delay = std::lround(params.latency / timestep);
  line_.resize(static_cast<std::size_t>(delay) + 1);
  if (params.force_filter_hz > 0.0) {
    // First-order low-pass, discretised on the physics step: y += a (x - y).
    const double rc = 1.0 / (2.0 * M_PI * params.force_filter_hz);
    filter_alpha_ = timestep / (rc + timestep);
  }
}

double SensingStage::gaussian() {
  // Box-Muller, both values used. u1 in (0, 1] keeps the log finite.
  if (have_spare_) {
    have_spare_ = false;
    return spare_;
  }
  constexpr double scale = 1.0 / 18446744073709551616.0;  // 2^-64
  const double u1 = (static_cast<double>(rng_()) + 1.0) * scale;
  const double u2 = static_cast<double>(rng_()) * scale;
  const double r = std::sqrt(-2.0 * std::log(u1)), a = 2.0 * M_PI * u2;
  spare_ = r * std::sin(a);
  have_spare_ = true;
  return r * std::cos(a);
}

SensedSample SensingStage::sample(const Measurement& now) {
  SensedSample s;
  s.q = now.q;
  const int paddles = static_cast<int>(now.paddles.size());
  s.force.resize(2 * paddles);
  for (int i = 0; i < paddles; ++i) s.force.segment<2>(2 * i) = now.paddles[i].force;
  for (int j = 0; j < s.q.size(); ++j) {
    if (params_.angle_bias.size() > j) s.q[j] += params_.angle_bias[j];
    if (params_.angle_noise > 0.0) s.q[j] += params_.angle_noise * gaussian();
  }
  for (int k = 0; k < s.force.size(); ++k) {
    if (params_.force_bias.size() > k) s.force[k] += params_.force_bias[k];
    if (params_.force_noise > 0.0) s.force[k] += params_.force_noise * gaussian();
  }
  if (filter_alpha_ < 1.0) {
    filtered_ += filter_alpha_ * (s.force - filtered_);
    s.force = filtered_;
  }
  return s;
}

void SensingStage::reset(const Measurement& now) {
  filtered_.resize(2 * static_cast<int>(now.paddles.size()));
  for (std::size_t i = 0; i < now.paddles.size(); ++i) filtered_.segment<2>(2 * i) = now.paddles[i].force;
  for (SensedSample& s : line_) s = sample(now);
  head_ = line_.size() - 1;
  if (filtering_) {
    filter_.reset(output().q);
    estimate_ = output();
  }
}

void SensingStage::push(const Measurement& now) {
  head_ = (head_ + 1) % line_.size();
  line_[head_] = sample(now);
  if (filtering_) {
    filter_.update(output().q);
    estimate_.q = filter_.estimate();
    estimate_.force = output().force;
  }
}

}  // namespace limbmpc::sim
