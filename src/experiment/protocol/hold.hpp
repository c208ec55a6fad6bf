// A static hold: the paddles placed under the leg at a pose (as a trial
// starts), then physics alone for a while, no MPC. What it measures backs
// docs/world.md's figures for the scene: how still the leg and the trunk stay,
// the forces against the quasistatic prediction, the contacts at rest.
#pragma once

#include <array>
#include <vector>

#include "experiment/config/config.hpp"
#include "sim/scene.hpp"

namespace limbmpc::experiment {

struct HoldOptions {
  std::vector<double> q = {0.2, -0.1};  // rad from horizontal, one per link
  double settle = 1.0;               // s before measuring starts (not counted)
  double seconds = 60.0;             // s measured
};

struct HoldResult {
  double worst_angle_error = 0.0;     // rad, largest |q - pose| over the hold
  double final_angle_error = 0.0;     // rad, at the end
  double max_trunk_displacement = 0.0;  // m, pelvis from where it was when measuring began
  double final_trunk_displacement = 0.0;
  // Per paddle:
  std::vector<limb::Vec2> measured_force;   // N on the limb at the end, world x-z
  std::vector<limb::Vec2> predicted_force;  // N, the placement's quasistatic prediction
  std::vector<int> leg_contacts;            // paddle-limb contacts at the end
  int contacts = 0;                   // MuJoCo contacts at the end
  long steps = 0;
  double physics_us_per_step = 0.0;   // wall time inside MuJoCo's step
  std::string fault;                  // a MuJoCo warning, if one was raised
  int noslip_iterations = 0;          // as simulated
};

HoldResult hold_pose(const sim::Scene& scene, const Config& config, const HoldOptions& options);

}  // namespace limbmpc::experiment
