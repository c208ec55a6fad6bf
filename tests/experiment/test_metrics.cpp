// compute_metrics on synthetic step records: success and each failure
// branch, slip at the limit, R^2, and the one-step prediction error.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "experiment/protocol/metrics.hpp"

namespace limbmpc::experiment {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A step at MPC instant j, read as the runner reads it: on the 1 kHz grid,
// the first physics step at or after j/3 s less half a step (333, 667, 1000 ms ...).
double instant_time(int j) { return std::ceil(j * 1000.0 / 3.0 - 0.5) / 1000.0; }

StepRecord step(int j, Phase phase, double q_thigh = 0.2, double q_shank = -0.1) {
  StepRecord s;
  s.time = instant_time(j);
  s.phase = phase;
  s.q = limb::Vec2(q_thigh, q_shank);
  s.q_des = s.q;
  s.q_predicted = s.q;
  s.force = limb::ContactVector::Zero(4);
  s.f_predicted = limb::ContactVector::Zero(4);
  s.x_eq = limb::ContactVector::Zero(4);
  s.paddle = limb::ContactVector::Zero(4);
  s.slip = limb::Vec2::Zero();
  s.contact_shift = limb::Vec2::Zero();
  return s;
}

// A trial the runner saw through: goal and start reached in time, and one
// lift and one lowering of 6 steps each along straight lines in time.
TrialResult successful_trial() {
  TrialResult r;
  TrialMetrics& m = r.metrics;
  m.allowed_time = 25.0;
  m.reached_goal = m.returned = true;
  m.time_to_goal = 20.0;
  m.time_to_start = 21.0;
  for (int j = 0; j < 6; ++j) r.steps.push_back(step(j, Phase::lift, 0.2 + 0.01 * j, -0.1 + 0.02 * j));
  for (int j = 7; j < 13; ++j) r.steps.push_back(step(j, Phase::lower, 0.3 - 0.01 * j, 0.1 - 0.03 * j));
  return r;
}

const Config& config() {
  static const Config c;  // the defaults: 3 Hz MPC, 1 ms physics, 1.5 cm slip limit
  return c;
}

TEST(MetricsSuccess, AllCriteriaMet) {
  TrialResult r = successful_trial();
  compute_metrics(config(), r);
  EXPECT_TRUE(r.metrics.success);
  EXPECT_EQ(r.metrics.failure, "");
}

// The iteration count is the steps' typed field, whatever the controller
// names its diagnostics: a column called "iterations" with other numbers
// is not counted, and a controller without it is.
TEST(MetricsIterations, AreTheSumOfTheStepsTypedField) {
  TrialResult r = successful_trial();
  r.diagnostic_names = {"iterations"};
  long long expected = 0;
  for (std::size_t k = 0; k < r.steps.size(); ++k) {
    r.steps[k].solver_iterations = static_cast<long long>(k % 4);
    r.steps[k].diagnostics = {1000LL};
    expected += static_cast<long long>(k % 4);
  }
  compute_metrics(config(), r);
  EXPECT_EQ(r.metrics.qp_iterations, expected);
  EXPECT_GT(expected, 0);
  r.diagnostic_names = {"solves"};  // another name: the same count
  compute_metrics(config(), r);
  EXPECT_EQ(r.metrics.qp_iterations, expected);
}

TEST(MetricsSuccess, SlipAboveTheLimitFails) {
  TrialResult r = successful_trial();
  r.steps[3].slip[1] = 0.02;
  compute_metrics(config(), r);
  EXPECT_FALSE(r.metrics.success);
  EXPECT_EQ(r.metrics.failure, "slip above 1.50 cm");
}

TEST(MetricsSuccess, GoalReachedAfterTheAllowedTimeFails) {
  for (const double late : {25.0, 30.0}) {  // reaching it at exactly T is already late
    TrialResult r = successful_trial();
    r.metrics.time_to_goal = late;
    compute_metrics(config(), r);
    EXPECT_FALSE(r.metrics.success) << late;
    EXPECT_EQ(r.metrics.failure, "goal reached after the allowed time") << late;
  }
}

TEST(MetricsSuccess, StartReachedAfterTheAllowedTimeFails) {
  TrialResult r = successful_trial();
  r.metrics.time_to_start = 25.0;
  compute_metrics(config(), r);
  EXPECT_FALSE(r.metrics.success);
  EXPECT_EQ(r.metrics.failure, "start reached after the allowed time");
}

TEST(MetricsSuccess, SlipIsReportedBeforeLateness) {
  TrialResult r = successful_trial();
  r.metrics.time_to_goal = 30.0;
  r.steps[0].slip[0] = 0.05;
  compute_metrics(config(), r);
  EXPECT_EQ(r.metrics.failure, "slip above 1.50 cm");
}

TEST(MetricsSuccess, ARunnerFailureStays) {
  TrialResult r = successful_trial();
  r.metrics.failure = "timeout in lower";
  r.metrics.returned = false;
  r.metrics.time_to_start = -1.0;
  r.steps[2].slip[0] = 0.05;  // would fail on its own too
  compute_metrics(config(), r);
  EXPECT_FALSE(r.metrics.success);
  EXPECT_EQ(r.metrics.failure, "timeout in lower");
  EXPECT_DOUBLE_EQ(r.metrics.max_slip_cm, 5.0);  // the metrics are still filled in
}

TEST(MetricsSuccess, SlipJustBelowAtAndJustAboveTheLimit) {
  const double limit = config().metrics.max_slip;
  struct Case {
    double slip;
    bool success;
  };
  for (const Case c : {Case{std::nextafter(limit, 0.0), true}, Case{limit, true},
                       Case{std::nextafter(limit, 1.0), false}, Case{limit + 1e-12, false}}) {
    TrialResult r = successful_trial();
    r.steps[4].slip[0] = c.slip;
    compute_metrics(config(), r);
    EXPECT_EQ(r.metrics.success, c.success) << std::hexfloat << c.slip << " against " << limit;
  }
}

// Slip is judged in metres against metrics.max_slip: judged in cm, 100 s
// and 100 limit round to the same double for some limits, so a slip one ulp
// above the limit passed (45 of these 300 limits, the first 0.0031 m).
TEST(MetricsSuccess, OneUlpAboveAnyLimitFails) {
  int checked = 0;
  for (int i = 1; i <= 300; ++i) {
    Config c;
    c.metrics.max_slip = i * 1e-4;
    TrialResult at = successful_trial(), above = successful_trial();
    at.steps[4].slip[1] = c.metrics.max_slip;
    above.steps[4].slip[1] = std::nextafter(c.metrics.max_slip, 1.0);
    compute_metrics(c, at);
    compute_metrics(c, above);
    EXPECT_TRUE(at.metrics.success) << c.metrics.max_slip;
    EXPECT_FALSE(above.metrics.success) << "limit " << c.metrics.max_slip;
    ++checked;
  }
  EXPECT_EQ(checked, 300);
}

TEST(MetricsSlip, MeanOfEachPaddlesLargestSlipAndTheLargestOfAll) {
  TrialResult r = successful_trial();
  // Thigh paddle: largest 4 mm; shank: largest 3 mm, in a hold (every phase counts).
  r.steps[1].slip = limb::Vec2(0.001, 0.001);
  r.steps[2].slip = limb::Vec2(0.004, 0.0);
  r.steps[8].slip = limb::Vec2(0.002, 0.0025);
  r.steps.push_back(step(14, Phase::hold_start));
  r.steps.back().slip = limb::Vec2(0.0, 0.003);
  r.steps[5].contact_shift = limb::Vec2(0.006, 0.0);
  r.steps[9].contact_shift = limb::Vec2(0.0, 0.0125);
  compute_metrics(config(), r);
  EXPECT_NEAR(r.metrics.mean_slip_cm, 0.35, 1e-12);
  EXPECT_NEAR(r.metrics.max_slip_cm, 0.4, 1e-12);
  EXPECT_NEAR(r.metrics.max_contact_shift_cm, 1.25, 1e-12);
  EXPECT_TRUE(r.metrics.success);  // a contact shift is not slip
}

TEST(MetricsSlip, ANaNSlipIsNeverWithinTheLimit) {
  TrialResult r = successful_trial();
  r.steps[3].slip[0] = kNaN;
  compute_metrics(config(), r);
  EXPECT_TRUE(std::isnan(r.metrics.max_slip_cm));
  EXPECT_TRUE(std::isnan(r.metrics.mean_slip_cm));
  EXPECT_FALSE(r.metrics.success);
  EXPECT_EQ(r.metrics.failure, "slip not measured (NaN)");
}

TEST(MetricsR2, ExactLineIsOne) {
  std::vector<double> t, y;
  for (int j = 0; j < 30; ++j) {
    t.push_back(instant_time(j));
    y.push_back(0.2 - 0.013 * t.back());
  }
  EXPECT_NEAR(linear_fit_r2(t, y), 1.0, 1e-12);
}

TEST(MetricsR2, FourPointsByHand) {
  // t = 0..3, y = (0, 1, 1, 3): S_tt = 5, S_ty = 4.5, S_yy = 4.75,
  // R^2 = S_ty^2 / (S_tt S_yy) = 20.25 / 23.75 = 81/95.
  EXPECT_NEAR(linear_fit_r2({0, 1, 2, 3}, {0, 1, 1, 3}), 81.0 / 95.0, 1e-15);
}

TEST(MetricsR2, NoisyLineAgainstALeastSquaresFit) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.004);
  std::vector<double> t, y;
  for (int j = 0; j < 60; ++j) {
    t.push_back(instant_time(j));
    y.push_back(0.2 + 0.017 * t.back() + noise(rng));
  }
  // Independently: fit [1 t] by QR, R^2 = 1 - SS_res / SS_tot.
  Eigen::MatrixXd design(t.size(), 2);
  Eigen::VectorXd values(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    design(i, 0) = 1.0;
    design(i, 1) = t[i];
    values[i] = y[i];
  }
  const Eigen::VectorXd coef = design.colPivHouseholderQr().solve(values);
  const double ss_res = (values - design * coef).squaredNorm();
  const double ss_tot = (values.array() - values.mean()).matrix().squaredNorm();
  const double expected = 1.0 - ss_res / ss_tot;
  EXPECT_GT(expected, 0.5);
  EXPECT_LT(expected, 0.999);
  EXPECT_NEAR(linear_fit_r2(t, y), expected, 1e-12);
}

