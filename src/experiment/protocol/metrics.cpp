#include "experiment/protocol/metrics.hpp"

#include <cmath>
#include <limits>

namespace limbmpc::experiment {

double linear_fit_r2(const std::vector<double>& t, const std::vector<double>& y) {
  const std::size_t n = t.size();
  if (n < 3) return std::numeric_limits<double>::quiet_NaN();
  double mt = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mt += t[i];
    my += y[i];
  }
  mt /= n;
  my /= n;
  double stt = 0, sty = 0, syy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    stt += (t[i] - mt) * (t[i] - mt);
    sty += (t[i] - mt) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (syy <= 1e-18 * n || stt == 0.0) return std::numeric_limits<double>::quiet_NaN();
  // R^2 = 1 - SS_res / SS_tot, with SS_res of the fitted line = syy - sty^2 / stt.
  return (sty * sty) / (stt * syy);
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The larger of a and b, NaN if either is: std::max drops a NaN b, which
// would let an unmeasured slip pass the limit.
double max_or_nan(double a, double b) { return std::isnan(a) || std::isnan(b) ? kNaN : std::max(a, b); }

}  // namespace

void compute_metrics(const Config& config, TrialResult& trial) {
  TrialMetrics& m = trial.metrics;
  // The controllers' solver iterations (the QP's; 0 for one without a solver).
  m.qp_iterations = 0;
  for (const StepRecord& s : trial.steps) m.qp_iterations += s.solver_iterations;
  // Sized from the records: one slip per paddle, one angle per link.
  const int n_paddles = trial.steps.empty() ? static_cast<int>(trial.paddle_names.size())
                                            : static_cast<int>(trial.steps.front().slip.size());
  const int n_links = trial.steps.empty() ? static_cast<int>(trial.link_names.size())
                                          : static_cast<int>(trial.steps.front().q.size());
  std::vector<double> slip_max(n_paddles, 0.0);
  std::vector<double> t[2];
  std::vector<std::vector<double>> y[2] = {std::vector<std::vector<double>>(n_links),
                                           std::vector<std::vector<double>>(n_links)};
  double sq_q = 0, sq_dq = 0, sq_f = 0, sq_df = 0;
  int pairs = 0;
  // Filled from the steps alone, so a second call gives the same figures.
  m.max_contact_shift_cm = 0.0;
  m.prediction_rms_q = m.change_rms_q = m.prediction_rms_f = m.change_rms_f = 0.0;
  // Steps are recorded at MPC instants j * period, each read on the physics
  // grid within half a timestep of its instant. Consecutive records need not
  // be consecutive instants: a movement or hold ends on an instant without a
  // record, so the next phase's first record is two periods on. Pairs are
  // matched by instant index; the gap itself is 333 or 334 steps at 3 Hz and
  // 1 kHz, so "gap within half a step of a period" would drop genuine pairs.
  const double period = 1.0 / config.controller.rate_hz;
  const double half_step = 0.5 * config.scene.timestep * (1.0 + 1e-9);
  const auto instant = [&](double time) -> long {
    const long j = std::lround(time / period);
    return std::abs(time - static_cast<double>(j) * period) <= half_step ? j : -1;  // -1: off the instants
  };
  // Slip, contact shift and force: over every physics step when the trial's
  // monitor watched them (it saw every step the records saw, and those
  // between); else over the records.
  const bool monitored = trial.physics.monitored && trial.physics.max_slip.size() == n_paddles;
  if (monitored) {
    m.max_force = 0.0;
    for (int i = 0; i < n_paddles; ++i) {
      slip_max[i] = trial.physics.max_slip[i];
      m.max_contact_shift_cm = max_or_nan(m.max_contact_shift_cm, 100.0 * trial.physics.max_contact_shift[i]);
      m.max_force = std::max(m.max_force, trial.physics.max_force[i]);
    }
  } else {
    m.max_force = 0.0;
    for (const StepRecord& s : trial.steps)
      for (int i = 0; i < n_paddles; ++i) {
        slip_max[i] = max_or_nan(slip_max[i], s.slip[i]);
        m.max_contact_shift_cm = max_or_nan(m.max_contact_shift_cm, 100.0 * s.contact_shift[i]);
        m.max_force = std::max(m.max_force, s.force.segment<2>(2 * i).norm());
      }
  }
  for (std::size_t k = 0; k < trial.steps.size(); ++k) {
    const StepRecord& s = trial.steps[k];
    const int movement = s.phase == Phase::lift ? 0 : s.phase == Phase::lower ? 1 : -1;
    if (movement >= 0) {
      t[movement].push_back(s.time);
      for (int j = 0; j < n_links; ++j) y[movement][j].push_back(s.q[j]);
    }
    // A failed step predicts nothing (its prediction is "no change"), nor
    // does a controller without a model (NaN predictions).
    const long j = instant(s.time);
    const bool predicts = s.q_predicted.allFinite() && s.f_predicted.allFinite();
    if (k + 1 < trial.steps.size() && s.kind != mpc::StepKind::failed && predicts && j >= 0 &&
        instant(trial.steps[k + 1].time) == j + 1) {
      const StepRecord& next = trial.steps[k + 1];
      sq_q += (next.q - s.q_predicted).squaredNorm();
      sq_dq += (next.q - s.q).squaredNorm();
      sq_f += (next.force - s.f_predicted).squaredNorm();
      sq_df += (next.force - s.force).squaredNorm();
      ++pairs;
    }
  }
  // Mean over paddles of each one's largest slip (for two, 50 (a + b) as before).
  double slip_sum = 0.0, slip_largest = n_paddles > 0 ? slip_max[0] : 0.0;
  for (int i = 0; i < n_paddles; ++i) {
    slip_sum += slip_max[i];
    if (i > 0) slip_largest = max_or_nan(slip_largest, slip_max[i]);
  }
  m.mean_slip_cm = n_paddles > 0 ? 100.0 / n_paddles * slip_sum : 0.0;
  m.max_slip_cm = 100.0 * slip_largest;
  double r2_sum = 0;
  int r2_count = 0;
  for (int a = 0; a < 2; ++a) m.r2[a].resize(n_links);
  for (int a = 0; a < 2; ++a)
    for (int j = 0; j < n_links; ++j) {
      m.r2[a][j] = linear_fit_r2(t[a], y[a][j]);
      if (std::isfinite(m.r2[a][j])) {
        r2_sum += m.r2[a][j];
        ++r2_count;
      }
    }
  m.mean_r2 = r2_count > 0 ? r2_sum / r2_count : std::numeric_limits<double>::quiet_NaN();
  if (pairs > 0) {
    // Per joint and per force component.
    const double joints = n_links, components = 2.0 * n_paddles;
    m.prediction_rms_q = std::sqrt(sq_q / (joints * pairs));
    m.change_rms_q = std::sqrt(sq_dq / (joints * pairs));
    m.prediction_rms_f = std::sqrt(sq_f / (components * pairs));
    m.change_rms_f = std::sqrt(sq_df / (components * pairs));
  }
  // In metres: 100 s and 100 limit can round to one double when s > limit.
  // A NaN slip is never within the limit.
  bool slip_measured = true, slip_ok = true;
  for (const double v : slip_max) {
    slip_measured = slip_measured && !std::isnan(v);
    slip_ok = slip_ok && v <= config.metrics.max_slip;
  }
  slip_ok = slip_ok && slip_measured;
  const bool fast_enough = m.reached_goal && m.time_to_goal < m.allowed_time && m.returned &&
                           m.time_to_start < m.allowed_time;
  m.success = m.failure.empty() && fast_enough && slip_ok;
  if (m.failure.empty() && !m.success) {
    if (!slip_measured) m.failure = "slip not measured (NaN)";
    else if (!slip_ok) m.failure = "slip above " + std::to_string(100.0 * config.metrics.max_slip).substr(0, 4) + " cm";
    else if (m.time_to_goal >= m.allowed_time) m.failure = "goal reached after the allowed time";
    else m.failure = "start reached after the allowed time";
  }
}

}  // namespace limbmpc::experiment
