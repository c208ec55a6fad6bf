// The protocol's first move (the authors' main loop, step 1): read the
// simulated leg off the MuJoCo model as a planar chain, and put the paddles
// under it so that their impedance forces hold it at its pose.
#pragma once

#include <vector>

#include "limb/limb_params.hpp"
#include "sim/world.hpp"

namespace limbmpc::experiment {

// The simulated leg as a planar chain: lengths, masses and centre-of-mass
// fractions from the model's inertias (shank = shin + foot), contact radii
// found by ray casts at the paddles' distances, energy-gradient gravity,
// and the world's passive joint moments with the ankle where it is now.
// Runs mj_forward on the world's current pose.
limb::LimbParams simulated_leg(sim::World& world);

// Where the paddles were put and what the placement expected.
struct Placement {
  limb::LimbParams true_leg;              // simulated_leg() at the pose
  limb::ContactVector predicted_force;    // holding force on the leg at the pose, world x-z
  std::vector<limb::Vec2> contact_point;   // per paddle
  limb::Vec2 hip;                         // hip joint, world x-z
};

// Places each paddle against the leg's underside at its distance along the
// link, aligned with the link, and sets its equilibrium so that the
// impedance force holds the leg there (normal forces only, from the planar
// model of the simulated leg). With more paddles than links the balance is
// not unique: each paddle then presses with at least min_push where that is
// possible (limb::normal_holding_force; the trial passes the MPC's f_break),
// so that no paddle starts unloaded. Call after World::set_limb_pose.
Placement place_paddles(sim::World& world, double min_push = 0.0);

}  // namespace limbmpc::experiment
