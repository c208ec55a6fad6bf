// One trial's MuJoCo world: its own copy of the model (the experiment's
// gains are written into it), its data, the impedance controller and the
// sensor, stepped at the model's timestep with the controller applied
// between mj_step1 and mj_step2.
#pragma once

#include <array>

#include "limb/limb_params.hpp"
#include "sim/impedance.hpp"
#include "sim/scene.hpp"
#include "sim/sensing.hpp"

namespace limbmpc::sim {

struct WorldConfig {
  double timestep = 0.001;  // s
  double gravity = 9.81;    // m/s^2
  std::array<PaddleGains, 2> gains;
  std::array<double, 2> paddle_distance = {0.2, 0.198};  // m along thigh / shank from hip / knee
};

// Where the paddles were put and what the placement expected.
struct Placement {
  limb::LimbParams true_leg;              // planar model of the simulated leg, from MuJoCo
  limb::ContactVector predicted_force;    // holding force on the leg at the pose, world x-z
  std::array<limb::Vec2, 2> contact_point;
  limb::Vec2 hip;                         // hip joint, world x-z
};

class World {
 public:
  World(const Scene& scene, const WorldConfig& config);

  // Puts the leg at absolute angles (thigh, shank) with the pelvis at its
  // rest pose and the foot at the joint limit gravity takes it to.
  void set_leg_pose(double thigh, double shank);
  // Places each paddle against the leg's underside at its distance along the
  // link, aligned with the link, and sets its equilibrium so that the
  // impedance force holds the leg there (normal forces only, from the planar
  // model of the simulated leg). Call after set_leg_pose.
  Placement place_paddles();

  // One physics step; fills `reading` (if given) at the step's start.
  void step(Measurement* reading = nullptr);
  // Measurement of the current state (runs mj_forward).
  void measure(Measurement& out);
  void reset_reference();  // slip and trunk displacement count from now

  // The simulated leg as a planar chain: lengths, masses and centre-of-mass
  // fractions from the model's inertias (shank = shin + foot), contact
  // radii found by ray casts at the paddles' distances.
  limb::LimbParams true_leg_params();
  limb::Vec2 hip_position() const;

  ImpedanceController& controller() { return controller_; }
  const mjModel* model() const { return model_.get(); }
  mjModel* mutable_model() { return model_.get(); }
  mjData* data() { return data_.get(); }
  const Scene& scene() const { return scene_; }
  double time() const { return data_->time; }

 private:
  const Scene& scene_;
  WorldConfig config_;
  ModelPtr model_;
  DataPtr data_;
  ImpedanceController controller_;
  Sensor sensor_;
};

}  // namespace limbmpc::sim
