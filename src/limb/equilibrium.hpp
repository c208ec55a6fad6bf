// Static equilibrium of the quasistatic model (Eq. 14):
//   g(q) + h(q) = J^T K (x_eq - x(q)).
#pragma once

#include "limb/limb_model.hpp"

namespace limbmpc::limb {

enum class JacobianMode {
  full,    // J = J(q) everywhere: the true static balance of the chain
  frozen,  // J held at its value at the initial guess, as Eq. 14 is written;
           // its derivative in x_eq is exactly Eq. 17
};

struct EquilibriumOptions {
  JacobianMode jacobian = JacobianMode::full;
  double residual_tolerance = 1e-11;  // N m, infinity norm of the balance
  int max_iterations = 100;
};

struct EquilibriumResult {
  JointVector q;
  double residual = 0.0;  // infinity norm at q
  int iterations = 0;
  bool converged = false;
};

// Damped Newton from q_guess with a backtracking line search on the residual.
EquilibriumResult solve_equilibrium(const LimbModel& model, const ContactVector& x_eq,
                                    const JointVector& q_guess,
                                    const EquilibriumOptions& options = {});

// Residual g + h - J^T K (x_eq - x(q)) with J = J(q_jacobian).
JointVector equilibrium_residual(const LimbModel& model, const ContactVector& x_eq,
                                 const JointVector& q, const JointVector& q_jacobian);

// The smallest contact force (2-norm) that balances g + h at q: f = pinv(J^T)(g + h).
ContactVector minimum_norm_holding_force(const LimbModel& model, const JointVector& q);

// Forces that push along each contact's inward normal only (no friction
// needed): f_i = -lambda_i n_i with sum J_i'f_i = g + h, the smallest such
// lambda in the least-squares sense. With more contacts than joints, when
// that lambda has an entry below min_push (N): the balance with every
// lambda_i >= min_push whose excess over it is smallest, if there is one,
// else the smallest with lambda >= 0, if there is one. A negative lambda
// left in the result means no contact set can hold q by pushing alone. This
// is how the paddles are placed (min_push: the MPC's f_break, Eq. 13).
ContactVector normal_holding_force(const LimbModel& model, const JointVector& q, double min_push = 0.0);

// Equilibrium positions that hold the limb at q with contact forces f:
// x_eq = x(q) + K^-1 f. Used to place the paddles.
ContactVector equilibrium_positions(const LimbModel& model, const JointVector& q,
                                    const ContactVector& f);

}  // namespace limbmpc::limb
