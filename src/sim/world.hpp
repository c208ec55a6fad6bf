// One trial's MuJoCo world: its own copy of the model (the experiment's
// gains are written into it), its data, the impedance controller and the
// sensor, stepped at the model's timestep with the controller applied
// between mj_step1 and mj_step2.
//
// Every call into MuJoCo is guarded (sim/mujoco_errors.hpp): a MuJoCo error
// throws MujocoError and leaves this World unusable. MuJoCo's warnings (a
// full contact or constraint buffer, a bad position, velocity or
// acceleration) are checked after every step; the first one becomes fault().
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "limb/leg_passive.hpp"
#include "sim/impedance.hpp"
#include "sim/passive_joints.hpp"
#include "sim/scene.hpp"
#include "sim/sensing.hpp"

namespace limbmpc::sim {

struct WorldConfig {
  double timestep = 0.001;  // s
  double gravity = 9.81;    // m/s^2
  int noslip_iterations = -1;  // MuJoCo's noslip passes; -1 keeps the scene file's
  // Per paddle of the scene's limb, in its order: gains, the link it
  // supports (an index into the limb's links) and its distance along it
  // from that link's joint (m). Left empty: the limb file's.
  std::vector<PaddleGains> gains;
  std::vector<int> paddle_link;
  std::vector<double> paddle_distance;
  // The length of a last link without a distal body (the limb's scene_length).
  double last_link_length = 0.0;
  // The human's passive joint moments at hip, knee and ankle; null: none
  // (the paper's ragdoll).
  std::shared_ptr<const limb::LegPassiveModel> passive;
};

class World {
 public:
  World(const Scene& scene, const WorldConfig& config);

  // Puts the limb's links at absolute angles q (one per link, proximal
  // first) with the trunk at its rest pose, a hinged distal body (the foot)
  // at the joint limit gravity takes it to and the paddles parked out of
  // the way; runs mj_forward.
  void set_limb_pose(const limb::JointVector& q);

  // One physics step. qfrc_applied is rebuilt every step: cleared, then each
  // force source adds its part (the impedance law, the passive joint
  // moments). If `reading` is
  // given it is filled for the step's starting instant, after mj_step2, when
  // poses, contacts and constraint forces of that instant are all computed.
  void step(Measurement* reading = nullptr);
  // Measurement of the current state (runs mj_forward first).
  void measure(Measurement& out);
  void forward();           // mj_forward, guarded
  void reset_reference();  // slip and trunk displacement count from now
  // Each paddle's wrist turns it to the angle of its link in `link_angles`
  // (absolute, one per link): a no-op for paddles without a wrist.
  void set_pitch_targets(const limb::JointVector& link_angles);

  // The first MuJoCo warning raised while stepping ("" if none), e.g.
  // "MuJoCo warning: constraint buffer full (...)": the simulation is no
  // longer trustworthy once one is raised.
  std::string fault() const;
  bool faulted() const { return fault_kind_ >= 0; }

  // The limb's first joint (hip, shoulder) in the x-z plane.
  limb::Vec2 hip_position() const;

  const PassiveJoints& passive() const { return passive_; }
  ImpedanceController& controller() { return controller_; }
  const ImpedanceController& controller() const { return controller_; }
  const WorldConfig& config() const { return config_; }
  const mjModel* model() const { return model_.get(); }
  mjModel* mutable_model() { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }
  const Scene& scene() const { return scene_; }
  double time() const { return data_->time; }

  // Wall time spent in MuJoCo's step (mj_step1 and mj_step2, with the
  // impedance law between them) and the steps taken, since construction:
  // the in-process reference that a trial's overhead is measured against.
  double physics_seconds() const { return physics_seconds_; }
  long steps_taken() const { return steps_taken_; }

 private:
  static void physics_step(void* self);
  void check_warnings();

  const Scene& scene_;
  WorldConfig config_;
  ModelPtr model_;
  DataPtr data_;
  ImpedanceController controller_;
  PassiveJoints passive_;
  Sensor sensor_;
  int fault_kind_ = -1, fault_info_ = 0;
  double physics_seconds_ = 0.0;
  long steps_taken_ = 0;
};

// Absolute world x-z of a 3-vector's x and z.
inline limb::Vec2 xz(const mjtNum* v) { return {v[0], v[2]}; }

}  // namespace limbmpc::sim
