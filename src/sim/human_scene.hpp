// The MJCF text of a scene with a generated person (MuJoCo 2.2 has no
// model-editing API, so a body that varies is written as text and compiled).
//
// The scene keeps models/supine_human.xml's structure and names: the same
// bodies, joints and geoms, the same collision bits, friction, solver
// options, visual-only shapes, the five trunk supports, the right leg
// colliding through its ellipsoids, the paddles and the platform. What
// changes with the person:
//  - from de Leva's segments (limb/anthropometry.hpp): every body's mass,
//    centre of mass and principal inertia (<inertial>, from the radii of
//    gyration), and the distances between joints along the body (hip to
//    knee to ankle, shoulder to elbow to wrist, the trunk's parts, head);
//  - what de Leva does not give is the paper ragdoll's, scaled: skeletal
//    offsets (hip joints' half-spacing, shoulder below C7, the foot's heel
//    and centre line) by stature / 1.755 m (the 50th-percentile male the
//    ragdoll stands for), and each shape's cross-section by the square root
//    of (mass ratio / length ratio) to the ragdoll's segment, so that a
//    heavier segment of the same length is thicker;
//  - placed under the body: the trunk supports' lowest points and the hip
//    height above the platform (0.1 m times the body's cross-section
//    scale), the left leg's tilt so that its heel rests on the platform, the
//    paddles in the right leg's plane, the platform's blocks from head to
//    feet.
// Joint ranges and damping are the paper ragdoll's. The text is the same
// bytes for the same body.
#pragma once

#include <string>

#include "limb/anthropometry.hpp"
#include "sim/limb_description.hpp"

namespace limbmpc::sim {

// Where the generated leg puts the things the controller's model needs: the
// cross-section scale of the thigh and shank shapes against the paper
// ragdoll's (the controller's contact radii scale with it).
struct LegShapeScale {
  double thigh = 1.0, shank = 1.0;
};
LegShapeScale leg_shape_scale(const limb::BodySegments& body);
// The same for the upper arm and forearm shapes.
struct ArmShapeScale {
  double upper_arm = 1.0, forearm = 1.0;
};
ArmShapeScale arm_shape_scale(const limb::BodySegments& body);

// The scene of `limb`: for the leg, the right leg articulated (as
// models/supine_human.xml); for the arm, the right arm articulated and both
// legs welded (as models/supine_human_arm.xml, whose header says how).
std::string human_scene_mjcf(const limb::BodySegments& body, const LimbDescription& limb = right_leg());

}  // namespace limbmpc::sim
