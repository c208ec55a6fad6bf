// Soft tissue under the paddles (human.tissue, issue 22): each paddle's
// contact face becomes a body of its own on a sprung slide joint along the
// face normal, between the paddle (the robot's end effector, whose pose the
// impedance law and the sensor use) and the limb. The spring is the
// tissue's normal stiffness and damping: force against indentation is that
// spring in series with the face's contact, which is made stiff (solref
// 0.002 s and solimp 0.99, weighted over the limb's by solmix) so that the
// compliance is the tissue's. docs/tissue-and-sensing.md gives the numbers and the push test.
//
// MuJoCo 2.2 has no model-editing API: the scene's MJCF text is rewritten
// (`<geom name="<paddle>" .../>` inside each paddle body), as generated
// scenes are written as text.
#pragma once

#include <string>
#include <vector>

#include "sim/limb_description.hpp"

namespace limbmpc::sim {

struct TissueSpring {
  double stiffness = 0.0;  // N/m along the face normal
  double damping = 0.0;    // N s/m
};

// Mass of the sprung face (a 0.2 kg plate: enough that its contact with the
// limb is far stiffer than the tissue, light against the 1 kg paddle).
inline constexpr double kTissueFaceMass = 0.2;  // kg

// The face joint of a paddle body `paddle`: "<paddle>_tissue".
std::string tissue_joint_name(const std::string& paddle);

// `mjcf` with a sprung face under each of the limb's paddles (springs in the
// limb's paddle order). Throws std::runtime_error naming `label` if a
// paddle's geom is not found as `<geom name="<paddle>" ... />`.
std::string with_tissue(const std::string& mjcf, const LimbDescription& limb, const std::vector<TissueSpring>& springs,
                        const std::string& label);

}  // namespace limbmpc::sim