TEST(MetricsR2, ConstantAngleIsNaNAndLeftOutOfTheMean) {
  TrialResult r = successful_trial();
  for (StepRecord& s : r.steps)
    if (s.phase == Phase::lift) s.q[1] = -0.1;  // the shank does not move while lifting
  // Make the other three fits imperfect but known.
  r.steps[1].q[0] += 0.002;
  r.steps[8].q[1] -= 0.004;
  compute_metrics(config(), r);
  const TrialMetrics& m = r.metrics;
  EXPECT_TRUE(std::isnan(m.r2[0][1]));
  for (const double v : {m.r2[0][0], m.r2[1][0], m.r2[1][1]}) EXPECT_TRUE(std::isfinite(v));
  EXPECT_LT(m.r2[0][0], 1.0);
  EXPECT_NEAR(m.mean_r2, (m.r2[0][0] + m.r2[1][0] + m.r2[1][1]) / 3.0, 1e-15);
  EXPECT_TRUE(m.success);  // R^2 does not decide success
}

TEST(MetricsR2, FewerThanThreePointsIsNaN) {
  EXPECT_TRUE(std::isnan(linear_fit_r2({0.0, 1.0}, {0.0, 1.0})));
  EXPECT_TRUE(std::isnan(linear_fit_r2({}, {})));
  TrialResult r = successful_trial();
  r.steps.erase(r.steps.begin() + 8, r.steps.end());  // lowering: 2 records
  compute_metrics(config(), r);
  EXPECT_TRUE(std::isnan(r.metrics.r2[1][0]));
  EXPECT_TRUE(std::isnan(r.metrics.r2[1][1]));
  EXPECT_NEAR(r.metrics.mean_r2, 0.5 * (r.metrics.r2[0][0] + r.metrics.r2[0][1]), 1e-15);
  // No movement with 3 points at all: no mean either.
  r.steps.erase(r.steps.begin() + 2, r.steps.end());
  compute_metrics(config(), r);
  EXPECT_TRUE(std::isnan(r.metrics.mean_r2));
}

