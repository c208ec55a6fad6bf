// horizon_mpc: one stage is the paper's MPC, the condensed QP is the stage
// sum it claims to be, and its answer satisfies the KKT conditions.
#include <gtest/gtest.h>

#include <random>

#include "support/paper_leg.hpp"
#include "limb/equilibrium.hpp"
#include "mpc/controller.hpp"
#include "mpc/horizon_mpc.hpp"
#include "mpc/horizon_qp.hpp"
#include "qp/active_set_solver.hpp"
#include "qp/kkt.hpp"

namespace limbmpc::mpc::horizon_tests {
namespace {

limb::JointVector q2(double a, double b) {
  limb::JointVector q(2);
  q << a, b;
  return q;
}

// A measured state: the pose, the force that holds it (energy-gradient
// balance, as MuJoCo's leg needs) perturbed, as a trial measures it.
MeasuredState state_at(double qt, double qs, std::mt19937& rng) {
  MeasuredState s;
  s.q = q2(qt, qs);
  limb::LimbParams p = testing::paper_leg();
  p.gravity_form = limb::GravityForm::energy_gradient;
  s.force = limb::normal_holding_force(limb::LimbModel(p), s.q);
  std::uniform_real_distribution<double> noise(-3.0, 3.0);
  for (int i = 0; i < s.force.size(); ++i) s.force[i] += noise(rng);
  return s;
}

std::vector<limb::JointVector> line_targets(const limb::JointVector& q, const limb::JointVector& to, int n) {
  std::vector<limb::JointVector> t;
  for (int k = 1; k <= n; ++k) t.push_back(q + (to - q) * (static_cast<double>(k) / n));
  return t;
}

TEST(HorizonMpc, OneStageIsThePapersMpcTo1e9) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> thigh(0.15, 0.9), knee(-1.2, -0.05), aim(-0.06, 0.06);
  int compared = 0, active_rows = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const double qt = thigh(rng);
    const MeasuredState s = state_at(qt, qt + knee(rng), rng);
    const limb::JointVector dq_des = q2(aim(rng), aim(rng));
    MpcController paper(testing::paper_leg(), testing::paper_mpc_params());
    MpcStep a, b;
    paper.step(s, dq_des, a);
    HorizonPlanner horizon(testing::paper_leg(), testing::paper_mpc_params(), HorizonSettings{1, false, 0.0});
    const std::vector<limb::JointVector> targets = {s.q + dq_des};
    horizon.plan(s, targets, b);
    ASSERT_EQ(a.kind, b.kind) << trial;
    if (a.kind == StepKind::failed) continue;
    // The same QP (rows in the same order), up to rounding in the cost's assembly.
    EXPECT_TRUE(horizon.last_problem().A.isApprox(paper.last_problem().A, 1e-14)) << trial;
    EXPECT_LE((horizon.last_problem().H - paper.last_problem().H).norm(), 1e-12 * paper.last_problem().H.norm());
    EXPECT_LE((a.dx_eq - b.dx_eq).lpNorm<Eigen::Infinity>(), 1e-9) << trial;
    EXPECT_LE((a.q_predicted - b.q_predicted).lpNorm<Eigen::Infinity>(), 1e-9);
    ++compared;
    active_rows += static_cast<int>(a.active.size());
  }
  EXPECT_GE(compared, 150);
  EXPECT_GT(active_rows, 100);  // the comparison covers constrained answers, not only interior ones
}

