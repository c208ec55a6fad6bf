#include "sim/limb_description.hpp"

namespace limbmpc::sim {

const LimbDescription& right_leg() {
  static const LimbDescription d{"right_leg",
                                 "pelvis",
                                 "root",
                                 {"r_thigh", "r_shin"},
                                 {"r_hip", "r_knee"},
                                 {"hip", "knee"},
                                 {"thigh", "shank"},
                                 "r_foot",
                                 "r_ankle",
                                 {"paddle_thigh", "paddle_shank"},
                                 "leg"};
  return d;
}

const LimbDescription& right_arm() {
  static const LimbDescription d{"right_arm",
                                 "pelvis",
                                 "root",
                                 {"r_upper_arm", "r_forearm"},
                                 {"r_shoulder", "r_elbow"},
                                 {"shoulder", "elbow"},
                                 {"upper_arm", "forearm"},
                                 "r_hand",
                                 "",
                                 {"paddle_upper_arm", "paddle_forearm"},
                                 "arm"};
  return d;
}

const std::vector<const LimbDescription*>& all_limbs() {
  static const std::vector<const LimbDescription*> limbs = {&right_leg(), &right_arm()};
  return limbs;
}

const LimbDescription* find_limb(const std::string& name) {
  for (const LimbDescription* d : all_limbs())
    if (d->name == name) return d;
  return nullptr;
}

std::string limb_names() {
  std::string out;
  for (const LimbDescription* d : all_limbs()) out += (out.empty() ? "" : ", ") + d->name;
  return out;
}

}  // namespace limbmpc::sim
