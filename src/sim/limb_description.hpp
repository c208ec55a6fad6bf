// Which limb of the scene the robot moves, as data: a limb file
// (models/<name>.limb.yaml, or any file a config names) lists its links in
// order with the bodies and hinges that carry them in the MJCF scene, the
// words used for it in messages, its paddles, its start and goal poses and
// the MPC's joint limits. The world, the sensor, the placement, the
// controller's nominal model and every record read it; nothing else knows
// how many links or paddles a limb has. models/README.md documents the keys.
//
// Angle convention (every limb): a link's angle is that of its body's x axis
// from the platform (+x, toward the feet), positive up; each hinge after the
// first is relative, so joint k's angle is q[k] - q[k-1]. The base is the
// free body that carries the trunk and the limb's first hinge; its
// displacement is the trunk's.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "limb/limb_params.hpp"

namespace limbmpc::sim {

struct LinkDescription {
  std::string name;        // thigh: columns, paddle targets, goal-grid keys
  std::string body;        // r_thigh: the MJCF body whose x axis is the link
  std::string joint;       // r_hip: the hinge that turns it
  std::string joint_name;  // hip: config keys (controller.limits.<joint_name>)
  std::pair<double, double> limits;  // the MPC's range of the joint's angle (Eq. 10), rad
  // The controller's nominal link for the scene's own body (its length,
  // mass, centre of mass and contact radius); a generated body's come from
  // de Leva's segments instead, with this contact radius scaled by the
  // generated limb's cross-section (experiment/config/human.hpp).
  limb::LinkParams nominal;
  // m along the link from its joint that the link ends in the scene: only
  // for a last link without a distal body (the foot as a link), where no
  // child joint says it.
  double scene_length = 0.0;
};

struct PaddleDescription {
  std::string body;        // paddle_thigh: its body, geom and joints <body>_x, _z, _pitch
  std::string link;        // the link it supports, by name
  // Its name in columns and messages (fn_heel, "heel paddle"); "": from its link.
  std::string label;
  double distance = 0.0;   // m from that link's joint
  double stiffness = 1000.0, damping = 600.0;  // N/m, N s/m (Eq. 23)
  double pitch_stiffness = 0.0;  // N m/rad: a wrist turning it with its link (sim/impedance.hpp); 0: none
  // m below the link axis the controller's model puts this contact; NaN:
  // the link's radius (a heel paddle under a lumped shank needs its own).
  double radius = std::numeric_limits<double>::quiet_NaN();
};

struct LimbDescription {
  std::string name;        // "right_leg": what a config's `limb` names
  std::string file;        // the limb file it was read from
  std::string noun;        // "leg", "arm": for messages and captions
  std::string scene;       // its built-in scene, a file beside the limb file
  std::string base_body;   // the free trunk body (pelvis)
  std::string root_joint;  // its free joint
  std::vector<LinkDescription> links;  // proximal first
  std::string distal_body;   // carried by the last link (r_foot, r_hand); "" for none
  std::string distal_joint;  // its hinge ("" when welded)
  std::vector<PaddleDescription> paddles;
  std::vector<double> start, goal;  // rad, one absolute angle per link
  // Which generator writes this limb's scene for a generated body
  // (sim/human_scene.hpp): "leg", "arm", or "" when only its own scene exists.
  std::string generated;
  // Whether the leg's passive joint moments (hip, knee, ankle:
  // limb/leg_passive.hpp) apply: a two-link leg with its ankle hinged.
  bool leg_passive = false;

  int link_count() const { return static_cast<int>(links.size()); }
  int paddle_count() const { return static_cast<int>(paddles.size()); }
  // The MPC's range of each joint (Eq. 10), in link order.
  std::vector<std::pair<double, double>> joint_limits() const {
    std::vector<std::pair<double, double>> out;
    for (const LinkDescription& l : links) out.push_back(l.limits);
    return out;
  }
  // The index of the link named `name`, or -1.
  int link_index(const std::string& link_name) const;
  std::vector<std::string> link_names() const;
  std::vector<std::string> joint_names() const;
  // "thigh, shank and foot": for messages.
  std::string link_list() const;
};

// Paddles' labels in messages and records: each paddle's own label where it
// has one, else the link's name, with its position among that link's
// unlabelled paddles when there are more ({thigh, shank, shank} gives thigh,
// shank, shank_2). `labels` is empty or one entry ("" for none) per paddle.
std::vector<std::string> paddle_labels(const std::vector<std::string>& paddle_links,
                                       const std::vector<std::string>& labels = {});
// Whether a label can name columns and files: lower-case letters, digits, '_'.
bool valid_paddle_label(const std::string& label);

// A limb file, checked against its scene (every body, joint and geom it
// names exists, the links nest in order). Throws yaml::ConfigError naming
// the file, line, column and key of the first problem. Read once per path.
std::shared_ptr<const LimbDescription> load_limb_file(const std::string& path);

// The built-in limbs: every models_dir()/*.limb.yaml, by name.
const LimbDescription& right_leg();  // the paper's
const LimbDescription& right_arm();
const std::vector<const LimbDescription*>& all_limbs();  // the paper's first, then by name
// By name ("right_leg") or by limb file path (a name ending in .yaml);
// null if there is no built-in limb of that name. A file's errors throw.
const LimbDescription* find_limb(const std::string& name_or_path);
// The names find_limb knows, for messages: "right_arm, right_leg, ...".
std::string limb_names();

}  // namespace limbmpc::sim
