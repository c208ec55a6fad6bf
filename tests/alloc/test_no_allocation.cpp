// Hot paths do not touch the heap once their workspaces are sized.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "support/paper_leg.hpp"
#include "experiment/protocol/placement.hpp"
#include "experiment/config/config.hpp"
#include "experiment/config/scene_source.hpp"
#include "experiment/protocol/world_setup.hpp"
#include "limb/equilibrium.hpp"
#include "limb/linearisation.hpp"
#include "mpc/horizon_mpc.hpp"
#include "qp/active_set_solver.hpp"
#include "support/allocation_counter.hpp"
#include "sim/sensing_stage.hpp"
#include "sim/world.hpp"
#include "support/qp_generators.hpp"

namespace limbmpc {
namespace {

TEST(NoAllocation, CounterSeesAllocations) {
  testing::CountAllocations counter;
  std::vector<double>* v = new std::vector<double>(100);
  delete v;
  EXPECT_GE(counter.count(), 2);  // the test would mean nothing if it could not see these
}

TEST(NoAllocation, RepeatedActiveSetSolvesOfTheMpcQp) {
  std::mt19937 rng(3);
  std::vector<qp::Problem> problems;
  for (int i = 0; i < 200; ++i) problems.push_back(testing::mpc_shaped_qp(rng));
  qp::ActiveSetSolver solver;
  qp::Result result;
  std::vector<qp::ActiveSet> warm(problems.size());
  for (std::size_t i = 0; i < problems.size(); ++i) {
    solver.solve(problems[i], result, nullptr);  // sizes the workspace
    warm[i] = result.active;
    warm[i].reserve(8);
  }
  result.active.reserve(16);
  testing::CountAllocations counter;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    solver.solve(problems[i], result, nullptr);
    solver.solve(problems[i], result, &warm[i]);
  }
  EXPECT_EQ(counter.count(), 0);
}

// The semidefinite path (proximal rounds) reuses its workspace too: it
// used to allocate an eigenvalue solver, a matrix, active-set copies and
// temporaries on every solve.
TEST(NoAllocation, RepeatedActiveSetSolvesOfSemidefiniteQps) {
  std::mt19937 rng(5);
  std::vector<qp::Problem> problems;
  for (int i = 0; i < 50; ++i) problems.push_back(testing::semidefinite_qp(rng, 4).problem);
  qp::ActiveSetSolver solver;
  qp::Result result;
  for (const qp::Problem& p : problems) solver.solve(p, result, nullptr);  // sizes the workspace
  result.active.reserve(16);
  result.message.reserve(256);
  testing::CountAllocations counter;
  int optimal = 0;
  for (const qp::Problem& p : problems) {
    solver.solve(p, result, nullptr);
    optimal += result.status == qp::Status::optimal && result.proximal_iterations > 0;
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_EQ(optimal, static_cast<int>(problems.size()));
}

// 100 linearisations along the thigh; the allocations counted while they ran.
void expect_linearising_allocates_nothing(const limb::LimbModel& model) {
  limb::JointVector q(2);
  q << 0.3, -0.2;
  testing::CountAllocations counter;
  double sum = 0.0;
  for (int i = 0; i < 100; ++i) {
    q[0] += 1e-3;
    sum += limb::linearise(model, q).dq_dxeq(0, 0);
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(NoAllocation, LinearisingTheLimb) { expect_linearising_allocates_nothing(limb::LimbModel(testing::paper_leg())); }

TEST(NoAllocation, TheOneKilohertzLoop) {
  const sim::Scene scene = sim::Scene::load(LIMBMPC_SOURCE_DIR "/models/supine_human.xml");
  sim::World world(scene, sim::WorldConfig{});
  world.set_limb_pose(limb::joint_vector(std::vector<double>{0.2, -0.1}));
  experiment::place_paddles(world);
  sim::Measurement reading;
  world.step(&reading);  // first reading sizes its vectors
  testing::CountAllocations counter;
  for (int k = 0; k < 2000; ++k) world.step(&reading);
  EXPECT_EQ(counter.count(), 0);
  EXPECT_GT(reading.paddles[0].contacts, 0);
}

TEST(NoAllocation, TheSensingStageInTheOneKilohertzLoop) {
  const sim::Scene scene = sim::Scene::load(LIMBMPC_SOURCE_DIR "/models/supine_human.xml");
  sim::World world(scene, sim::WorldConfig{});
  world.set_limb_pose(limb::joint_vector(std::vector<double>{0.2, -0.1}));
  experiment::place_paddles(world);
  sim::SensingParams p;
  p.angle_noise = 0.01;
  p.force_noise = 2.0;
  p.latency = 0.1;
  p.force_filter_hz = 20.0;
  p.force_bias = limb::ContactVector::Constant(4, 0.5);
  sim::SensingStage stage(p, world.model()->opt.timestep);
  sim::Measurement reading;
  world.step(&reading);
  stage.reset(reading);
  testing::CountAllocations counter;
  double sum = 0.0;
  for (int k = 0; k < 2000; ++k) {
    world.step(&reading);
    stage.push(reading);
    sum += stage.output().q[0];
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(NoAllocation, LinearisingTheLimbWithPassiveMoments) {
  const experiment::Config config =
      experiment::parse_config("human: {preset: female_p50, passive_moments: riener_edrich}\n", "alloc.yaml");
  const limb::LimbModel model(experiment::controller_limb(config));
  ASSERT_NE(model.params().passive, nullptr);
  expect_linearising_allocates_nothing(model);
}

// The second force source (passive joint moments) and a generated scene.
TEST(NoAllocation, TheOneKilohertzLoopWithPassiveMoments) {
  const experiment::Config config = experiment::parse_config(
      "human: {preset: male_p95, passive_moments: riener_edrich, passive_scale: 2}\n", "alloc.yaml");
  const sim::Scene scene = experiment::load_scene(config);
  sim::World world(scene, experiment::world_config(config));
  ASSERT_TRUE(world.passive().active());
  world.set_limb_pose(limb::joint_vector(std::vector<double>{0.2, -0.1}));
  experiment::place_paddles(world);
  sim::Measurement reading;
  world.step(&reading);
  testing::CountAllocations counter;
  for (int k = 0; k < 2000; ++k) world.step(&reading);
  EXPECT_EQ(counter.count(), 0);
  EXPECT_GT(reading.paddles[0].contacts, 0);
}

}  // namespace
}  // namespace limbmpc

namespace limbmpc {
namespace {

// 2000 physics steps of the config's limb held by its paddles at `pose`
// allocate nothing, and every paddle stays in contact.
void expect_the_loop_allocates_nothing(const char* text, const limb::JointVector& pose) {
  const experiment::Config config = experiment::parse_config(text, "alloc.yaml");
  const sim::Scene scene = experiment::load_scene(config);
  sim::World world(scene, experiment::world_config(config));
  world.set_limb_pose(pose);
  experiment::place_paddles(world, config.controller.mpc.limits.f_break);
  sim::Measurement reading;
  world.step(&reading);
  testing::CountAllocations counter;
  for (int k = 0; k < 2000; ++k) world.step(&reading);
  EXPECT_EQ(counter.count(), 0) << text;
  for (int i = 0; i < scene.ids().paddle_count(); ++i) EXPECT_GT(reading.paddles[i].contacts, 0) << text << " paddle " << i;
}

// The arm's 1 kHz loop, in its built-in scene and in a generated one.
TEST(NoAllocation, TheOneKilohertzLoopOfTheArm) {
  for (const char* text : {"limb: right_arm\n", "limb: right_arm\nhuman: {preset: female_p05}\n"})
    expect_the_loop_allocates_nothing(text, limb::joint_vector(std::vector<double>{0.6, 1.0}));
}

// horizon_mpc's planning at N = 10 (40 unknowns, 80 rows): linearise,
// assemble the condensed QP and solve it through the fallback chain, warm
// started, along a path; nothing allocates once the first plans sized the
// workspaces. With re-linearisation too (a second linearisation per stage and a second solve).
void expect_horizon_planning_allocates_nothing(bool relinearise) {
  limb::LimbParams truth = testing::paper_leg();
  truth.gravity_form = limb::GravityForm::energy_gradient;
  const limb::LimbModel balance(truth);
  mpc::HorizonPlanner planner(testing::paper_leg(), testing::paper_mpc_params(), mpc::HorizonSettings{10, relinearise, 0.0});
  std::vector<mpc::MeasuredState> states;
  std::vector<std::vector<limb::JointVector>> targets;
  for (int i = 0; i < 60; ++i) {
    mpc::MeasuredState s;
    s.q = limb::joint_vector(std::vector<double>{0.2 + 0.005 * i, -0.1 + 0.008 * i});
    s.force = limb::normal_holding_force(balance, s.q);
    states.push_back(s);
    std::vector<limb::JointVector> t;
    for (int k = 1; k <= 10; ++k) t.push_back(s.q + limb::joint_vector(std::vector<double>{0.01 * k, 0.015 * k}));
    targets.push_back(t);
  }
  mpc::MpcStep out;
  out.message.reserve(512);
  out.active.reserve(64);
  out.relaxed.reserve(64);
  for (int i = 0; i < 10; ++i) planner.plan(states[i], targets[i], out);
  testing::CountAllocations counter;
  int hard = 0;
  for (int i = 10; i < 60; ++i) {
    planner.plan(states[i], targets[i], out);
    hard += out.kind == mpc::StepKind::hard;
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_EQ(hard, 50);
  EXPECT_EQ(planner.last_problem().variables(), 40);
}

TEST(NoAllocation, HorizonMpcPlanningAtTenStages) { expect_horizon_planning_allocates_nothing(false); }
TEST(NoAllocation, HorizonMpcPlanningAtTenStagesReLinearised) { expect_horizon_planning_allocates_nothing(true); }

}  // namespace
}  // namespace limbmpc

namespace limbmpc {
namespace {

// Limbs of another size than the paper's: three paddles on two links, and
// three links (the ankle articulated) on three paddles. The loop and the
// controller's linearisation of each.
TEST(NoAllocation, TheOneKilohertzLoopAndTheModelOfTheThreePaddleAndThreeLinkLegs) {
  for (const char* text : {"limb: right_leg_heel\n", "limb: right_leg_three_links\n"}) {
    const experiment::Config config = experiment::parse_config(text, "alloc.yaml");
    ASSERT_EQ(config.paddles.size(), 3u) << text;
    expect_the_loop_allocates_nothing(text, limb::joint_vector(config.protocol.start));

    const limb::LimbModel model(experiment::controller_limb(config));
    const limb::JointVector q = limb::joint_vector(config.protocol.start);
    double sum = limb::linearise(model, q).dq_dxeq(0, 0);
    testing::CountAllocations model_counter;
    for (int k = 0; k < 100; ++k) sum += limb::linearise(model, q).dq_dxeq(0, 0);
    EXPECT_EQ(model_counter.count(), 0) << text;
    EXPECT_TRUE(std::isfinite(sum));
  }
}

}  // namespace
}  // namespace limbmpc

#include "experiment/protocol/step_monitor.hpp"

namespace limbmpc {
namespace {

// The trial's 1 kHz metrics (issue 22): a reading and a monitor update on
// every physics step, for the leg and the three-paddle leg.
TEST(NoAllocation, TheStepMonitorInTheOneKilohertzLoop) {
  for (const char* text : {"", "limb: right_leg_heel\n"}) {
    const experiment::Config config = experiment::parse_config(text, "alloc.yaml");
    const sim::Scene scene = experiment::load_scene(config);
    sim::World world(scene, experiment::world_config(config));
    world.set_limb_pose(limb::joint_vector(config.protocol.start));
    experiment::place_paddles(world);
    experiment::StepMonitor monitor(scene.ids().paddle_count(), 1.0);
    sim::Measurement reading;
    world.step(&reading);
    testing::CountAllocations counter;
    for (int k = 0; k < 2000; ++k) {
      world.step(&reading);
      monitor.update(reading, world.time());
    }
    EXPECT_EQ(counter.count(), 0) << text;
    EXPECT_GT(monitor.max_force(), 0.0) << text;
  }
}

}  // namespace
}  // namespace limbmpc