TEST(MetricsR2, NaNAngleMakesThatFitNaN) {
  TrialResult r = successful_trial();
  r.steps[2].q[0] = kNaN;
  compute_metrics(config(), r);
  EXPECT_TRUE(std::isnan(r.metrics.r2[0][0]));
  EXPECT_NEAR(r.metrics.mean_r2, (r.metrics.r2[0][1] + r.metrics.r2[1][0] + r.metrics.r2[1][1]) / 3.0, 1e-15);
  EXPECT_TRUE(std::isnan(linear_fit_r2({0, 1, kNaN}, {0, 1, 2})));
}

// Records with known one-step errors: step k predicts q + (0.01, 0.02) and
// f + (1, ..., 1); the next step lands at q + (0.012, 0.02), f + (1.5, 1, 1, 1).
TrialResult prediction_trial(const std::vector<int>& instants, const std::vector<Phase>& phases) {
  TrialResult r = successful_trial();
  r.steps.clear();
  for (std::size_t k = 0; k < instants.size(); ++k) {
    const double d = static_cast<double>(k);
    StepRecord s = step(instants[k], phases[k], 0.2 + 0.012 * d, -0.1 + 0.02 * d);
    s.force = limb::ContactVector::Constant(4, d);
    s.force[0] = 1.5 * d;
    s.q_predicted = s.q + limb::Vec2(0.01, 0.02);
    s.f_predicted = s.force + limb::ContactVector::Constant(4, 1.0);
    r.steps.push_back(s);
  }
  return r;
}

