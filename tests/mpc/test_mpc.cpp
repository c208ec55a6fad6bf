// Waypoints, the follower's rules, and the MPC step's constraints.
#include <gtest/gtest.h>

#include "support/paper_leg.hpp"
#include "limb/equilibrium.hpp"
#include "mpc/controller.hpp"
#include "mpc/trajectory.hpp"

namespace limbmpc::mpc {
namespace {

limb::JointVector q2(double a, double b) {
  limb::JointVector q(2);
  q << a, b;
  return q;
}

TEST(Trajectory, EvenWaypointsWithTheLargestStepAtMostQStep) {
  const auto w = straight_waypoints(q2(0.2, -0.1), q2(0.628, 0.385), 0.01);
  ASSERT_EQ(w.size(), 49u);  // ceil(0.485 / 0.01)
  EXPECT_LE((w.back() - q2(0.628, 0.385)).norm(), 1e-15);
  limb::JointVector previous = q2(0.2, -0.1);
  for (const auto& p : w) {
    EXPECT_LE((p - previous).lpNorm<Eigen::Infinity>(), 0.01 + 1e-12);
    EXPECT_NEAR((p - previous)[1], 0.485 / 49, 1e-12);  // evenly spaced in each joint
    previous = p;
  }
  EXPECT_EQ(straight_waypoints(q2(0, 0), q2(0.03, 0), 0.01).size(), 3u);  // exact multiple: no extra split
  EXPECT_EQ(straight_waypoints(q2(0, 0), q2(0, 0), 0.01).size(), 1u);
}

TEST(Trajectory, FollowerAdvancesOneWaypointAtATimeAndNeedsTheGoalThreshold) {
  TrajectoryParams params;
  WaypointFollower f(straight_waypoints(q2(0, 0), q2(0.05, 0), 0.01), params);
  EXPECT_EQ(f.active_index(), 0);
  f.update(q2(0, 0));  // within 0.05 of waypoint 0 (0.01): advance to 1
  EXPECT_EQ(f.active_index(), 1);
  f.update(q2(0, 0));
  f.update(q2(0, 0));
  f.update(q2(0, 0));
  EXPECT_EQ(f.active_index(), 4);  // the goal
  f.update(q2(0, 0));
  EXPECT_EQ(f.active_index(), 4);  // never past the last
  EXPECT_FALSE(f.at_goal(q2(0.035, 0)));
  EXPECT_TRUE(f.at_goal(q2(0.045, 0)));
  // Far from the active waypoint: no advance.
  WaypointFollower g(straight_waypoints(q2(0, 0), q2(0.5, 0), 0.01), params);
  g.update(q2(-0.3, 0));
  EXPECT_EQ(g.active_index(), 0);
}

struct Fixture {
  limb::LimbModel model{testing::paper_leg()};
  MeasuredState state;
  Fixture(double qt, double qs) {
    state.q = q2(qt, qs);
    limb::LimbParams p = testing::paper_leg();
    p.gravity_form = limb::GravityForm::energy_gradient;
    state.force = limb::normal_holding_force(limb::LimbModel(p), state.q);
  }
};

TEST(MpcStep, HardStepRespectsEveryFig2Constraint) {
  MpcController mpc(testing::paper_leg(), testing::paper_mpc_params());
  for (const auto& pose : {std::pair{0.2, -0.1}, std::pair{0.5, 0.2}, std::pair{0.4, -0.3}}) {
    Fixture fx(pose.first, pose.second);
    MpcStep step;
    mpc.step(fx.state, q2(0.03, 0.03), step);
    ASSERT_EQ(step.kind, StepKind::hard) << step.message;
    EXPECT_LE(step.dx_eq.lpNorm<Eigen::Infinity>(), 0.01 + 1e-12);  // Eq. 11
    const double knee = step.q_predicted[1] - step.q_predicted[0];
    EXPECT_LE(knee, -0.01 + 1e-9);  // Eq. 10
    const limb::ContactVector n = mpc.model().contact_normals(fx.state.q), c = mpc.model().contact_tangents(fx.state.q);
    for (int i = 0; i < 2; ++i) {
      const limb::Vec2 f = step.f_predicted.segment<2>(2 * i);
      const double normal = -n.segment<2>(2 * i).dot(f), shear = c.segment<2>(2 * i).dot(f);
      EXPECT_GE(normal, 5.0 - 1e-6);    // Eq. 13
      EXPECT_LE(normal, 150.0 + 1e-6);
      EXPECT_LE(std::abs(shear), 0.15 * normal + 1e-6);  // Eq. 12
    }
    // The step moves the predicted angles toward the request.
    EXPECT_GT((step.q_predicted - fx.state.q).dot(q2(0.03, 0.03)), 0.0);
  }
}

TEST(MpcStep, InfeasibleHardProblemUsesSoftModeWithHardStepLimits) {
  MpcController mpc(testing::paper_leg(), testing::paper_mpc_params());
  Fixture fx(0.3, 0.0);
  // A shear far outside the friction cone on both paddles: no 1 cm step can fix it.
  fx.state.force[0] += 60.0;
  fx.state.force[2] -= 60.0;
  MpcStep step;
  mpc.step(fx.state, q2(0.01, 0.01), step);
  EXPECT_EQ(step.kind, StepKind::soft);
  EXPECT_EQ(step.status, qp::Status::optimal);
  EXPECT_FALSE(step.relaxed.empty());
  EXPECT_LE(step.dx_eq.lpNorm<Eigen::Infinity>(), 0.01 + 1e-12);

  MpcParams hard_only = testing::paper_mpc_params();
  hard_only.soft_mode = false;
  MpcController strict(testing::paper_leg(), hard_only);
  strict.step(fx.state, q2(0.01, 0.01), step);
  EXPECT_EQ(step.kind, StepKind::failed);
  EXPECT_EQ(step.status, qp::Status::infeasible);
  EXPECT_EQ(step.dx_eq.norm(), 0.0);
  EXPECT_NE(step.message.find("infeasible"), std::string::npos);
}

TEST(MpcStep, SingularModelIsAFailedStepWithAReason) {
  limb::LimbParams one_paddle = testing::paper_leg();
  one_paddle.contacts.pop_back();
  MpcParams params = testing::paper_mpc_params();
  params.limits.joint = {{-0.785, 2.051}, {-1.824, -0.01}};
  MpcController mpc(one_paddle, params);
  MeasuredState state;
  state.q = q2(0.3, 0.0);
  state.force = limb::ContactVector::Zero(2);
  MpcStep step;
  mpc.step(state, q2(0.01, 0.0), step);
  EXPECT_EQ(step.kind, StepKind::failed);
  EXPECT_NE(step.message.find("condition number"), std::string::npos);
}

TEST(MpcStep, NloptBackendGivesTheSameStep) {
  Fixture fx(0.35, 0.05);
  MpcParams a = testing::paper_mpc_params(), b = testing::paper_mpc_params();
  b.backend = qp::Backend::nlopt;
  MpcController ma(testing::paper_leg(), a), mb(testing::paper_leg(), b);
  MpcStep sa, sb;
  ma.step(fx.state, q2(0.02, 0.02), sa);
  mb.step(fx.state, q2(0.02, 0.02), sb);
  ASSERT_EQ(sa.kind, StepKind::hard);
  ASSERT_EQ(sb.kind, StepKind::hard);
  EXPECT_LE((sa.dx_eq - sb.dx_eq).lpNorm<Eigen::Infinity>(), 1e-6);
}

// An active-set solve that ends at its iteration cap is no answer: the step
// is NLopt's answer to the same QP, marked soft with the reason, not a
// failed (zero) step and never the capped iterate.
TEST(Mpc, AnActiveSetSolveAtItsIterationCapFallsBackToNlopt) {
  MpcParams capped = testing::paper_mpc_params();
  capped.active_set.max_iterations = 1;
  MpcController full(testing::paper_leg(), testing::paper_mpc_params()), one(testing::paper_leg(), capped);
  const Fixture fx(0.2, -0.1);
  const MeasuredState& state = fx.state;
  const limb::JointVector dq = q2(0.03, 0.03);  // far: the step limits bind, more than one iteration
  MpcStep hard, fallback;
  full.step(state, dq, hard);
  ASSERT_EQ(hard.kind, StepKind::hard) << hard.message;
  ASSERT_GT(hard.iterations, 1);
  one.step(state, dq, fallback);
  EXPECT_EQ(fallback.kind, StepKind::soft);
  EXPECT_EQ(fallback.status, qp::Status::optimal);
  EXPECT_NE(fallback.message.find("active-set QP max_iterations"), std::string::npos) << fallback.message;
  EXPECT_NE(fallback.message.find("NLopt"), std::string::npos) << fallback.message;
  EXPECT_LE((fallback.dx_eq - hard.dx_eq).lpNorm<Eigen::Infinity>(), 1e-6) << fallback.dx_eq.transpose() << " vs "
                                                                           << hard.dx_eq.transpose();
}

}  // namespace
}  // namespace limbmpc::mpc
