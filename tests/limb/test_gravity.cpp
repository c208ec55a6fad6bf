// Gravity (Eq. 20 and its energy-consistent twin) and passive moments.
#include <gtest/gtest.h>

#include <cmath>
#include <Eigen/QR>
#include <memory>

#include "support/paper_leg.hpp"
#include "limb/limb_test_support.hpp"

namespace limbmpc::limb {
namespace {

using limbmpc::testing::paper_leg;

using testing::central_difference;
using testing::relative_error;

// Centre of mass of link k, computed from scratch.
Vec2 centre_of_mass(const LimbParams& p, const JointVector& q, int k) {
  Vec2 c = Vec2::Zero();
  for (int j = 0; j < k; ++j) c += p.links[j].length * Vec2(std::cos(q[j]), std::sin(q[j]));
  return c + p.links[k].com_fraction * p.links[k].length * Vec2(std::cos(q[k]), std::sin(q[k]));
}

double potential_energy(const LimbParams& p, const JointVector& q) {
  double u = 0.0;
  for (std::size_t k = 0; k < p.links.size(); ++k)
    u += p.links[k].mass * p.gravity * centre_of_mass(p, q, static_cast<int>(k)).y();
  return u;
}

TEST(Gravity, Equation20ByHand) {
  const LimbModel model(paper_leg());
  const double qt = 0.628, qs = 0.385, ga = 9.81;
  const double mt = 12.3, ms = 4.95, lt = 0.42672, ls = 0.41402;
  JointVector q(2);
  q << qt, qs;
  const JointVector g = model.gravity(q);
  // Eq. 20, term by term as printed.
  EXPECT_NEAR(g[0], 0.5 * (lt * mt * std::cos(qt) + (ls * std::cos(qs) + 2 * lt * std::cos(qt)) * ms) * ga,
              1e-12);
  EXPECT_NEAR(g[1], 0.5 * ls * ga * ms * std::cos(qs), 1e-12);
  // And with numbers: 0.5*(0.42672*12.3*cos(0.628) + (0.41402*cos(0.385) + 2*0.42672*cos(0.628))*4.95)*9.81
  EXPECT_NEAR(g[0], 46.9169130, 1e-6);
  EXPECT_NEAR(g[1], 9.3164578, 1e-6);
}

TEST(Gravity, PaperFormIsTheGravityMomentAboutEachJoint) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const LimbParams p = testing::random_chain(rng, 1 + trial % kMaxJoints, GravityForm::paper_eq20);
    const LimbModel model(p);
    const JointVector q = testing::random_pose(rng, model.joints());
    const JointVector g = model.gravity(q);
    for (int i = 0; i < model.joints(); ++i) {
      double moment = 0.0;  // z-moment of the downward weights distal to joint i
      const Vec2 joint = model.joint_position(q, i);
      for (int k = i; k < model.joints(); ++k)
        moment += p.links[k].mass * p.gravity * (centre_of_mass(p, q, k) - joint).x();
      EXPECT_NEAR(g[i], moment, 1e-11 * std::max(1.0, std::abs(moment)));
    }
  }
}

TEST(Gravity, EnergyFormIsThePotentialGradient) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    const LimbParams p =
        testing::random_chain(rng, 1 + trial % kMaxJoints, GravityForm::energy_gradient);
    const LimbModel model(p);
    const JointVector q = testing::random_pose(rng, model.joints());
    const auto fd = central_difference(
        [&](const JointVector& v) { return Eigen::Matrix<double, 1, 1>(potential_energy(p, v)); }, q);
    EXPECT_LE(relative_error(Eigen::MatrixXd(model.gravity(q).transpose()), fd), 1e-8);
  }
}

TEST(Gravity, BothFormsBalanceTheSameForcesOnlyWhenConsistent) {
  // With energy-gradient gravity, g = J^T f is the true static balance: the
  // virtual work of gravity equals that of the contact forces. Check it by
  // computing f that balances g, and verifying the total moment about the hip
  // from weights and contact forces vanishes.
  const LimbParams p = [] {
    LimbParams lp = paper_leg();
    lp.gravity_form = GravityForm::energy_gradient;
    return lp;
  }();
  const LimbModel model(p);
  JointVector q(2);
  q << 0.4, -0.3;
  const ContactJacobian jac = model.contact_jacobian(q);
  const ContactVector f = jac.transpose().completeOrthogonalDecomposition().solve(model.gravity(q));
  const ContactVector x = model.contact_points(q);
  double hip_moment = 0.0;
  for (int i = 0; i < 2; ++i) {
    const Vec2 r = x.segment<2>(2 * i), fi = f.segment<2>(2 * i);
    hip_moment += r.x() * fi.y() - r.y() * fi.x();
  }
  for (int k = 0; k < 2; ++k) hip_moment -= p.links[k].mass * p.gravity * centre_of_mass(p, q, k).x();
  EXPECT_NEAR(hip_moment, 0.0, 1e-10);
}

TEST(Gravity, JacobianMatchesCentralDifferencesInBothForms) {
  std::mt19937 rng(9);
  for (const GravityForm form : {GravityForm::paper_eq20, GravityForm::energy_gradient}) {
    for (int trial = 0; trial < 100; ++trial) {
      const LimbModel model(testing::random_chain(rng, 1 + trial % kMaxJoints, form));
      const JointVector q = testing::random_pose(rng, model.joints());
      const auto fd = central_difference([&](const JointVector& v) { return model.gravity(v); }, q);
      EXPECT_LE(relative_error(Eigen::MatrixXd(model.gravity_jacobian(q)), fd), 1e-6);
    }
  }
}

TEST(PassiveMoment, RelativeSpringIsAPotentialGradient) {
  JointVector k(3), rest(3);
  k << 5.0, 12.0, 2.0;
  rest << 0.1, -0.4, 0.2;
  const RelativeJointSpring spring(k, rest);
  auto energy = [&](const JointVector& q) {
    double e = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double theta = i == 0 ? q[0] : q[i] - q[i - 1];
      e += 0.5 * k[i] * (theta - rest[i]) * (theta - rest[i]);
    }
    return Eigen::Matrix<double, 1, 1>(e);
  };
  JointVector q(3);
  q << 0.3, -0.2, 0.5;
  EXPECT_LE(relative_error(Eigen::MatrixXd(spring.moment(q).transpose()), central_difference(energy, q)), 1e-8);
  const auto fd = central_difference([&](const JointVector& v) { return spring.moment(v); }, q);
  EXPECT_LE(relative_error(Eigen::MatrixXd(spring.jacobian(q)), fd), 1e-8);

  std::mt19937 rng(1);
  LimbParams p = testing::random_chain(rng, 3, GravityForm::paper_eq20);
  p.passive = std::make_shared<RelativeJointSpring>(k, rest);
  const LimbModel model(p);
  EXPECT_LE(relative_error(model.passive(q), spring.moment(q)), 1e-15);
  EXPECT_LE(relative_error(model.passive_jacobian(q), spring.jacobian(q)), 1e-15);
}

}  // namespace
}  // namespace limbmpc::limb
