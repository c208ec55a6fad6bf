// The push-only holding force (limb::normal_holding_force): with as many
// contacts as joints it is the unique balance; with more it is the smallest
// balance that only pushes, checked against its closed form on random
// two-link, three-contact chains.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/LU>

#include "support/paper_leg.hpp"
#include "limb/equilibrium.hpp"
#include "limb/limb_test_support.hpp"

namespace limbmpc::limb {
namespace {

using limbmpc::testing::paper_leg;

// lambda_i >= 0: the push along contact i's inward normal (f_i = -lambda_i n_i).
Eigen::VectorXd pushes(const LimbModel& model, const JointVector& q, const ContactVector& f) {
  const ContactVector normals = model.contact_normals(q);
  Eigen::VectorXd lambda(model.contacts());
  for (int i = 0; i < model.contacts(); ++i)
    lambda[i] = -normals.segment<2>(kContactDim * i).dot(f.segment<2>(kContactDim * i));
  return lambda;
}

// Column i: the joint torques of a unit push along contact i's inward normal.
Eigen::MatrixXd push_matrix(const LimbModel& model, const JointVector& q) {
  const ContactVector normals = model.contact_normals(q);
  const ContactJacobian jac = model.contact_jacobian(q);
  Eigen::MatrixXd push(model.joints(), model.contacts());
  for (int i = 0; i < model.contacts(); ++i)
    push.col(i) = -jac.middleRows<2>(2 * i).transpose() * normals.segment<2>(2 * i);
  return push;
}

JointVector imbalance(const LimbModel& model, const JointVector& q, const ContactVector& f) {
  return model.gravity(q) + model.passive(q) - model.contact_jacobian(q).transpose() * f;
}

// The paper's leg with a third contact under the heel (0.473 m along the
// shank, 0.074 m below its axis).
LimbParams leg_with_heel() {
  LimbParams p = paper_leg();
  ContactParams heel = p.contacts[1];
  heel.distance = 0.473;
  heel.radius = 0.074;
  p.links[1].reach = 0.48;
  p.contacts.push_back(heel);
  return p;
}

TEST(NormalHoldingForce, TwoContactsOnTwoLinksIsTheUniqueBalance) {
  const LimbModel model(paper_leg());
  JointVector q(2);
  q << 0.628, 0.385;
  const ContactVector f = normal_holding_force(model, q);
  EXPECT_LT(imbalance(model, q, f).norm(), 1e-9);
  EXPECT_GT(pushes(model, q, f).minCoeff(), 0.0);
}

TEST(NormalHoldingForce, AHeelSupportPushesWhereTheLeastNormBalancePulls) {
  const LimbModel model(leg_with_heel());
  JointVector q(2);
  q << 0.628, 0.385;  // the paper's Goal 1
  // The least-norm balance of the three pushes needs one to pull here
  // (the case the function exists for); check that first.
  const Eigen::MatrixXd push = push_matrix(model, q);
  const Eigen::VectorXd least_norm =
      push.completeOrthogonalDecomposition().solve(Eigen::VectorXd(model.gravity(q)));
  ASSERT_LT(least_norm.minCoeff(), 0.0);

  const ContactVector f = normal_holding_force(model, q);
  EXPECT_LT(imbalance(model, q, f).norm(), 1e-8);
  EXPECT_GE(pushes(model, q, f).minCoeff(), 0.0);
}

// Placement asks every redundant support to press with at least f_break:
// at the start pose the two-contact balance leaves the heel unloaded.
TEST(NormalHoldingForce, RedundantSupportsPressWithAtLeastTheFloorWherePossible) {
  const LimbModel model(leg_with_heel());
  JointVector q(2);
  q << 0.2, -0.1;  // the paper's start
  const Eigen::VectorXd unloaded = pushes(model, q, normal_holding_force(model, q));
  ASSERT_LT(unloaded.minCoeff(), 5.0);
  const ContactVector f = normal_holding_force(model, q, 5.0);
  EXPECT_LT(imbalance(model, q, f).norm(), 1e-8);
  EXPECT_GE(pushes(model, q, f).minCoeff(), 5.0 - 1e-9);
  // With as many contacts as joints the balance is unique: the floor changes nothing.
  const LimbModel paper(paper_leg());
  EXPECT_LT((normal_holding_force(paper, q, 5.0) - normal_holding_force(paper, q)).norm(), 1e-12);
}

// Independent of the support enumeration: with two joints and three contacts
// every balance is lambda0 + t n, n spanning the push matrix's null space and
// orthogonal to the least-norm lambda0, so |lambda|^2 = |lambda0|^2 + t^2 and
// the smallest push-only balance is t = 0 clamped into the interval where
// every entry is >= 0.
TEST(NormalHoldingForce, RandomRedundantChainsMatchTheClosedForm) {
  std::mt19937 rng(20261221);
  int compared = 0;
  for (int trial = 0; trial < 200 && compared < 20; ++trial) {
    LimbParams p = testing::random_chain(rng, 2, GravityForm::energy_gradient);  // three contacts
    const LimbModel model(p);
    const JointVector q = testing::random_pose(rng, 2);
    const Eigen::MatrixXd push = push_matrix(model, q);
    const Eigen::VectorXd load = model.gravity(q);
    const auto decomposition = push.completeOrthogonalDecomposition();
    if (decomposition.rank() < 2) continue;
    const Eigen::VectorXd lambda0 = decomposition.solve(load);
    const Eigen::MatrixXd null_space = Eigen::FullPivLU<Eigen::MatrixXd>(push).kernel();
    ASSERT_EQ(null_space.cols(), 1);
    Eigen::VectorXd n = null_space.col(0).normalized();
    // Non-negative balances form the interval of t where lambda0 + t n >= 0.
    double lo = -INFINITY, hi = INFINITY;
    for (int i = 0; i < n.size(); ++i) {
      if (std::abs(n[i]) < 1e-12) {
        if (lambda0[i] < 0.0) lo = INFINITY;
        continue;
      }
      const double t = -lambda0[i] / n[i];
      if (n[i] > 0.0) lo = std::max(lo, t); else hi = std::min(hi, t);
    }
    const ContactVector f = normal_holding_force(model, q);
    if (lo > hi) {  // no push-only balance: the least-norm one is kept
      EXPECT_LT(pushes(model, q, f).minCoeff(), 0.0);
      continue;
    }
    const double t_star = std::max(lo, std::min(hi, 0.0));
    const double best = (lambda0 + t_star * n).norm();
    EXPECT_LT(imbalance(model, q, f).norm(), 1e-8 * (1.0 + load.norm()));
    EXPECT_GE(pushes(model, q, f).minCoeff(), -1e-9);
    EXPECT_NEAR(pushes(model, q, f).norm(), best, 1e-7 * (1.0 + best));
    ++compared;
  }
  EXPECT_GE(compared, 20);
}

}  // namespace
}  // namespace limbmpc::limb
