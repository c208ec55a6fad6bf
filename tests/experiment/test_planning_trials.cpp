// horizon_mpc (and adaptive_mpc) end to end: the paper's Goal 1 in MuJoCo.
#include <gtest/gtest.h>

#include "experiment/trial.hpp"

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

}  // namespace
}  // namespace limbmpc::experiment::planning_tests
