// From a config to a MuJoCo world: gains, timestep, gravity and paddle
// distances, all set from code.
#pragma once

#include "experiment/config/config.hpp"
#include "sim/world.hpp"

namespace limbmpc::experiment {

// Throws std::invalid_argument when the config's links and paddles are not
// as many as the scene's limb has.
sim::WorldConfig world_config(const Config& config);

}  // namespace limbmpc::experiment
