// The simulated human from config: a preset (the paper's ragdoll, or a sex
// at a stature percentile) or a sex, stature and mass; and its passive joint
// moments. From it follow the scene (experiment/config/scene_source.hpp), the
// controller's nominal leg and the passive model the world applies.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "limb/anthropometry.hpp"
#include "limb/body_presets.hpp"
#include "limb/leg_passive.hpp"
#include "experiment/config/tissue.hpp"
#include "limb/limb_params.hpp"
#include "sim/limb_description.hpp"

namespace limbmpc::experiment {

struct HumanConfig {
  // A preset's name; "" for a body given by sex, stature and mass.
  std::string preset = limb::kPaperRagdoll;
  limb::Sex sex = limb::Sex::male;
  double stature = 0.0;  // m (not used by paper_ragdoll)
  double mass = 0.0;     // kg (not used by paper_ragdoll)
  limb::PassiveModelKind passive_moments = limb::PassiveModelKind::none;
  double passive_scale = 1.0;  // 1 = the healthy adults the model was fitted to
  // Soft tissue under the paddles (experiment/config/tissue.hpp): none (a rigid
  // limb, the paper's), relaxed or tensed muscle; its stiffness times tissue_scale.
  TissueState tissue = TissueState::none;
  double tissue_scale = 1.0;

  bool is_paper_ragdoll() const { return preset == limb::kPaperRagdoll; }
};

// Accepted ranges of a generated body (de Leva's proportions are those of
// young adults; far outside these they are extrapolation).
inline constexpr double kMinStature = 1.40, kMaxStature = 2.10;  // m
inline constexpr double kMinMass = 35.0, kMaxMass = 160.0;       // kg

// de Leva's segments of a generated body. Throws std::logic_error for the
// paper ragdoll, which is not built from them.
limb::BodySegments body_segments(const HumanConfig& human);

// A generated person's leg as the controller's planar model: de Leva's
// thigh, and shank with the foot's mass lumped in at the shank's centre of
// mass (as the paper lumped the ragdoll's foot into its shank), contact
// radii `leg`'s limb file's (the ragdoll's) scaled with the generated leg's
// cross-section. Not for paper_ragdoll (nominal_links gives its file's links).
std::vector<limb::LinkParams> nominal_leg(const HumanConfig& human, const sim::LimbDescription& leg);

// A generated person's right arm the same way: the upper arm, and the
// forearm with the hand's mass lumped in where the two's centre of mass is
// (the hand is welded to the forearm in the scene); contact radii `arm`'s
// limb file's scaled with the generated arm's cross-section.
std::vector<limb::LinkParams> nominal_arm(const HumanConfig& human, const sim::LimbDescription& arm);

// The controller's nominal links of `limb` for this person: the limb file's
// for the paper ragdoll (its own scene's body); nominal_leg or nominal_arm
// for a generated body, by the limb's generator. Throws
// std::invalid_argument for a generated body and a limb without a generator.
std::vector<limb::LinkParams> nominal_links(const HumanConfig& human, const sim::LimbDescription& limb);

// The passive joint moments the world applies; null for none.
std::shared_ptr<const limb::LegPassiveModel> world_passive(const HumanConfig& human);

}  // namespace limbmpc::experiment
