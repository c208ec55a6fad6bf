// The protocol on what the robot senses (issue 22): arrival and holds are
// decided on the sensing stage's estimate, the metrics on the true state.
#include <gtest/gtest.h>

#include <cmath>

#include "experiment/protocol/trial.hpp"

namespace limbmpc::experiment {
namespace {

const sim::Scene& sensed_scene() {
  static const sim::Scene s = sim::Scene::load(LIMBMPC_SOURCE_DIR "/models/supine_human.xml");
  return s;
}

// A constant bias b on the thigh angle: the robot believes its sensor, so it
// holds the sensed thigh at the goal and the true thigh b below it.
TEST(SensedProtocol, AThighBiasLeavesTheTrueHoldThatFarFromTheGoal) {
  const double b = 0.05;
  const Config config = parse_config(
      "protocol: {goal: [0.4, 0.1], hold_time: 3}\nsensing: {angle_bias: [0.05, 0]}\n", "bias.yaml");
  const TrialResult r = run_trial(sensed_scene(), config);
  ASSERT_TRUE(r.metrics.reached_goal) << r.metrics.failure;
  ASSERT_TRUE(r.metrics.held_goal);
  const StepRecord* last = nullptr;
  for (const StepRecord& s : r.steps)
    if (s.phase == Phase::hold_goal) last = &s;
  ASSERT_NE(last, nullptr);
  const double true_offset = last->q[0] - 0.4, sensed_offset = last->sensed_q[0] - 0.4;
  EXPECT_NEAR(true_offset, -b, 0.2 * b) << "true thigh " << last->q[0];
  EXPECT_NEAR(sensed_offset, 0.0, config.protocol.trajectory.q_thresh_goal);
  // The hold was decided on the sensed angles; the true deviation is about b.
  EXPECT_LE(r.metrics.hold_goal_sensed_deviation, r.metrics.hold_goal_deviation);
  EXPECT_GT(r.metrics.hold_goal_deviation, 0.8 * b);
  RecordProperty("true_thigh_offset", std::to_string(true_offset));
}

// With the Kalman filter and noisy angles the trial still reaches and holds
// the goal, and what the controller was given is closer to the truth than
// the raw samples are.
TEST(SensedProtocol, TheKalmanFilterHoldsWithNoisyAngles) {
  const Config config = parse_config(
      "protocol: {goal: [0.4, 0.1], hold_time: 2}\nsensing: {angle_noise: 0.01, angle_filter: kalman, seed: 3}\n",
      "kalman.yaml");
  const TrialResult r = run_trial(sensed_scene(), config);
  EXPECT_TRUE(r.metrics.success) << r.metrics.failure;
  EXPECT_TRUE(r.metrics.held_goal);
  double sq = 0.0;
  int n = 0;
  for (const StepRecord& s : r.steps) {
    sq += (s.sensed_q - s.q).squaredNorm();
    n += static_cast<int>(s.q.size());
  }
  ASSERT_GT(n, 0);
  EXPECT_LT(std::sqrt(sq / n), 0.005);  // the raw samples' sigma is 0.01
  RecordProperty("estimate_rms_error", std::to_string(std::sqrt(sq / n)));
}

}  // namespace
}  // namespace limbmpc::experiment
