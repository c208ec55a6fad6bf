#include "sim/impedance.hpp"

#include <stdexcept>
#include <string>

namespace limbmpc::sim {

ImpedanceController::ImpedanceController(const Scene& scene, const std::vector<PaddleGains>& gains)
    : ids_(scene.ids()), gains_(gains) {
  if (static_cast<int>(gains_.size()) != ids_.paddle_count())
    throw std::invalid_argument("the scene's " + ids_.limb->name + " has " + std::to_string(ids_.paddle_count()) +
                                " paddles; gains were given for " + std::to_string(gains_.size()));
  gravity_ = -scene.model()->opt.gravity[2];
  for (const PaddleIds& p : ids_.paddles) x_eq_.emplace_back(p.origin[0], p.origin[2]);
  pitch_target_.assign(ids_.paddles.size(), 0.0);
}

void ImpedanceController::configure(mjModel* m) {
  gravity_ = -m->opt.gravity[2];
  for (int i = 0; i < paddles(); ++i) m->dof_damping[ids_.paddles[i].dof_pitch] = gains_[i].hinge_damping;
}

limb::Vec2 ImpedanceController::paddle_position(const mjData* d, int i) const {
  const PaddleIds& p = ids_.paddles[i];
  return {p.origin[0] + d->qpos[p.qpos_x], p.origin[2] + d->qpos[p.qpos_z]};
}

limb::Vec2 ImpedanceController::paddle_velocity(const mjData* d, int i) const {
  const PaddleIds& p = ids_.paddles[i];
  return {d->qvel[p.dof_x], d->qvel[p.dof_z]};
}

void ImpedanceController::apply(const mjModel*, mjData* d) const {
  for (int i = 0; i < paddles(); ++i) {
    const PaddleIds& p = ids_.paddles[i];
    const limb::Vec2 f = gains_[i].stiffness * (x_eq_[i] - paddle_position(d, i)) -
                         gains_[i].damping * paddle_velocity(d, i) +
                         limb::Vec2(0.0, p.mass * gravity_);
    // Added, not assigned: other force sources share qfrc_applied, and the
    // world clears it once per step.
    d->qfrc_applied[p.dof_x] += f.x();
    d->qfrc_applied[p.dof_z] += f.y();
    // Explicit, like the slides' spring: stable while k h^2 << I (sim/limb_fields.hpp, kMaxPitchStiffness).
    if (gains_[i].pitch_stiffness > 0.0)
      d->qfrc_applied[p.dof_pitch] += gains_[i].pitch_stiffness * (pitch_target_[i] - d->qpos[p.qpos_pitch]);
  }
}

}  // namespace limbmpc::sim
