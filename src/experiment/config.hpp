// The limbmpc configuration: every setting a run depends on, with the paper's
// values as defaults. See configs/README.md for the schema.
#pragma once

#include <string>
#include <vector>

#include "limb/limb_params.hpp"

namespace limbmpc::experiment {

// The simulated human's leg (the truth the world is built from).
struct LegConfig {
  double gravity = 9.81;
  std::vector<limb::LinkParams> links = limb::paper_leg().links;
};

// One impedance-controlled paddle and the contact it makes with the leg.
struct PaddleConfig {
  std::string link;          // name of the leg link it supports
  double distance = 0.0;     // m from that link's proximal joint
  double stiffness = 1000.0; // N/m, K = k I (Eq. 3, Eq. 23)
  double damping = 600.0;    // N s/m, D = d I (Eq. 23)
};

// The controller's own model of the leg: the simulated leg scaled, so that
// model error is a parameter (paper Sec. V-B).
struct ModelConfig {
  limb::GravityForm gravity_form = limb::GravityForm::paper_eq20;
  double mass_scale = 1.0;
  double length_scale = 1.0;
};

// The MuJoCo scene and what the experiment sets in it from code.
struct SceneConfig {
  std::string model;             // MJCF file; empty: the built-in models/supine_human.xml
  double timestep = 0.001;       // s (1 kHz)
  double paddle_hinge_damping = 20.0;  // N m s/rad (Eq. 24)
};

struct Config {
  SceneConfig scene;
  LegConfig leg;
  std::vector<PaddleConfig> paddles = {{"thigh", 0.2, 1000.0, 600.0},
                                       {"shank", 0.198, 1000.0, 600.0}};
  ModelConfig model;
};

// Reads a config file over the defaults. Throws yaml::ConfigError naming
// file, line and key for any unknown key, wrong type or non-physical value.
Config load_config(const std::string& path);
Config parse_config(const std::string& text, const std::string& name);

// The scene file to load (the built-in one when scene.model is empty).
std::string scene_path(const Config& config);

// The leg as it really is (world) and as the controller believes it is.
limb::LimbParams world_limb(const Config& config);
limb::LimbParams controller_limb(const Config& config);

}  // namespace limbmpc::experiment
