#include "experiment/protocol/hold.hpp"

#include <cmath>

#include "experiment/protocol/placement.hpp"
#include "experiment/protocol/world_setup.hpp"

namespace limbmpc::experiment {

HoldResult hold_pose(const sim::Scene& scene, const Config& config, const HoldOptions& o) {
  sim::World world(scene, world_config(config));
  const limb::JointVector pose = limb::joint_vector(o.q);
  world.set_limb_pose(pose);
  const Placement placed = place_paddles(world, config.controller.mpc.limits.f_break);
  const double dt = world.model()->opt.timestep;
  const long settle_steps = std::lround(o.settle / dt), steps = std::lround(o.seconds / dt);
  for (long k = 0; k < settle_steps; ++k) world.step();
  world.reset_reference();
  HoldResult r;
  sim::Measurement m;
  const double physics_before = world.physics_seconds();
  for (long k = 0; k < steps && !world.faulted(); ++k) {
    world.step(&m);
    r.worst_angle_error = std::max(r.worst_angle_error, (m.q - pose).lpNorm<Eigen::Infinity>());
    r.max_trunk_displacement = std::max(r.max_trunk_displacement, m.trunk_displacement);
    ++r.steps;
  }
  r.fault = world.fault();
  r.final_angle_error = (m.q - pose).lpNorm<Eigen::Infinity>();
  r.final_trunk_displacement = m.trunk_displacement;
  for (std::size_t i = 0; i < m.paddles.size(); ++i) {
    r.measured_force.push_back(m.paddles[i].force);
    r.predicted_force.push_back(placed.predicted_force.segment<2>(2 * static_cast<Eigen::Index>(i)));
    r.leg_contacts.push_back(m.paddles[i].contacts);
  }
  r.contacts = world.data()->ncon;
  r.noslip_iterations = world.model()->opt.noslip_iterations;
  r.physics_us_per_step = r.steps > 0 ? 1e6 * (world.physics_seconds() - physics_before) / r.steps : 0.0;
  return r;
}

}  // namespace limbmpc::experiment
