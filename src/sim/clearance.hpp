// How far the leg is from the platform at a pose: the smallest signed
// distance between the leg's collision shapes and the platform's, from
// MuJoCo's own collision routines (a probe's model copy with a wide contact
// margin, so that MuJoCo reports pairs that are close but not touching,
// with their distance). Used to tell goals the leg cannot reach from
// failures, and to plan paths around the platform.
#pragma once

#include <string>

#include "limb/limb_types.hpp"
#include "sim/scene.hpp"

namespace limbmpc::sim {

struct Clearance {
  double distance = 0.0;  // m; negative: the pose puts the leg into the platform
  int leg_geom = -1;      // the leg geom closest to the platform (-1: none within range)
};

class ClearanceProbe {
 public:
  // Distances beyond `range` (m) are reported as `range`.
  explicit ClearanceProbe(const Scene& scene, double range = 0.25);

  // The limb at absolute angles q (one per link), the pelvis at rest, a
  // hinged distal body at the limit gravity takes it to (as
  // World::set_limb_pose).
  Clearance at(const limb::JointVector& q);
  const std::string& geom_name(int geom) const;

 private:
  const Scene& scene_;
  double range_;
  ModelPtr model_;
  DataPtr data_;
  std::vector<std::string> names_;
};

}  // namespace limbmpc::sim
