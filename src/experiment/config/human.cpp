#include "experiment/config/human.hpp"

#include <stdexcept>

#include "sim/human_scene.hpp"

namespace limbmpc::experiment {

limb::BodySegments body_segments(const HumanConfig& human) {
  if (human.is_paper_ragdoll()) throw std::logic_error("the paper ragdoll is not built from de Leva's segments");
  return limb::de_leva_body(human.sex, human.stature, human.mass);
}

std::vector<limb::LinkParams> nominal_leg(const HumanConfig& human, const sim::LimbDescription& leg) {
  const limb::BodySegments b = body_segments(human);
  const sim::LegShapeScale shape = sim::leg_shape_scale(b);
  const limb::LinkParams &thigh = leg.links.at(0).nominal, &shank = leg.links.at(1).nominal;
  return {
      {thigh.name, b.thigh.length, b.thigh.mass, b.thigh.com_fraction, thigh.radius * shape.thigh},
      {shank.name, b.shank.length, b.shank.mass + b.foot.mass, b.shank.com_fraction, shank.radius * shape.shank},
  };
}

std::vector<limb::LinkParams> nominal_arm(const HumanConfig& human, const sim::LimbDescription& arm) {
  const limb::BodySegments b = body_segments(human);
  const sim::ArmShapeScale shape = sim::arm_shape_scale(b);
  const double fa = b.forearm.length;
  const double com = (b.forearm.mass * b.forearm.com() + b.hand.mass * (fa + b.hand.com())) / (b.forearm.mass + b.hand.mass);
  const limb::LinkParams &upper = arm.links.at(0).nominal, &fore = arm.links.at(1).nominal;
  return {
      {upper.name, b.upper_arm.length, b.upper_arm.mass, b.upper_arm.com_fraction, upper.radius * shape.upper_arm},
      {fore.name, fa, b.forearm.mass + b.hand.mass, com / fa, fore.radius * shape.forearm},
  };
}

std::vector<limb::LinkParams> nominal_links(const HumanConfig& human, const sim::LimbDescription& limb) {
  if (human.is_paper_ragdoll()) {
    std::vector<limb::LinkParams> links;
    for (const auto& l : limb.links) links.push_back(l.nominal);
    return links;
  }
  if (limb.generated == "leg") return nominal_leg(human, limb);
  if (limb.generated == "arm") return nominal_arm(human, limb);
  throw std::invalid_argument("the " + limb.name + " has no generated scene: only its own body runs");
}

std::shared_ptr<const limb::LegPassiveModel> world_passive(const HumanConfig& human) {
  return limb::make_leg_passive(human.passive_moments, human.passive_scale);
}

}  // namespace limbmpc::experiment
