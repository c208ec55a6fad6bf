// What the paper's controller received, read from MuJoCo (Sec. IV-A): the
// leg's angles, the paddles' positions and the forces they apply to the leg,
// plus what the trial's metrics need (contact points, slip, platform contact,
// trunk motion).
//
// Every reading comes from one instant: body poses (xpos, xmat), the contact
// list and the constraint forces (efc_force) that MuJoCo computed together
// for it. That holds after mj_forward, and after mj_step2 for the step's
// starting state (mj_step2 integrates qpos and qvel but leaves poses,
// contacts and forces as they were); it does NOT hold after mj_step1 alone,
// where efc_force is still the previous step's, indexed by the new contact
// list. So the sensor never reads qpos or qvel.
#pragma once

#include <array>
#include <vector>

#include "common/static_vector.hpp"
#include "limb/limb_types.hpp"
#include "sim/scene.hpp"

namespace limbmpc::sim {

struct PaddleReading {
  limb::Vec2 position = limb::Vec2::Zero();  // paddle centre, world x-z
  limb::Vec2 force = limb::Vec2::Zero();     // force the paddle applies to the leg, world x-z (N)
  limb::Vec2 contact_point = limb::Vec2::Zero();  // force-weighted mean of its contacts with the limb (while it has any)
  int contacts = 0;           // MuJoCo contacts between this paddle and the leg
  // Paddle centre's distance along its link from the proximal joint, and
  // slip: how far that has moved since the reference (the paper: "the end
  // effectors ... slip along the leg ... away from their starting
  // positions"). Rolling on the curved limb does not move it to first order.
  double along_link = 0.0;
  double slip = 0.0;  // m
  // The contact point's (centre of pressure's) shift along the link since the
  // reference. It also moves when the damped paddle hinge lags the leg and
  // the force's offset supplies the damping torque, without any sliding.
  double contact_along_link = 0.0;
  double contact_shift = 0.0;  // m
};

// One reading per paddle, stored inline (no allocation when copied).
using PaddleReadings = StaticVector<PaddleReading, limb::kMaxContacts>;

struct Measurement {
  limb::JointVector q;            // each link's angle from horizontal (rad), proximal first
  PaddleReadings paddles;         // the limb's paddles, in order
  bool leg_touches_platform = false;
  double trunk_displacement = 0.0;  // pelvis distance from the reference, m
};

class Sensor {
 public:
  // `paddle_links[i]`: the index of the link paddle i supports (by default
  // the limb file's).
  Sensor(const Scene& scene, std::vector<int> paddle_links);
  explicit Sensor(const Scene& scene);
  // Records the reference (pelvis position, contact positions along the links)
  // that slip and trunk displacement are measured from.
  void set_reference(const mjModel* m, const mjData* d);
  // Fills `out` without allocating.
  void read(const mjModel* m, const mjData* d, Measurement& out) const;

 private:
  const SceneIds& ids_;
  std::vector<int> paddle_links_;
  std::vector<double> reference_along_;
  std::vector<double> reference_contact_;
  std::array<double, 3> reference_pelvis_{};
};

// Absolute angle of a body's x axis from horizontal in the x-z plane.
double link_angle(const mjData* d, int body);

}  // namespace limbmpc::sim
