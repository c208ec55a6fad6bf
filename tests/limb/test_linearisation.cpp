// The linear model (Eq. 17, Eq. 19) against finite differences of the
// equilibrium solver, and the solver itself (Eq. 14).
#include <gtest/gtest.h>

#include <cmath>

#include "support/paper_leg.hpp"
#include "limb/equilibrium.hpp"
#include "limb/limb_test_support.hpp"
#include "limb/linearisation.hpp"
#include "limb/planar_leg_passive.hpp"
#include "limb/riener_edrich_passive.hpp"

namespace limbmpc::limb {
namespace {

using limbmpc::testing::paper_leg;

using testing::relative_error;

// x_eq that holds q in equilibrium with the minimum-norm force.
ContactVector holding_equilibrium(const LimbModel& model, const JointVector& q) {
  return equilibrium_positions(model, q, minimum_norm_holding_force(model, q));
}

struct Derivatives {
  Eigen::MatrixXd dq_dxeq, df_dxeq;
};

// Central differences of q*(x_eq) and f(x_eq) = K (x_eq - x(q*(x_eq))),
// Richardson-extrapolated to fourth order: near a straight knee dq/dx_eq
// reaches ~60 rad/m and plain central differences are too coarse.
Derivatives central_equilibrium_difference(const LimbModel& model, const JointVector& q0,
                                           JacobianMode mode, double h) {
  const ContactVector xeq0 = holding_equilibrium(model, q0);
  const int nd = model.contact_rows();
  Derivatives d{Eigen::MatrixXd(model.joints(), nd), Eigen::MatrixXd(nd, nd)};
  EquilibriumOptions options;
  options.jacobian = mode;
  options.residual_tolerance = 1e-12;
  for (int k = 0; k < nd; ++k) {
    ContactVector xp = xeq0, xm = xeq0;
    xp[k] += h;
    xm[k] -= h;
    const EquilibriumResult rp = solve_equilibrium(model, xp, q0, options);
    const EquilibriumResult rm = solve_equilibrium(model, xm, q0, options);
    EXPECT_TRUE(rp.converged && rm.converged) << "residuals " << rp.residual << ", " << rm.residual;
    d.dq_dxeq.col(k) = (rp.q - rm.q) / (2 * h);
    const ContactVector fp = model.stiffness() * (xp - model.contact_points(rp.q));
    const ContactVector fm = model.stiffness() * (xm - model.contact_points(rm.q));
    d.df_dxeq.col(k) = (fp - fm) / (2 * h);
  }
  return d;
}

Derivatives differentiate_equilibrium(const LimbModel& model, const JointVector& q0,
                                      JacobianMode mode, double h = 2e-6) {
  const Derivatives coarse = central_equilibrium_difference(model, q0, mode, h);
  const Derivatives fine = central_equilibrium_difference(model, q0, mode, h / 2);
  return {(4 * fine.dq_dxeq - coarse.dq_dxeq) / 3, (4 * fine.df_dxeq - coarse.df_dxeq) / 3};
}

TEST(Linearisation, MatchesTheAuthorsClosedFormAtTheStartPose) {
  // Entries of dq/dx_eq evaluated from the authors' symbolic closed form for
  // the two-link leg (their public repository gt-ros-pkg/hrl-haptic-manip,
  // branch lmpc, hrl_lmpc/robotic_repositioning), for the paper leg,
  // K = 1000 N/m, q = (0.2, -0.1).
  const LimbModel model(paper_leg());
  JointVector q(2);
  q << 0.2, -0.1;
  const Linearisation lin = linearise(model, q);
  EXPECT_NEAR(lin.dq_dxeq(0, 0), 0.2503802134445087, 1e-12);
  EXPECT_NEAR(lin.dq_dxeq(0, 1), 2.4946311578168565, 1e-12);
  EXPECT_NEAR(lin.dq_dxeq(1, 0), -0.44041981539207703, 1e-12);
  EXPECT_NEAR(lin.dq_dxeq(1, 1), -4.388066368673029, 1e-12);
  EXPECT_NEAR(lin.dq_dxeq(1, 2), 5.887896877556365, 1e-12);
}

TEST(Linearisation, Equation19IsKTimesIMinusJdqdx) {
  const LimbModel model(paper_leg());
  JointVector q(2);
  q << 0.5, 0.1;
  const Linearisation lin = linearise(model, q);
  const ContactMatrix expected =
      model.stiffness() * (ContactMatrix::Identity(4, 4) - model.contact_jacobian(q) * lin.dq_dxeq);
  EXPECT_LE(relative_error(lin.df_dxeq, expected), 1e-15);
  // Eq. 16: the stiffness matrix times dq/dx_eq gives J^T K.
  EXPECT_LE(relative_error(lin.stiffness * lin.dq_dxeq,
                           model.contact_jacobian(q).transpose() * model.stiffness()),
            1e-13);
}

TEST(Linearisation, Equation17MatchesFiniteDifferencesOfFrozenJacobianEquilibriumOnTheLeg) {
  // Eq. 14 with J held constant is exactly the system Eq. 17 differentiates.
  std::mt19937 rng(2024);
  for (const GravityForm form : {GravityForm::paper_eq20, GravityForm::energy_gradient}) {
    LimbParams p = paper_leg();
    p.gravity_form = form;
    const LimbModel model(p);
    for (int trial = 0; trial < 120; ++trial) {
      const JointVector q = testing::random_leg_pose(rng);
      const Linearisation lin = linearise(model, q);
      const Derivatives fd = differentiate_equilibrium(model, q, JacobianMode::frozen);
      EXPECT_LE(relative_error(Eigen::MatrixXd(lin.dq_dxeq), fd.dq_dxeq), 1e-5)
          << "q = " << q.transpose();
      EXPECT_LE(relative_error(Eigen::MatrixXd(lin.df_dxeq), fd.df_dxeq), 1e-5)
          << "q = " << q.transpose();
    }
  }
}

// dh/dq enters Eq. 17: with Riener & Edrich's passive moments in h(q) the
// linearisation is still the derivative of the frozen-Jacobian equilibrium.
TEST(Linearisation, Equation17WithPassiveMomentsMatchesFiniteDifferences) {
  std::mt19937 rng(31);
  for (const GravityForm form : {GravityForm::paper_eq20, GravityForm::energy_gradient}) {
    for (const double scale : {1.0, 2.0}) {
      LimbParams p = paper_leg();
      p.gravity_form = form;
      p.passive = std::make_shared<PlanarLegPassive>(std::make_shared<RienerEdrichPassive>(scale), -0.31, form);
      const LimbModel model(p);
      for (int trial = 0; trial < 40; ++trial) {
        const JointVector q = testing::random_leg_pose(rng);
        const Linearisation lin = linearise(model, q);
        const Derivatives fd = differentiate_equilibrium(model, q, JacobianMode::frozen);
        EXPECT_LE(relative_error(Eigen::MatrixXd(lin.dq_dxeq), fd.dq_dxeq), 1e-5) << "q = " << q.transpose();
        EXPECT_LE(relative_error(Eigen::MatrixXd(lin.df_dxeq), fd.df_dxeq), 1e-5) << "q = " << q.transpose();
      }
    }
  }
}

TEST(Linearisation, Equation17MatchesFiniteDifferencesOnRandomChains) {
  std::mt19937 rng(99);
  int checked = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const LimbModel model(testing::random_chain(rng, 1 + trial % 4, GravityForm::energy_gradient));
    const JointVector q = testing::random_pose(rng, model.joints());
    Linearisation lin;
    try {
      lin = linearise(model, q);
    } catch (const SingularLinearisation&) {
      continue;  // a random chain may be under-supported
    }
    const Derivatives fd = differentiate_equilibrium(model, q, JacobianMode::frozen);
    EXPECT_LE(relative_error(Eigen::MatrixXd(lin.dq_dxeq), fd.dq_dxeq), 1e-5);
    EXPECT_LE(relative_error(Eigen::MatrixXd(lin.df_dxeq), fd.df_dxeq), 1e-5);
    ++checked;
  }
  EXPECT_GE(checked, 90);
}

TEST(Linearisation, GeometricStiffnessGivesTheExactDerivativeOfTrueEquilibrium) {
  std::mt19937 rng(77);
  LimbParams p = paper_leg();
  p.gravity_form = GravityForm::energy_gradient;
  const LimbModel model(p);
  double worst_eq17 = 0.0;
  for (int trial = 0; trial < 100; ++trial) {
    const JointVector q = testing::random_leg_pose(rng);
    const ContactVector f = minimum_norm_holding_force(model, q);
    LinearisationOptions options;
    options.include_geometric_stiffness = true;
    const Linearisation exact = linearise(model, q, options, &f);
    const Derivatives fd = differentiate_equilibrium(model, q, JacobianMode::full);
    EXPECT_LE(relative_error(Eigen::MatrixXd(exact.dq_dxeq), fd.dq_dxeq), 1e-5);
    EXPECT_LE(relative_error(Eigen::MatrixXd(exact.df_dxeq), fd.df_dxeq), 1e-5);
    worst_eq17 = std::max(worst_eq17, relative_error(Eigen::MatrixXd(linearise(model, q).dq_dxeq), fd.dq_dxeq));
  }
  // The constant-Jacobian approximation is visibly different from the exact
  // derivative: this test would not notice if the two were the same code.
  EXPECT_GT(worst_eq17, 1e-3);
}

TEST(Equilibrium, SolverReachesTightResidualFromADistantGuess) {
  std::mt19937 rng(5);
  const LimbModel model(paper_leg());
  for (int trial = 0; trial < 100; ++trial) {
    const JointVector q_true = testing::random_leg_pose(rng);
    const ContactVector x_eq = holding_equilibrium(model, q_true);
    // From 0.05 rad away: near a straight knee the chain has neighbouring
    // equilibria, so only require that a true equilibrium was found.
    JointVector far = q_true;
    far[0] += 0.05;
    far[1] -= 0.05;
    const EquilibriumResult r = solve_equilibrium(model, x_eq, far);
    ASSERT_TRUE(r.converged) << "residual " << r.residual;
    EXPECT_LE(r.residual, 1e-10);
    EXPECT_LE(equilibrium_residual(model, x_eq, r.q, r.q).lpNorm<Eigen::Infinity>(), 1e-10);
    // From 1 mrad away it must come back to the pose that was held.
    JointVector near = q_true;
    near[0] -= 1e-3;
    near[1] += 1e-3;
    const EquilibriumResult back = solve_equilibrium(model, x_eq, near);
    ASSERT_TRUE(back.converged);
    EXPECT_LE((back.q - q_true).lpNorm<Eigen::Infinity>(), 1e-9) << "q = " << q_true.transpose();
  }
}

TEST(Equilibrium, PaddlePlacementHoldsTheStartPose) {
  LimbParams p = paper_leg();
  p.gravity_form = GravityForm::energy_gradient;
  const LimbModel model(p);
  JointVector start(2);
  start << 0.2, -0.1;
  const ContactVector f = minimum_norm_holding_force(model, start);
  const ContactVector x_eq = equilibrium_positions(model, start, f);
  EXPECT_LE(equilibrium_residual(model, x_eq, start, start).lpNorm<Eigen::Infinity>(), 1e-12);
  // The paddles push up into the leg: each force opposes the outward normal.
  const ContactVector n = model.contact_normals(start);
  for (int i = 0; i < 2; ++i) EXPECT_LT(n.segment<2>(2 * i).dot(f.segment<2>(2 * i)), 0.0);
}

LimbParams shank_unsupported() {
  LimbParams p = paper_leg();
  p.contacts.pop_back();  // only the thigh paddle: nothing holds the shank
  return p;
}

TEST(Linearisation, SingularConfigurationIsAClearError) {
  const LimbModel model(shank_unsupported());
  JointVector q(2);
  q << 0.3, 0.0;  // the shank's gravity stiffness vanishes when it is horizontal
  try {
    linearise(model, q);
    FAIL() << "expected SingularLinearisation";
  } catch (const SingularLinearisation& e) {
    EXPECT_FALSE(std::isfinite(e.condition_number()) && e.condition_number() < 1e10);
    EXPECT_NE(std::string(e.what()).find("condition number"), std::string::npos) << e.what();
  }
}

TEST(Linearisation, BadlyConditionedConfigurationIsAClearError) {
  const LimbModel model(shank_unsupported());
  JointVector q(2);
  q << 0.3, 1e-12;
  try {
    linearise(model, q);
    FAIL() << "expected SingularLinearisation";
  } catch (const SingularLinearisation& e) {
    EXPECT_TRUE(std::isfinite(e.condition_number()));
    EXPECT_GT(e.condition_number(), 1e10);
  }
  // The same matrix is accepted when the caller allows the conditioning.
  LinearisationOptions loose;
  loose.max_condition_number = 1e20;
  EXPECT_NO_THROW(linearise(model, q, loose));
}

}  // namespace
}  // namespace limbmpc::limb
