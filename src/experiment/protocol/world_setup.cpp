#include "experiment/protocol/world_setup.hpp"

#include <stdexcept>

namespace limbmpc::experiment {

sim::WorldConfig world_config(const Config& config) {
  const sim::LimbDescription& limb = limb_description(config);
  if (static_cast<int>(config.leg.links.size()) != limb.link_count() ||
      static_cast<int>(config.paddles.size()) != limb.paddle_count())
    throw std::invalid_argument("the MuJoCo scene's " + limb.name + " has " + std::to_string(limb.link_count()) +
                                " links (" + limb.link_list() + ") and " + std::to_string(limb.paddle_count()) +
                                " paddles; the config gives " + std::to_string(config.leg.links.size()) + " and " +
                                std::to_string(config.paddles.size()));
  sim::WorldConfig w;
  w.timestep = config.scene.timestep;
  w.noslip_iterations = config.scene.noslip_iterations;
  w.gravity = config.leg.gravity;
  w.passive = world_passive(config.human);
  w.last_link_length = limb.links.back().scene_length;
  for (const PaddleConfig& p : config.paddles) {
    // The config's links are the limb's, in its order (the reader checks
    // the count); a paddle's link is found by name among them.
    int link = -1;
    for (int k = 0; k < limb.link_count(); ++k)
      if (config.leg.links[k].name == p.link) link = k;
    if (link < 0) throw std::invalid_argument("paddle on '" + p.link + "': no such link of the " + limb.name);
    sim::PaddleGains g;
    g.stiffness = limb::Mat2::Identity() * p.stiffness;
    g.damping = limb::Mat2::Identity() * p.damping;
    g.hinge_damping = config.scene.paddle_hinge_damping;
    g.pitch_stiffness = p.pitch_stiffness;
    w.gains.push_back(g);
    w.paddle_link.push_back(link);
    w.paddle_distance.push_back(p.distance);
  }
  return w;
}

}  // namespace limbmpc::experiment
