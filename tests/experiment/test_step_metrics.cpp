// The metrics over every physics step (issue 22): the step monitor on
// synthetic readings, and a trial whose 1 kHz peaks, trace.csv and
// control-rate records agree with one another.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "experiment/protocol/metrics.hpp"
#include "experiment/protocol/step_monitor.hpp"
#include "experiment/protocol/trial.hpp"
#include "experiment/protocol/trial_output.hpp"
#include "support/run_command.hpp"

namespace limbmpc::experiment {
namespace {

const sim::Scene& metrics_scene() {
  static const sim::Scene s = sim::Scene::load(LIMBMPC_SOURCE_DIR "/models/supine_human.xml");
  return s;
}

sim::Measurement synthetic_reading(double f0, double f1, double slip0, int contacts1) {
  sim::Measurement r;
  r.q = limb::JointVector::Zero(2);
  r.paddles.resize(2);
  r.paddles[0].force = limb::Vec2(0.0, f0);
  r.paddles[1].force = limb::Vec2(f1, 0.0);
  r.paddles[0].slip = slip0;
  r.paddles[0].contacts = 1;
  r.paddles[1].contacts = contacts1;
  return r;
}

TEST(StepMonitor, KeepsEachPaddlesPeakAndTheContactClock) {
  StepMonitor m(2, 0.010);  // 10 ms without contact is lost
  m.update(synthetic_reading(30.0, 20.0, 0.001, 1), 0.001);
  m.update(synthetic_reading(55.0, 10.0, 0.004, 0), 0.002);  // the peak between two control instants
  m.update(synthetic_reading(40.0, 12.0, 0.002, 0), 0.003);
  EXPECT_DOUBLE_EQ(m.max_force(0), 55.0);
  EXPECT_DOUBLE_EQ(m.max_force(1), 20.0);
  EXPECT_DOUBLE_EQ(m.max_force(), 55.0);
  EXPECT_DOUBLE_EQ(m.max_slip(0), 0.004);
  EXPECT_EQ(m.lost_contact(), -1);
  // Without contact from 0.002 on: lost once more than 10 ms have passed.
  for (int k = 4; k <= 12; ++k) m.update(synthetic_reading(40.0, 0.0, 0.002, 0), 0.001 * k);
  EXPECT_EQ(m.lost_contact(), -1);  // 0.012 - 0.002 = 10 ms: not more
  m.update(synthetic_reading(40.0, 0.0, 0.002, 0), 0.013);
  EXPECT_EQ(m.lost_contact(), 1);
  // A touch restarts the clock; reset forgets everything.
  m.reset();
  EXPECT_EQ(m.lost_contact(), -1);
  EXPECT_DOUBLE_EQ(m.max_force(), 0.0);
  EXPECT_EQ(m.steps(), 0);
  // A NaN slip stays NaN whatever comes after.
  m.update(synthetic_reading(1.0, 1.0, std::numeric_limits<double>::quiet_NaN(), 1), 0.001);
  m.update(synthetic_reading(1.0, 1.0, 0.001, 1), 0.002);
  EXPECT_TRUE(std::isnan(m.max_slip(0)));
}

TEST(StepMonitor, PlatformAndTrunk) {
  StepMonitor m(2, 1.0);
  sim::Measurement r = synthetic_reading(1, 1, 0, 1);
  r.trunk_displacement = 0.003;
  m.update(r, 0.001);
  r.trunk_displacement = 0.001;
  r.leg_touches_platform = true;
  m.update(r, 0.002);
  r.leg_touches_platform = false;
  m.update(r, 0.003);
  EXPECT_TRUE(m.platform_contact());
  EXPECT_DOUBLE_EQ(m.max_trunk_displacement(), 0.003);
}

// Goal 2 (shorter than Goal 1) with a 1 kHz trace: the physics-rate peaks
// bound the control-rate records from above, the trace holds the same
// peaks, and the metrics take them from the monitor.
TEST(StepMetrics, PeaksOverEveryPhysicsStepBoundTheRecords) {
  const Config config = parse_config("protocol: {goal: [0.4, 0.1], hold_time: 1}\noutput: {trace_hz: 1000}\n", "g.yaml");
  const TrialResult r = run_trial(metrics_scene(), config);
  ASSERT_TRUE(r.metrics.success) << r.metrics.failure;
  ASSERT_TRUE(r.physics.monitored);
  double record_force = 0.0, record_slip = 0.0;
  for (const StepRecord& s : r.steps)
    for (int i = 0; i < 2; ++i) {
      record_force = std::max(record_force, s.force.segment<2>(2 * i).norm());
      record_slip = std::max(record_slip, s.slip[i]);
    }
  EXPECT_GE(r.metrics.max_force, record_force);
  EXPECT_GE(r.metrics.max_slip_cm, 100.0 * record_slip);
  // One trace row per physics step of the trial proper.
  EXPECT_EQ(static_cast<long>(r.trace.size()), r.physics.steps);
  double trace_force = 0.0, trace_slip = 0.0;
  for (const TraceRow& t : r.trace)
    for (int i = 0; i < 2; ++i) {
      trace_force = std::max(trace_force, t.force.segment<2>(2 * i).norm());
      trace_slip = std::max(trace_slip, t.slip[i]);
    }
  EXPECT_DOUBLE_EQ(trace_force, r.metrics.max_force);
  EXPECT_NEAR(100.0 * trace_slip, r.metrics.max_slip_cm, 1e-12);
  // The trace starts at the trial's start, one row per millisecond.
  ASSERT_GE(r.trace.size(), 2u);
  EXPECT_DOUBLE_EQ(r.trace.front().time, 0.0);
  EXPECT_DOUBLE_EQ(r.trace[1].time, 0.001);

  // trace.csv is written next to steps.csv; without a trace there is none,
  // and steps.csv does not depend on it.
  testing::TempDir with, without;
  write_trial(with.path(), r, TrialMeta{});
  const Config plain = parse_config("protocol: {goal: [0.4, 0.1], hold_time: 1}\n", "g.yaml");
  const TrialResult q = run_trial(metrics_scene(), plain);
  write_trial(without.path(), q, TrialMeta{});
  EXPECT_TRUE(std::filesystem::exists(with / "trace.csv"));
  EXPECT_FALSE(std::filesystem::exists(without / "trace.csv"));
  EXPECT_EQ(testing::read_text(with / "steps.csv"), testing::read_text(without / "steps.csv"));
  const std::string trace = testing::read_text(with / "trace.csv");
  EXPECT_EQ(trace.rfind("time,phase,q_thigh,q_shank,f_thigh_x,f_thigh_z,f_shank_x,f_shank_z,slip_thigh,slip_shank,"
                        "contacts_thigh,contacts_shank,platform,trunk_displacement\n",
                        0),
            0u);
}

TEST(StepMetrics, TraceRateSetsTheRowSpacing) {
  const Config config = parse_config("protocol: {goal: [0.4, 0.1], hold_time: 1}\noutput: {trace_hz: 50}\n", "g.yaml");
  const TrialResult r = run_trial(metrics_scene(), config);
  ASSERT_GE(r.trace.size(), 3u);
  EXPECT_NEAR(r.trace[2].time - r.trace[1].time, 0.02, 1e-9);
  EXPECT_NEAR(static_cast<double>(r.trace.size()), r.physics.steps / 20.0, 1.0);
}

}  // namespace
}  // namespace limbmpc::experiment
