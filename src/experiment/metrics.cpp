#include "experiment/metrics.hpp"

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

void compute_metrics(const Config& config, TrialResult& trial) {
  TrialMetrics& m = trial.metrics;
  double slip_max[2] = {0, 0};
  std::vector<double> t[2], y[2][2];
  double sq_q = 0, sq_dq = 0, sq_f = 0, sq_df = 0;
  int pairs = 0;
  for (std::size_t k = 0; k < trial.steps.size(); ++k) {
    const StepRecord& s = trial.steps[k];
    for (int i = 0; i < 2; ++i) {
      slip_max[i] = std::max(slip_max[i], s.slip[i]);
      m.max_contact_shift_cm = std::max(m.max_contact_shift_cm, 100.0 * s.contact_shift[i]);
    }
    const int movement = s.phase == Phase::lift ? 0 : s.phase == Phase::lower ? 1 : -1;
    if (movement >= 0) {
      t[movement].push_back(s.time);
      for (int j = 0; j < 2; ++j) y[movement][j].push_back(s.q[j]);
    }
    if (k + 1 < trial.steps.size() && s.kind != mpc::StepKind::failed) {
      const StepRecord& next = trial.steps[k + 1];
      sq_q += (next.q - s.q_predicted).squaredNorm();
      sq_dq += (next.q - s.q).squaredNorm();
      sq_f += (next.force - s.f_predicted).squaredNorm();
      sq_df += (next.force - s.force).squaredNorm();
      ++pairs;
    }
  }
  m.mean_slip_cm = 100.0 * 0.5 * (slip_max[0] + slip_max[1]);
  m.max_slip_cm = 100.0 * std::max(slip_max[0], slip_max[1]);
  double r2_sum = 0;
  int r2_count = 0;
  for (int a = 0; a < 2; ++a)
    for (int j = 0; j < 2; ++j) {
      m.r2[a][j] = linear_fit_r2(t[a], y[a][j]);
      if (std::isfinite(m.r2[a][j])) {
        r2_sum += m.r2[a][j];
        ++r2_count;
      }
    }
  m.mean_r2 = r2_count > 0 ? r2_sum / r2_count : std::numeric_limits<double>::quiet_NaN();
  if (pairs > 0) {
    // Per joint (2) and per force component (4).
    m.prediction_rms_q = std::sqrt(sq_q / (2.0 * pairs));
    m.change_rms_q = std::sqrt(sq_dq / (2.0 * pairs));
    m.prediction_rms_f = std::sqrt(sq_f / (4.0 * pairs));
    m.change_rms_f = std::sqrt(sq_df / (4.0 * pairs));
  }
  const bool slip_ok = m.max_slip_cm <= 100.0 * config.metrics.max_slip;
  const bool fast_enough = m.reached_goal && m.time_to_goal < m.allowed_time && m.returned &&
                           m.time_to_start < m.allowed_time;
  m.success = m.failure.empty() && fast_enough && slip_ok;
  if (m.failure.empty() && !m.success) {
    if (!slip_ok) m.failure = "slip above " + std::to_string(100.0 * config.metrics.max_slip).substr(0, 4) + " cm";
    else if (m.time_to_goal >= m.allowed_time) m.failure = "goal reached after the allowed time";
    else m.failure = "start reached after the allowed time";
  }
}

}  // namespace limbmpc::experiment