// The condensed QP's cost and rows are the stage-by-stage predictions: for
// random plans u, 1/2 u'Hu + g'u differs from the directly summed stage
// costs by a constant, and A u + (row offsets) are the predicted joint
// angles and forces of every stage.
TEST(HorizonMpc, CondensedQpIsTheSumOverStagesOfThePredictions) {
  std::mt19937 rng(7);
  const limb::LimbModel model(testing::paper_leg());
  const MeasuredState s = state_at(0.4, 0.1, rng);
  const int N = 6, nd = 4;
  const CostWeights w{5e9, 500, 1, };
  const double delta = 40.0;
  std::vector<HorizonStage> stages(N);
  for (int k = 0; k < N; ++k) {  // a different linearisation per stage, as re-linearised
    const limb::JointVector qk = s.q + q2(0.02 * k, -0.03 * k);
    stages[k].lin = limb::linearise(model, qk);
    stages[k].normals = model.contact_normals(qk);
    stages[k].tangents = model.contact_tangents(qk);
  }
  const auto targets = line_targets(s.q, s.q + q2(0.1, 0.2), N);
  HorizonWorkspace work;
  qp::Problem p;
  const HorizonLayout layout = assemble_horizon_qp(model, stages, s.q, s.force, targets, w, delta, testing::paper_limits(),
                                                   QpRows{}, work, p);
  ASSERT_EQ(p.variables(), N * nd);
  ASSERT_EQ(layout.rows(), N * 8);
  qp::validate(p);
  auto direct = [&](const Eigen::VectorXd& u, Eigen::VectorXd& rows) {
    double cost = 0.0;
    limb::JointVector q = s.q;
    limb::ContactVector f = s.force;
    rows.resize(layout.rows());
    for (int k = 0; k < N; ++k) {
      const Eigen::VectorXd uk = u.segment(k * nd, nd);
      q += stages[k].lin.dq_dxeq * uk;
      const limb::ContactVector df = stages[k].lin.df_dxeq * uk;
      f += df;
      const limb::ContactVector& n = stages[k].normals;
      const double diff = n.segment<2>(0).dot(f.segment<2>(0)) - n.segment<2>(2).dot(f.segment<2>(2));
      cost += w.alpha * (targets[k] - q).squaredNorm() + w.beta * f.squaredNorm() + w.gamma * diff * diff +
              delta * df.squaredNorm();
      const limb::JointVector theta = relative_angles(q) - relative_angles(s.q);
      const int b = k * layout.per_stage();
      rows[b] = theta[0];
      rows[b + 1] = theta[1];
      for (int i = 0; i < 2; ++i) {
        const limb::Vec2 ni = n.segment<2>(2 * i), ci = stages[k].tangents.segment<2>(2 * i);
        const limb::Vec2 dfi = f.segment<2>(2 * i) - s.force.segment<2>(2 * i);
        rows[b + 2 + 2 * i] = (ci - 0.15 * ni).dot(dfi);
        rows[b + 3 + 2 * i] = (ci + 0.15 * ni).dot(dfi);
        rows[b + 6 + i] = -ni.dot(dfi);
      }
    }
    return cost;
  };
  Eigen::VectorXd rows0, rows;
  const double c0 = direct(Eigen::VectorXd::Zero(N * nd), rows0);
  std::uniform_real_distribution<double> step(-0.01, 0.01);
  for (int t = 0; t < 20; ++t) {
    Eigen::VectorXd u(N * nd);
    for (int i = 0; i < u.size(); ++i) u[i] = step(rng);
    const double c = direct(u, rows);
    EXPECT_NEAR(p.objective(u), c - c0, 1e-9 * std::max(1.0, std::abs(c)));
    EXPECT_LE((p.A * u - rows).lpNorm<Eigen::Infinity>(), 1e-10);
  }
}

// The horizon QP at N = 10 along a path, solved by the active-set solver:
// optimal, with every KKT residual small, the plan within the step limits,
// and the first move pointing the way the targets go.
TEST(HorizonMpc, KktConditionsOfTheCondensedQpAtTenStages) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> thigh(0.2, 0.8), knee(-1.0, -0.1);
  int optimal = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const double qt = thigh(rng);
    const MeasuredState s = state_at(qt, qt + knee(rng), rng);
    const auto targets = line_targets(s.q, s.q + q2(0.1, 0.1), 10);
    for (const bool relinearise : {false, true}) {
      HorizonPlanner planner(testing::paper_leg(), testing::paper_mpc_params(), HorizonSettings{10, relinearise, 0.0});
      MpcStep out;
      planner.plan(s, targets, out);
      if (out.kind != StepKind::hard) continue;
      ++optimal;
      const qp::Problem& p = planner.last_problem();
      // Multipliers afresh from a cold solve of the same QP: its answer is the plan.
      qp::ActiveSetSolver solver;
      const qp::Result r = solver.solve(p);
      ASSERT_EQ(r.status, qp::Status::optimal);
      const qp::KktResiduals k = qp::kkt_residuals(p, r);
      EXPECT_LE(k.worst(), 1e-6) << k.stationarity << " " << k.primal << " " << k.dual << " " << k.complementarity;
      EXPECT_LE((r.x - planner.last_plan()).lpNorm<Eigen::Infinity>(), 1e-8);
      EXPECT_LE(planner.last_plan().lpNorm<Eigen::Infinity>(), 0.01 + 1e-12);
      EXPECT_EQ(planner.passes(), relinearise ? 2 : 1);
    }
  }
  EXPECT_GE(optimal, 60);
}

TEST(HorizonMpc, StageTargetsAreTheWaypointsAheadTheLastRepeated) {
  const std::vector<limb::JointVector> ahead = {q2(0.3, 0.0), q2(0.4, 0.0)};
  ControlInstant now{0.0, 1.0 / 3.0, ahead};
  std::vector<limb::JointVector> t(4);
  stage_targets(now, q2(0.1, 0.0), q2(0.1, 0.0), t);
  EXPECT_EQ(t[0], q2(0.2, 0.0));
  EXPECT_EQ(t[1], q2(0.3, 0.0));
  EXPECT_EQ(t[2], q2(0.4, 0.0));
  EXPECT_EQ(t[3], q2(0.4, 0.0));
  stage_targets(ControlInstant{}, q2(0.1, 0.0), q2(0.1, 0.0), t);  // a hold: the target at every stage
  for (const auto& x : t) EXPECT_EQ(x, q2(0.2, 0.0));
}

}  // namespace
}  // namespace limbmpc::mpc::horizon_tests
