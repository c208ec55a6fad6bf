// Contact kinematics: Eqs. 21-22, the contact Jacobian and its derivative.
#include <gtest/gtest.h>

#include <cmath>

#include "support/paper_leg.hpp"
#include "limb/limb_test_support.hpp"

namespace limbmpc::limb {
namespace {

using limbmpc::testing::paper_leg;

using testing::central_difference;
using testing::relative_error;

TEST(Kinematics, ContactPointsMatchEquations21And22) {
  const LimbModel model(paper_leg());
  const double qt = 0.37, qs = -0.52;
  JointVector q(2);
  q << qt, qs;
  const auto& p = model.params();
  const double rt = p.links[0].radius, rs = p.links[1].radius, lt = p.links[0].length;
  const double dt = p.contacts[0].distance, ds = p.contacts[1].distance;
  const ContactVector x = model.contact_points(q);
  // Eq. 21
  EXPECT_NEAR(x[0], rt * std::cos(-M_PI / 2 + qt) + dt * std::cos(qt), 1e-15);
  EXPECT_NEAR(x[1], rt * std::sin(-M_PI / 2 + qt) + dt * std::sin(qt), 1e-15);
  // Eq. 22
  EXPECT_NEAR(x[2], rs * std::cos(-M_PI / 2 + qs) + ds * std::cos(qs) + lt * std::cos(qt), 1e-15);
  EXPECT_NEAR(x[3], rs * std::sin(-M_PI / 2 + qs) + ds * std::sin(qs) + lt * std::sin(qt), 1e-15);
}

TEST(Kinematics, NormalsPointOutOfTheUndersideAndTangentsAlongTheLink) {
  const LimbModel model(paper_leg());
  JointVector q(2);
  q << 0.3, -0.2;
  const ContactVector x = model.contact_points(q), n = model.contact_normals(q),
                      c = model.contact_tangents(q);
  for (int i = 0; i < 2; ++i) {
    const Vec2 ni = n.segment<2>(2 * i), ci = c.segment<2>(2 * i);
    EXPECT_NEAR(ni.norm(), 1.0, 1e-15);
    EXPECT_NEAR(ci.norm(), 1.0, 1e-15);
    EXPECT_NEAR(ni.dot(ci), 0.0, 1e-15);
    // The contact minus the radius times the outward normal lies on the link axis.
    const int link = model.params().contacts[i].link;
    const Vec2 axis_point = x.segment<2>(2 * i) - model.params().links[link].radius * ni;
    const Vec2 from_joint = axis_point - model.joint_position(q, link);
    EXPECT_NEAR(from_joint.dot(ci), model.params().contacts[i].distance, 1e-14);
    EXPECT_NEAR(from_joint.dot(ni), 0.0, 1e-14);
    // The underside of a near-horizontal leg faces down.
    EXPECT_LT(ni.y(), -0.9);
  }
}

TEST(Kinematics, JacobianMatchesCentralDifferences) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const int m = 1 + trial % kMaxJoints;
    const LimbModel model(trial % 3 == 0 ? paper_leg()
                                         : testing::random_chain(rng, m, GravityForm::paper_eq20));
    const JointVector q = trial % 3 == 0 ? testing::random_leg_pose(rng)
                                         : testing::random_pose(rng, model.joints());
    const auto fd = central_difference([&](const JointVector& v) { return model.contact_points(v); }, q);
    EXPECT_LE(relative_error(Eigen::MatrixXd(model.contact_jacobian(q)), fd), 1e-6) << "trial " << trial;
  }
}

TEST(Kinematics, JacobianTransposeDerivativeMatchesCentralDifferences) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    const LimbModel model(testing::random_chain(rng, 1 + trial % kMaxJoints, GravityForm::paper_eq20));
    const JointVector q = testing::random_pose(rng, model.joints());
    const ContactVector f = ContactVector::Random(model.contact_rows()) * 100.0;
    const auto fd = central_difference(
        [&](const JointVector& v) { return JointVector(model.contact_jacobian(v).transpose() * f); }, q);
    EXPECT_LE(relative_error(Eigen::MatrixXd(model.jacobian_transpose_derivative(q, f)), fd), 1e-6);
  }
}

TEST(Kinematics, RejectsNonPhysicalParameters) {
  auto expect_invalid = [](auto mutate, const char* field) {
    LimbParams p = paper_leg();
    mutate(p);
    try {
      validate(p);
      ADD_FAILURE() << "accepted invalid " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  expect_invalid([](LimbParams& p) { p.links[0].mass = -1.0; }, "links[0].mass");
  expect_invalid([](LimbParams& p) { p.links[1].length = 0.0; }, "links[1].length");
  expect_invalid([](LimbParams& p) { p.contacts[1].distance = 0.5; }, "contacts[1].distance");
  expect_invalid([](LimbParams& p) { p.contacts[0].link = 2; }, "contacts[0].link");
  expect_invalid([](LimbParams& p) { p.contacts[0].stiffness(0, 0) = -5.0; }, "contacts[0].stiffness");
  expect_invalid([](LimbParams& p) { p.links[0].com_fraction = 1.5; }, "links[0].com_fraction");
  expect_invalid([](LimbParams& p) { p.links.clear(); }, "links");
}

}  // namespace
}  // namespace limbmpc::limb
