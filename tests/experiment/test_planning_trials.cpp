// horizon_mpc (and adaptive_mpc) end to end: the paper's Goal 1 in MuJoCo.
#include <gtest/gtest.h>

#include <algorithm>

#include "experiment/protocol/trial.hpp"

namespace limbmpc::experiment::planning_tests {
namespace {

const sim::Scene& scene() {
  static const sim::Scene s = sim::Scene::load(LIMBMPC_SOURCE_DIR "/models/supine_human.xml");
  return s;
}

void expect_papers_thresholds(const TrialResult& r) {
  const TrialMetrics& m = r.metrics;
  EXPECT_TRUE(m.success) << m.failure;
  EXPECT_TRUE(m.held_goal);
  EXPECT_LT(m.time_to_goal, m.allowed_time);
  EXPECT_LT(m.max_slip_cm, 1.5);
  EXPECT_LE(m.max_force, 150.0);
  EXPECT_FALSE(m.platform_contact);
  EXPECT_EQ(m.failed_steps, 0);
}

TEST(PlanningTrial, HorizonMpcAtTenStagesLiftsGoal1) {
  const Config config = parse_config("controller: {type: horizon_mpc, horizon_mpc: {stages: 10}}\n", "<test>");
  const TrialResult r = run_trial(scene(), config);
  expect_papers_thresholds(r);
  ASSERT_FALSE(r.steps.empty());
  ASSERT_EQ(r.diagnostic_names.back(), "passes");
  EXPECT_EQ(std::get<long long>(r.steps.front().diagnostics.back()), 1);
}

TEST(PlanningTrial, HorizonMpcReLinearisedLiftsGoal1) {
  const Config config =
      parse_config("controller: {type: horizon_mpc, horizon_mpc: {stages: 5, relinearise: true}}\n", "<test>");
  const TrialResult r = run_trial(scene(), config);
  expect_papers_thresholds(r);
  EXPECT_EQ(std::get<long long>(r.steps.front().diagnostics.back()), 2);
}

// adaptive_mpc with the model's masses 30 % light: Goal 1 as the paper
// requires, and its mass estimate (a steps.csv column) ends within 10 % of
// the truth (1 / 0.7) while the length, which is right, stays within 10 % of 1.
TEST(PlanningTrial, AdaptiveMpcLiftsGoal1AndLearnsTheMass) {
  const Config config = parse_config("controller: {type: adaptive_mpc}\nmodel: {mass_scale: 0.7}\n", "<test>");
  const TrialResult r = run_trial(scene(), config);
  expect_papers_thresholds(r);
  const auto& names = r.diagnostic_names;
  const auto column = [&](const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    EXPECT_NE(it, names.end()) << name;
    return static_cast<std::size_t>(it - names.begin());
  };
  ASSERT_FALSE(r.steps.empty());
  const auto& last = r.steps.back().diagnostics;
  EXPECT_NEAR(std::get<double>(last[column("est_mass")]) * 0.7, 1.0, 0.10);
  EXPECT_NEAR(std::get<double>(last[column("est_length")]), 1.0, 0.10);
  EXPECT_EQ(std::get<double>(last[column("est_passive")]), 1.0);  // no passive model: never excited
}

}  // namespace
}  // namespace limbmpc::experiment::planning_tests
