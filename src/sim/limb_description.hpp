// Which limb of the scene the robot moves, by the names the MJCF gives it:
// the world, the sensor, the paddle placement and the trial's records read
// these instead of knowing they hold a leg. A limb is two links in the
// scene's x-z plane, each turned by a hinge about -y (a positive angle lifts
// it off the platform), with one paddle under each link.
//
// Angle convention (both limbs): a link's angle is that of its body's x axis
// from the platform (+x, toward the feet), positive up; the second hinge is
// relative, so its joint angle is q[1] - q[0]. The base is the free body
// that carries the trunk and the limb's first hinge; its displacement is
// the trunk's.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace limbmpc::sim {

struct LimbDescription {
  std::string name;                       // "right_leg": the config's `limb`
  std::string base_body;                  // the free trunk body (pelvis)
  std::string root_joint;                 // its free joint
  std::array<std::string, 2> link_bodies; // proximal first: r_thigh, r_shin
  std::array<std::string, 2> joints;      // the hinge that turns each link
  std::array<std::string, 2> joint_names; // hip, knee: config keys (controller.limits.<name>)
  std::array<std::string, 2> link_names;  // thigh, shank: columns and paddle targets
  std::string distal_body;                // carried by the last link: r_foot, r_hand
  std::string distal_joint;               // its hinge ("" when it is welded)
  std::array<std::string, 2> paddles;     // paddle bodies, one per link
  std::string noun;                       // "leg", "arm": for messages and captions
};

// The paper's limb: the right leg of models/supine_human.xml.
const LimbDescription& right_leg();
// The right arm of models/supine_human_arm.xml (shoulder and elbow flexion).
const LimbDescription& right_arm();
// Every limb limbmpc knows, the paper's first.
const std::vector<const LimbDescription*>& all_limbs();
// By name ("right_leg", "right_arm"); null if there is none of that name.
const LimbDescription* find_limb(const std::string& name);
// The names find_limb knows, for messages: "right_leg, right_arm".
std::string limb_names();

}  // namespace limbmpc::sim
