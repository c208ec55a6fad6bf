// Passive joint moments: Riener & Edrich's published values and signs, the
// Jacobians against finite differences, and h(q) / dh/dq of the two-link leg
// in both gravity forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/paper_leg.hpp"
#include "limb/anderson_passive.hpp"
#include "limb/limb_model.hpp"
#include "limb/planar_leg_passive.hpp"
#include "limb/riener_edrich_passive.hpp"

namespace limbmpc::limb {
namespace {

using limbmpc::testing::paper_leg;

constexpr double kRad = std::numbers::pi / 180.0;

TEST(RienerEdrich, HipMomentsAtThePublishedAngles) {
  // M_H with the knee straight at 0 / 30 / 60 / 90 deg of hip flexion, and
  // with the knee at 60 deg: the hamstrings resist a straight-leg raise.
  const double straight[] = {8.6, -1.0, -15.7, -51.4}, bent[] = {10.6, 6.0, 2.0, -7.3};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(RienerEdrichPassive::paper_moments(30.0 * i, 0.0, 0.0).moment[0], straight[i], 0.06) << i;
    EXPECT_NEAR(RienerEdrichPassive::paper_moments(30.0 * i, 60.0, 0.0).moment[0], bent[i], 0.06) << i;
  }
}

TEST(RienerEdrich, SceneCoordinatesMapToThePapersSenses) {
  const RienerEdrichPassive model;
  // 30 deg hip flexion, 20 deg knee flexion, 10 deg plantarflexion.
  const LegJoints q(30 * kRad, -20 * kRad, -10 * kRad);
  const auto paper = RienerEdrichPassive::paper_moments(30.0, 20.0, 10.0).moment;
  const LegTorques t = model.torque(q);
  EXPECT_DOUBLE_EQ(t[0], paper[0]);   // hip flexion moment drives the hip angle up
  EXPECT_DOUBLE_EQ(t[1], -paper[1]);  // knee flexion moment drives shank - thigh down
  EXPECT_DOUBLE_EQ(t[2], -paper[2]);  // plantarflexion moment drives the ankle down
  // The knee resists hyperextension: near straight the knee is pushed to flex.
  EXPECT_LT(model.torque(LegJoints(0.0, -0.01, -0.3))[1], 0.0);
  // A relaxed foot rests plantarflexed (18 deg with the knee straight).
  EXPECT_NEAR(passive_rest_ankle(model), -18.0 * kRad, 0.5 * kRad);
}

TEST(RienerEdrich, HyperextensionTermIsTheTenthDegreeOne) {
  // c = 0.150 per degree: the term still acts 10 deg into flexion
  // (exp(2.220 - 1.5) = 2.05 N m), where c = 1.50 would leave 1e-6 N m.
  const double with = RienerEdrichPassive::paper_moments(0.0, 10.0, 0.0).moment[1];
  const double e3 = std::exp(1.800 - 0.0352 * 10.0), e4 = std::exp(-3.971 + 0.0495 * 10.0);
  EXPECT_NEAR(with - (e3 - e4 - 4.820), std::exp(2.220 - 0.150 * 10.0), 1e-12);
}

void expect_jacobian_matches_differences(const LegPassiveModel& model, const LegJoints& q) {
  const LegJacobian analytic = model.jacobian(q);
  const double h = 1e-6;
  for (int j = 0; j < 3; ++j) {
    LegJoints up = q, down = q;
    up[j] += h;
    down[j] -= h;
    const LegTorques numeric = (model.torque(up) - model.torque(down)) / (2 * h);
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(analytic(i, j), numeric[i], 1e-5 * std::max(1.0, std::abs(numeric[i]))) << i << "," << j;
  }
}

TEST(PassiveModels, JacobiansMatchFiniteDifferencesOverTheRange) {
  const RienerEdrichPassive re(1.7);
  const AndersonPassive an(1.3);
  for (double hip : {-0.3, 0.2, 0.9, 1.6})
    for (double knee : {-1.5, -0.6, -0.05})
      for (double ankle : {-0.4, 0.0, 0.5}) {
        expect_jacobian_matches_differences(re, LegJoints(hip, knee, ankle));
        expect_jacobian_matches_differences(an, LegJoints(hip, knee, ankle));
      }
}

TEST(PassiveModels, ScaleMultipliesTheTorque) {
  const LegJoints q(0.4, -0.3, -0.2);
  EXPECT_NEAR((RienerEdrichPassive(2.0).torque(q) - 2.0 * RienerEdrichPassive(1.0).torque(q)).norm(), 0.0, 1e-12);
  EXPECT_EQ(make_leg_passive(PassiveModelKind::none, 1.0), nullptr);
  EXPECT_THROW(make_leg_passive(PassiveModelKind::riener_edrich, -1.0), std::invalid_argument);
}

TEST(Anderson, LimitTorquesActOnlyNearTheEndsOfTheRange) {
  const AndersonPassive model;
  EXPECT_LT(model.torque(LegJoints(0.3, -0.5, 0.0)).cwiseAbs().maxCoeff(), 0.1);
  EXPECT_LT(model.torque(LegJoints(2.0, -0.5, 0.0))[0], -5.0);  // deep hip flexion pushed back
  EXPECT_GT(model.torque(LegJoints(-0.9, -0.5, 0.0))[0], 5.0);  // hip hyperextension pushed forward
  EXPECT_LT(model.torque(LegJoints(0.3, 0.2, 0.0))[1], -1.0);   // knee hyperextension pushed to flex
}

LimbParams leg_with(GravityForm form, double ankle) {
  LimbParams p = paper_leg();
  p.gravity_form = form;
  p.passive = std::make_shared<PlanarLegPassive>(std::make_shared<RienerEdrichPassive>(1.0), ankle, form);
  return p;
}

TEST(PlanarLegPassive, HIsMinusTheJointTorquesInEachGravityForm) {
  const RienerEdrichPassive re;
  for (const auto form : {GravityForm::paper_eq20, GravityForm::energy_gradient}) {
    const LimbModel model(leg_with(form, -0.3));
    for (double thigh : {0.2, 0.628, 0.942})
      for (double shank : {-0.443, -0.1, 0.385}) {
        JointVector q(2);
        q << thigh, shank;
        const LegTorques tau = re.torque(LegJoints(thigh, shank - thigh, -0.3));
        const JointVector h = model.passive(q);
        if (form == GravityForm::paper_eq20) {
          EXPECT_NEAR(h[0], -tau[0], 1e-12);
          EXPECT_NEAR(h[1], -tau[1], 1e-12);
        } else {
          // Absolute angles: the knee torque turns the shank and, reacted, the thigh.
          EXPECT_NEAR(h[0], -(tau[0] - tau[1]), 1e-12);
          EXPECT_NEAR(h[1], -tau[1], 1e-12);
        }
      }
  }
}

TEST(PlanarLegPassive, DhDqMatchesFiniteDifferences) {
  for (const auto form : {GravityForm::paper_eq20, GravityForm::energy_gradient}) {
    const LimbModel model(leg_with(form, -0.3));
    for (double thigh : {0.1, 0.5, 1.0})
      for (double shank : {-0.6, 0.0, 0.8}) {
        JointVector q(2);
        q << thigh, shank;
        const JointMatrix analytic = model.passive_jacobian(q);
        for (int j = 0; j < 2; ++j) {
          JointVector up = q, down = q;
          up[j] += 1e-6;
          down[j] -= 1e-6;
          const JointVector numeric = (model.passive(up) - model.passive(down)) / 2e-6;
          for (int i = 0; i < 2; ++i)
            EXPECT_NEAR(analytic(i, j), numeric[i], 1e-5 * std::max(1.0, std::abs(numeric[i])));
        }
      }
  }
}

}  // namespace
}  // namespace limbmpc::limb
