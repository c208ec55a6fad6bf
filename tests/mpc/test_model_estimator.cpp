// adaptive_mpc's estimator on synthetic data that obey the true model
// exactly (plus noise): the scales converge where the data excite them, and
// an unexcited one does not move.
#include <gtest/gtest.h>

#include <random>

#include "support/paper_leg.hpp"
#include "limb/equilibrium.hpp"
#include "limb/leg_passive.hpp"
#include "limb/planar_leg_passive.hpp"
#include "mpc/model_estimator.hpp"

namespace limbmpc::mpc::estimator_tests {
namespace {

std::shared_ptr<const limb::PassiveMoment> leg_passive(double scale, limb::GravityForm form) {
  auto model = limb::make_leg_passive(limb::PassiveModelKind::riener_edrich, scale);
  return std::make_shared<limb::PlanarLegPassive>(model, limb::passive_rest_ankle(*model), form);
}

// The controller's nominal model (paper form, as configured) and a true leg
// whose masses, lengths, passive moments and stiffness differ by `truth`.
limb::LimbParams nominal_leg(bool passive) {
  limb::LimbParams p = testing::paper_leg();
  if (passive) p.passive = leg_passive(1.0, p.gravity_form);
  return p;
}

limb::LimbParams true_leg(const ModelScales& truth, bool passive) {
  limb::LimbParams p = testing::paper_leg();
  p.gravity_form = limb::GravityForm::energy_gradient;  // the physical balance
  for (auto& l : p.links) {
    l.mass *= truth.mass;
    l.length *= truth.length;
  }
  for (auto& c : p.contacts) c.stiffness *= truth.stiffness;
  if (passive) p.passive = leg_passive(truth.passive, p.gravity_form);
  return p;
}

// A lift along a varied path: at each pose the force that holds it in the
// true leg, the equilibrium positions that produce that force, and the
// change of those positions since the last pose (what the MPC applied).
void feed(ModelEstimator& estimator, const limb::LimbParams& truth_params, int steps, bool with_steps,
          double force_noise, std::mt19937& rng) {
  const limb::LimbModel truth(truth_params);
  std::normal_distribution<double> noise(0.0, force_noise);
  limb::ContactVector previous_x_eq;
  for (int k = 0; k < steps; ++k) {
    const double s = static_cast<double>(k) / steps;
    limb::JointVector q(2);
    q << 0.2 + 0.6 * s + 0.05 * std::sin(7.0 * s), -0.1 + 0.5 * s + 0.3 * std::sin(11.0 * s);
    limb::ContactVector f = limb::normal_holding_force(truth, q);
    const limb::ContactVector x_eq = limb::equilibrium_positions(truth, q, f);
    for (int i = 0; i < f.size(); ++i) f[i] += noise(rng);
    if (with_steps && k > 0) {
      const limb::ContactVector dx = x_eq - previous_x_eq;
      estimator.observe(q, f, &dx);
    } else {
      estimator.observe(q, f, nullptr);
    }
    previous_x_eq = x_eq;
  }
}

TEST(ModelEstimator, ConvergesWithinTenPercentWhereExcited) {
  std::mt19937 rng(1);
  for (const ModelScales truth : {ModelScales{1.3, 0.75, 2.0, 0.7}, ModelScales{0.7, 1.3, 0.3, 1.4},
                                  ModelScales{1.0, 1.0, 1.0, 1.0}}) {
    ModelEstimator estimator(nominal_leg(true), EstimatorSettings{});
    feed(estimator, true_leg(truth, true), 150, true, 0.5, rng);
    const ModelScales e = estimator.scales();
    EXPECT_NEAR(e.mass / truth.mass, 1.0, 0.10) << e.mass;
    EXPECT_NEAR(e.length / truth.length, 1.0, 0.10) << e.length;
    EXPECT_NEAR(e.passive / truth.passive, 1.0, 0.10) << e.passive;
    EXPECT_NEAR(e.stiffness / truth.stiffness, 1.0, 0.10) << e.stiffness;
    RecordProperty("estimates", std::to_string(e.mass) + " " + std::to_string(e.length) + " " +
                                    std::to_string(e.passive) + " " + std::to_string(e.stiffness));
  }
}

TEST(ModelEstimator, AnUnexcitedScaleStaysExactlyWhereItWas) {
  std::mt19937 rng(2);
  const ModelScales truth{1.3, 1.0, 1.0, 0.6};
  // No passive moment in the model: its column is zero, never excited.
  // Poses only, no applied steps: the stiffness and the length (both seen
  // only through the force change across a step) are never excited either.
  ModelEstimator estimator(nominal_leg(false), EstimatorSettings{});
  feed(estimator, true_leg(truth, false), 400, false, 0.5, rng);
  const ModelScales e = estimator.scales();
  EXPECT_EQ(e.passive, 1.0);
  EXPECT_EQ(e.stiffness, 1.0);
  EXPECT_EQ(e.length, 1.0);
  EXPECT_NEAR(e.mass / truth.mass, 1.0, 0.05);  // while the excited one converges
  // Their information was never forgotten: still the prior's.
  const double prior = 1.0 / (0.3 * 0.3);
  for (int k = 1; k < 4; ++k) EXPECT_DOUBLE_EQ(estimator.information()(k, k), prior) << k;
}

TEST(ModelEstimator, AHoldExcitesNothingNewAndTheEstimatesDoNotDrift) {
  // A long hold at one pose after a lift: the same information again and
  // again; with forgetting only along it, the estimates stay put.
  std::mt19937 rng(3);
  const ModelScales truth{1.2, 0.9, 1.5, 0.8};
  const limb::LimbParams truth_params = true_leg(truth, true);
  ModelEstimator estimator(nominal_leg(true), EstimatorSettings{});
  feed(estimator, truth_params, 150, true, 0.5, rng);
  const ModelScales before = estimator.scales();
  const limb::LimbModel model(truth_params);
  limb::JointVector q(2);
  q << 0.6, 0.3;
  const limb::ContactVector f = limb::normal_holding_force(model, q);
  const limb::ContactVector zero = limb::ContactVector::Zero(4);
  estimator.reset_step();  // the hold pose is not one step from the lift's last
  for (int k = 0; k < 600; ++k) estimator.observe(q, f, &zero);  // 200 s at 3 Hz, nothing moves
  const ModelScales after = estimator.scales();
  EXPECT_NEAR(after.mass, before.mass, 0.05 * before.mass);
  EXPECT_NEAR(after.length, before.length, 0.05 * before.length);
  EXPECT_NEAR(after.passive, before.passive, 0.05 * std::max(1.0, before.passive));
  EXPECT_NEAR(after.stiffness, before.stiffness, 1e-12);  // no stretch: its row is zero
}

}  // namespace
}  // namespace limbmpc::mpc::estimator_tests