TEST(MetricsPrediction, ConsecutiveStepsOnePeriodApart) {
  const std::vector<int> j = {0, 1, 2, 3, 4};
  TrialResult r = prediction_trial(j, std::vector<Phase>(5, Phase::lift));
  compute_metrics(config(), r);
  const TrialMetrics& m = r.metrics;
  // Every pair: error (0.002, 0) in q, (0.5, 0, 0, 0) in f; change (0.012, 0.02), (1.5, 1, 1, 1).
  EXPECT_NEAR(m.prediction_rms_q, std::sqrt(0.002 * 0.002 / 2), 1e-15);
  EXPECT_NEAR(m.change_rms_q, std::sqrt((0.012 * 0.012 + 0.02 * 0.02) / 2), 1e-15);
  EXPECT_NEAR(m.prediction_rms_f, std::sqrt(0.25 / 4), 1e-15);
  EXPECT_NEAR(m.change_rms_f, std::sqrt((2.25 + 3) / 4), 1e-15);
}

TEST(MetricsPrediction, AGapOfTwoPeriodsIsNotAPair) {
  // Lift ends at instant 3 (reached the goal there, nothing recorded at 4), the
  // hold starts at 5; in the hold one step failed (its "prediction" is no prediction).
  const std::vector<int> j = {0, 1, 2, 3, 5, 6, 7, 8};
  std::vector<Phase> phase = {Phase::lift, Phase::lift, Phase::lift, Phase::lift,
                              Phase::hold_goal, Phase::hold_goal, Phase::hold_goal, Phase::hold_goal};
  TrialResult r = prediction_trial(j, phase);
  r.steps[5].kind = mpc::StepKind::failed;
  r.steps[5].q_predicted = r.steps[5].q;
  r.steps[5].f_predicted = r.steps[5].force;
  // The record after the gap lands far from step 3's prediction: if it were
  // paired it would dominate.
  r.steps[4].q += limb::Vec2(0.5, 0.5);
  compute_metrics(config(), r);
  const TrialMetrics& m = r.metrics;
  // Pairs: (0,1), (1,2), (2,3), (4,5), (6,7) - five, each as in the test above.
  EXPECT_NEAR(m.prediction_rms_q, std::sqrt(0.002 * 0.002 / 2), 1e-15);
  EXPECT_NEAR(m.prediction_rms_f, std::sqrt(0.25 / 4), 1e-15);
  EXPECT_NEAR(m.change_rms_f, std::sqrt((2.25 + 3) / 4), 1e-15);
  // (4,5) changes by (0.012 - 0.5, 0.02 - 0.5) in q; the other four as above.
  const double sq = 4 * (0.012 * 0.012 + 0.02 * 0.02) + (0.488 * 0.488 + 0.48 * 0.48);
  EXPECT_NEAR(m.change_rms_q, std::sqrt(sq / (2 * 5)), 1e-12);
}

TEST(MetricsPrediction, RealGapsOf333And334MillisecondsArePairs) {
  // At 3 Hz on a 1 kHz grid the instants are 333 or 334 steps apart; both
  // are one period. Instants 0..7 give 0, 0.333, 0.667, 1.0, 1.333, 1.667, ...
  for (int j = 1; j < 8; ++j) {
    const double gap = instant_time(j) - instant_time(j - 1);
    EXPECT_TRUE(std::abs(gap - 0.333) < 1e-9 || std::abs(gap - 0.334) < 1e-9) << j;
  }
  TrialResult r = prediction_trial({0, 1, 2, 3, 4, 5, 6, 7}, std::vector<Phase>(8, Phase::lower));
  r.steps.back().q += limb::Vec2(1.0, 0.0);  // the last pair (6, 7) counts too
  compute_metrics(config(), r);
  const double sq = 6 * 0.002 * 0.002 + (1.002 * 1.002);
  EXPECT_NEAR(r.metrics.prediction_rms_q, std::sqrt(sq / (2 * 7)), 1e-12);
}

TEST(MetricsPrediction, NoPairLeavesZeros) {
  TrialResult r = prediction_trial({0, 2, 4}, std::vector<Phase>(3, Phase::lift));
  compute_metrics(config(), r);
  EXPECT_EQ(r.metrics.prediction_rms_q, 0.0);
  EXPECT_EQ(r.metrics.change_rms_f, 0.0);
}

}  // namespace
}  // namespace limbmpc::experiment
