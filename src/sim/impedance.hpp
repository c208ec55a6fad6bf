// The paddles' Cartesian impedance law (paper Eq. 23), applied before every
// physics step since MuJoCo 2.2 has no engine plugins:
//   f = K (x_eq - x) - D xdot + G_hat
// on each paddle's two slide joints (G_hat cancels the paddle's weight).
//
// The hinge's derivative term (Eq. 24, d = 20 N m s/rad) is given to MuJoCo
// as the hinge's dof_damping, which its Euler integrator treats implicitly:
// applied explicitly it would be unstable, since d dt / I = 20 x 0.001 /
// 0.0019 ~ 10 for the 1 kg, 0.15 m paddle at 1 kHz.
//
// A paddle may also have a wrist that turns it with its link: a spring of
// pitch_stiffness toward a pitch target (the link's angle as the robot knows
// it, set at the control rate). The paper's paddles have none (0: the hinge
// turns only as the contact turns it). On a sharply curved surface, a heel,
// a free paddle rolls: one point contact leaves its angle undetermined.
#pragma once

#include <vector>

#include "limb/limb_types.hpp"
#include "sim/scene.hpp"

namespace limbmpc::sim {

struct PaddleGains {
  limb::Mat2 stiffness = limb::Mat2::Identity() * 1000.0;  // N/m
  limb::Mat2 damping = limb::Mat2::Identity() * 600.0;     // N s/m
  double hinge_damping = 20.0;                             // N m s/rad
  double pitch_stiffness = 0.0;                            // N m/rad toward the pitch target; 0: none
};

class ImpedanceController {
 public:
  // One gain per paddle of the scene's limb, in its order.
  ImpedanceController(const Scene& scene, const std::vector<PaddleGains>& gains);

  // Writes the hinge damping into the model and takes its gravity for G_hat
  // (call once per model copy, after its gravity is set).
  void configure(mjModel* m);
  // Adds Eq. 23 to qfrc_applied on the paddles' slides (the caller clears
  // qfrc_applied once per step). No allocation.
  void apply(const mjModel* m, mjData* d) const;

  limb::Vec2 paddle_position(const mjData* d, int i) const;   // world x, z of the paddle's centre
  limb::Vec2 paddle_velocity(const mjData* d, int i) const;
  const limb::Vec2& equilibrium(int i) const { return x_eq_[i]; }
  void set_equilibrium(int i, const limb::Vec2& x_eq) { x_eq_[i] = x_eq; }
  // The angle (rad, about the hinge's axis) a paddle with a wrist turns to.
  void set_pitch_target(int i, double angle) { pitch_target_[i] = angle; }
  double pitch_target(int i) const { return pitch_target_[i]; }
  const PaddleGains& gains(int i) const { return gains_[i]; }
  int paddles() const { return static_cast<int>(gains_.size()); }

 private:
  const SceneIds& ids_;
  std::vector<PaddleGains> gains_;
  std::vector<limb::Vec2> x_eq_;
  std::vector<double> pitch_target_;
  double gravity_ = 9.81;
};

}  // namespace limbmpc::sim
