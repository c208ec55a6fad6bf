// The one-step MPC's quadratic program (paper Fig. 2) in the change of the
// paddles' equilibrium positions, dx = Delta x_eq (nd unknowns):
//
//   minimise  alpha ||dq_des - Q dx||^2                         (Eq. 7)
//           + sum_i beta ||f_i + F_i dx||^2                     (Eq. 8)
//           + sum_i<j gamma (n_i'(f_i + F_i dx) - n_j'(f_j + F_j dx))^2   (Eq. 9)
//   subject to
//     joint limits on the predicted angles q + Q dx              (Eq. 10)
//     |dx_k| <= step, i.e. s_1 = (1,0), s_2 = (0,1)              (Eq. 11, as bounds)
//     mu n_i'f_i^pred <= c_i'f_i^pred <= -mu n_i'f_i^pred        (Eq. 12)
//     f_break <= -n_i'f_i^pred <= f_discomfort                   (Eq. 13)
//
// with Q = dq/dx_eq, F_i the rows of df/dx_eq for contact i, f_i the
// measured force the paddle applies to the limb, and n_i, c_i the model's
// outward normal and tangent at contact i. Joint limits act on relative
// joint angles (theta_0 = q_0 from horizontal; theta_k = q_k - q_{k-1}), so
// the knee limit is on the shank's angle relative to the thigh.
#pragma once

#include <utility>
#include <vector>

#include "limb/limb_model.hpp"
#include "limb/linearisation.hpp"
#include "qp/problem.hpp"

namespace limbmpc::mpc {

struct CostWeights {
  double alpha = 5e9;  // joint tracking, Eq. 7
  double beta = 500;   // force magnitude per contact, Eq. 8
  double gamma = 1;    // normal-force difference per pair, Eq. 9
};

struct QpLimits {
  // [min, max] per joint on the relative angle, one per joint of the limb:
  // its limb file's (models/<limb>.limb.yaml, links[].limits). No default:
  // a QP for limits of another length is refused.
  std::vector<std::pair<double, double>> joint;
  double step = 0.01;           // m, per coordinate and MPC step (Eq. 11)
  double mu = 0.15;             // friction coefficient assumed by the controller (Eq. 12)
  double f_break = 5.0;         // N, least compressive normal force (Eq. 13)
  double f_discomfort = 150.0;  // N, largest normal force (Eq. 13)
};

// Which of Fig. 2's constraint groups the QP has (all, for the paper; the
// ablations drop one). The joint limits (Eq. 10) are always there.
struct QpRows {
  bool step_limit = true;     // Eq. 11, as bounds on dx
  bool friction_cone = true;  // Eq. 12
  bool normal_band = true;    // Eq. 13
};

// Where each constraint group sits among the rows of A.
struct RowLayout {
  int joint_begin = 0, joint_count = 0;        // one row per joint
  int friction_begin = 0, friction_count = 0;  // two rows per contact: lower, upper side of the cone
  int normal_begin = 0, normal_count = 0;      // one row per contact
  int rows() const { return normal_begin + normal_count; }
};

struct QpInputs {
  limb::JointVector q;          // measured angles
  limb::ContactVector force;    // measured f_robot, stacked per contact
  limb::JointVector dq_des;     // T_i - q
};

// Fills `out` (reusing its storage) and returns the row layout. `lin` must
// be the linearisation of `model` at inputs.q.
RowLayout assemble_fig2_qp(const limb::LimbModel& model, const limb::Linearisation& lin,
                           const QpInputs& inputs, const CostWeights& weights,
                           const QpLimits& limits, qp::Problem& out, const QpRows& rows = {});

// Relative joint angles theta of absolute link angles q.
limb::JointVector relative_angles(const limb::JointVector& q);

}  // namespace limbmpc::mpc
