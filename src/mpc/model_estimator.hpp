// Online estimates of the controller's model errors (adaptive_mpc): four
// scales of the nominal model, mass, length, passive moment and paddle
// stiffness, by recursive least squares with bounded, excitation-gated
// (directional) forgetting (Astrom & Wittenmark, "Adaptive Control", 2nd ed.,
// Sec. 2.2 and 11.5; Kulhavy, "Restricted exponential forgetting in
// real-time identification", Automatica 23(5), 1987).
//
// What is fitted, and why not the one-step prediction error directly. The
// prediction error q_{k+1} - (q_k + Q dx) mixes the parameters with what the
// quasistatic model leaves out by design (the leg is still moving when it is
// measured; one period is about a third of its settling), and a fit of the
// parameters to it absorbs that structural error. Two relations the model
// states exactly, at every measurement, are used instead:
//
//  1. The static balance g(q) + h(q) = J(q)'f (Eq. 14) in absolute angles
//     (the energy-gradient form: the physically true balance, whatever form
//     the controller's QP uses). With every link's mass scaled by c_m and
//     length by c_l, g = c_m c_l g0 exactly, h = c_p h0, and, contact points
//     lying at measured distances along their links, J = J_d + c_l J_L
//     exactly (J_L the part through the proximal links' lengths). The rows
//        a g0 + c_p h0 = (J_d + c_l J_L)'f,   a = c_m c_l,
//     with J at the current length estimate, fit a and c_p (m rows, N m).
//     The length is not fitted here: a real limb's mass is not distributed
//     as the model's (MuJoCo's shank carries the foot, its centre of mass is
//     not at mid-link), and a length fitted to the balance absorbs that
//     (it went to 1.5 with the exact lengths in a first version).
//  2. The impedance across one control step: the change of the measured
//     force is c_k K0 (dx_eq - (J_d + c_l J_L) dq), the effective stiffness
//     times the change of the paddles' stretch, which also carries the
//     length through J_L dq (how far a distal contact moves when a proximal
//     link turns): nd rows, in N, per step, linearised at the estimate
//     (one Gauss-Newton step per measurement).
//
// Rows are weighted by the inverse variance of their noise (torque_sd N m,
// force_sd N), so that units do not decide; the parameters are scales (1 =
// the nominal model) with a prior of prior_sd about 1.
//
// Forgetting only along excited directions. The information matrix R of the
// estimate is discounted, R <- P R P with P = I - (1 - sqrt(lambda)) V V',
// only in the span V of the eigenvectors of this step's information whose
// eigenvalue is at least `excitation`. A parameter the data do not excite has
// a zero column in the regressor, so it is in no excited direction: its
// information is never discounted, its gain is zero and its estimate stays
// exactly where it was (a test), however long the trial. Estimates are
// clamped to their bounds after each update.
#pragma once

#include <Eigen/Core>
#include <array>

#include "limb/limb_model.hpp"

namespace limbmpc::mpc {

struct ModelScales {
  double mass = 1.0, length = 1.0, passive = 1.0, stiffness = 1.0;
};

struct EstimatorSettings {
  double forgetting = 0.98;   // lambda per excited step
  double excitation = 1.0;    // least eigenvalue of a step's information that counts as excited
  double prior_sd = 0.3;      // of each scale about 1
  double torque_sd = 0.5;     // N m, noise of a balance row
  double force_sd = 2.0;      // N, noise of a force-change row
  double min_scale = 0.5, max_scale = 2.0;  // mass, length and stiffness bounds
  double max_passive = 5.0;   // passive scale in [0, max_passive]
};

class ModelEstimator {
 public:
  ModelEstimator(limb::LimbParams nominal, EstimatorSettings settings);

  // One measurement. `dx` is the change of the equilibrium positions applied
  // since the previous measurement (null for the first).
  void observe(const limb::JointVector& q, const limb::ContactVector& f, const limb::ContactVector* dx);
  // Forgets the previous measurement (the next observe fits no force change).
  void reset_step() { have_previous_ = false; }

  ModelScales scales() const;
  // The nominal model with the estimated scales (allocates).
  limb::LimbParams adapted() const;
  int excited_directions() const { return excited_; }  // of the last observe
  // theta = (c_m c_l, c_l, c_p, c_k) and its information matrix.
  const Eigen::Vector4d& theta() const { return theta_; }
  const Eigen::Matrix4d& information() const { return info_; }

 private:
  using Rows = Eigen::Matrix<double, Eigen::Dynamic, 4, 0, limb::kMaxJoints + limb::kMaxContactRows, 4>;
  using Col = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, limb::kMaxJoints + limb::kMaxContactRows, 1>;
  // One Gauss-Newton RLS step: the rows' sensitivities phi to theta and
  // their residuals at the current estimate.
  void update(const Rows& phi, const Col& residual, const Col& w);

  limb::LimbParams nominal_;
  EstimatorSettings settings_;
  limb::LimbModel energy_;       // nominal links, energy-gradient gravity, no passive: g0
  limb::LimbModel longer_;       // lengths x2: J_L = J(2) - J(1)
  limb::LimbModel nominal_model_;
  Eigen::Vector4d theta_ = Eigen::Vector4d::Ones();
  Eigen::Matrix4d info_;
  limb::JointVector q_prev_;
  limb::ContactVector f_prev_;
  bool have_previous_ = false;
  int excited_ = 0;
};

// h scaled by a factor (the adapted model's passive moment).
std::shared_ptr<const limb::PassiveMoment> scaled_passive(std::shared_ptr<const limb::PassiveMoment> base,
                                                          double scale);

}  // namespace limbmpc::mpc
