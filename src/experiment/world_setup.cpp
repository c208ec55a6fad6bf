#include "experiment/world_setup.hpp"

#include <stdexcept>

namespace limbmpc::experiment {

sim::WorldConfig world_config(const Config& config) {
  const sim::LimbDescription& limb = limb_description(config);
  if (config.paddles.size() != 2 || config.leg.links.size() != 2 || config.paddles[0].link != config.leg.links[0].name ||
      config.paddles[1].link != config.leg.links[1].name)
    throw std::invalid_argument("the MuJoCo scene's " + limb.name + " has two links with one paddle on each (" +
                                limb.link_names[0] + ", then " + limb.link_names[1] +
                                "); paddles must name leg.links[0] and leg.links[1] in that order");
  sim::WorldConfig w;
  w.timestep = config.scene.timestep;
  w.noslip_iterations = config.scene.noslip_iterations;
  w.gravity = config.leg.gravity;
  w.passive = world_passive(config.human);
  for (int i = 0; i < 2; ++i) {
    w.gains[i].stiffness = limb::Mat2::Identity() * config.paddles[i].stiffness;
    w.gains[i].damping = limb::Mat2::Identity() * config.paddles[i].damping;
    w.gains[i].hinge_damping = config.scene.paddle_hinge_damping;
    w.paddle_distance[i] = config.paddles[i].distance;
  }
  return w;
}

}  // namespace limbmpc::experiment
