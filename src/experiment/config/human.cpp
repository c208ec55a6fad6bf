#include "experiment/config/human.hpp"

#include <stdexcept>

#include "sim/human_scene.hpp"

namespace limbmpc::experiment {

limb::BodySegments body_segments(const HumanConfig& human) {
  if (human.is_paper_ragdoll()) throw std::logic_error("the paper ragdoll is not built from de Leva's segments");
  return limb::de_leva_body(human.sex, human.stature, human.mass);
}

std::vector<limb::LinkParams> nominal_leg(const HumanConfig& human) {
  if (human.is_paper_ragdoll()) return limb::paper_leg().links;
  const limb::BodySegments b = body_segments(human);
  const sim::LegShapeScale shape = sim::leg_shape_scale(b);
  const std::vector<limb::LinkParams> paper = limb::paper_leg().links;
  return {
      {"thigh", b.thigh.length, b.thigh.mass, b.thigh.com_fraction, paper[0].radius * shape.thigh},
      {"shank", b.shank.length, b.shank.mass + b.foot.mass, b.shank.com_fraction, paper[1].radius * shape.shank},
  };
}

std::vector<limb::LinkParams> nominal_arm(const HumanConfig& human) {
  if (human.is_paper_ragdoll()) {
    // models/supine_human_arm.xml: hand centre 0.07 m beyond the wrist.
    constexpr double forearm = 1.4, hand = 0.5, length = 0.26;
    const double com = (forearm * 0.13 + hand * (length + 0.07)) / (forearm + hand);
    return {{"upper_arm", 0.29, 2.35, 0.5, 0.045}, {"forearm", length, forearm + hand, com / length, 0.038}};
  }
  const limb::BodySegments b = body_segments(human);
  const sim::ArmShapeScale shape = sim::arm_shape_scale(b);
  const double fa = b.forearm.length;
  const double com = (b.forearm.mass * b.forearm.com() + b.hand.mass * (fa + b.hand.com())) / (b.forearm.mass + b.hand.mass);
  return {
      {"upper_arm", b.upper_arm.length, b.upper_arm.mass, b.upper_arm.com_fraction, 0.045 * shape.upper_arm},
      {"forearm", fa, b.forearm.mass + b.hand.mass, com / fa, 0.038 * shape.forearm},
  };
}

std::vector<limb::LinkParams> nominal_links(const HumanConfig& human, const sim::LimbDescription& limb) {
  if (human.is_paper_ragdoll()) {
    std::vector<limb::LinkParams> links;
    for (const auto& l : limb.links) links.push_back(l.nominal);
    return links;
  }
  if (limb.generated == "leg") return nominal_leg(human);
  if (limb.generated == "arm") return nominal_arm(human);
  throw std::invalid_argument("the " + limb.name + " has no generated scene: only its own body runs");
}

std::shared_ptr<const limb::LegPassiveModel> world_passive(const HumanConfig& human) {
  return limb::make_leg_passive(human.passive_moments, human.passive_scale);
}

}  // namespace limbmpc::experiment
