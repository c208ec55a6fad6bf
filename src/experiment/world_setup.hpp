// From a config to a MuJoCo world: gains, timestep, gravity and paddle
// distances, all set from code.
#pragma once

#include "experiment/config.hpp"
#include "sim/world.hpp"

namespace limbmpc::experiment {

// Throws yaml::ConfigError-free std::invalid_argument when the config's
// paddles do not match the scene's two (thigh, shank).
sim::WorldConfig world_config(const Config& config);

}  // namespace limbmpc::experiment
