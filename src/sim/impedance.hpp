// The paddles' Cartesian impedance law (paper Eq. 23), applied before every
// physics step since MuJoCo 2.2 has no engine plugins:
//   f = K (x_eq - x) - D xdot + G_hat
// on each paddle's two slide joints (G_hat cancels the paddle's weight).
//
// The hinge's derivative term (Eq. 24, d = 20 N m s/rad) is given to MuJoCo
// as the hinge's dof_damping, which its Euler integrator treats implicitly:
// applied explicitly it would be unstable, since d dt / I = 20 x 0.001 /
// 0.0019 ~ 10 for the 1 kg, 0.15 m paddle at 1 kHz.
#pragma once

#include <vector>

#include "limb/limb_types.hpp"
#include "sim/scene.hpp"

namespace limbmpc::sim {

struct PaddleGains {
  limb::Mat2 stiffness = limb::Mat2::Identity() * 1000.0;  // N/m
  limb::Mat2 damping = limb::Mat2::Identity() * 600.0;     // N s/m
  double hinge_damping = 20.0;                             // N m s/rad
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
  const PaddleGains& gains(int i) const { return gains_[i]; }
  int paddles() const { return static_cast<int>(gains_.size()); }

 private:
  const SceneIds& ids_;
  std::vector<PaddleGains> gains_;
  std::vector<limb::Vec2> x_eq_;
  double gravity_ = 9.81;
};

}  // namespace limbmpc::sim
