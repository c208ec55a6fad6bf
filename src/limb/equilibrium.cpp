#include "limb/equilibrium.hpp"

#include <Eigen/LU>
#include <Eigen/QR>

#include <limits>

namespace limbmpc::limb {

JointVector equilibrium_residual(const LimbModel& model, const ContactVector& x_eq,
                                 const JointVector& q, const JointVector& q_jacobian) {
  const ContactVector force = model.stiffness() * (x_eq - model.contact_points(q));
  return model.gravity(q) + model.passive(q) -
         model.contact_jacobian(q_jacobian).transpose() * force;
}

EquilibriumResult solve_equilibrium(const LimbModel& model, const ContactVector& x_eq,
                                    const JointVector& q_guess,
                                    const EquilibriumOptions& options) {
  const bool frozen = options.jacobian == JacobianMode::frozen;
  const ContactJacobian frozen_jac = model.contact_jacobian(q_guess);
  const ContactMatrix& k = model.stiffness();

  EquilibriumResult out;
  out.q = q_guess;
  auto residual_at = [&](const JointVector& q) {
    return equilibrium_residual(model, x_eq, q, frozen ? q_guess : q);
  };
  JointVector residual = residual_at(out.q);
  out.residual = residual.lpNorm<Eigen::Infinity>();

  for (out.iterations = 0; out.iterations < options.max_iterations; ++out.iterations) {
    if (out.residual <= options.residual_tolerance) break;
    const ContactJacobian jac = model.contact_jacobian(out.q);
    const ContactJacobian& jac_outer = frozen ? frozen_jac : jac;
    JointMatrix tangent = model.gravity_jacobian(out.q) + model.passive_jacobian(out.q) +
                          jac_outer.transpose() * k * jac;
    if (!frozen) {
      const ContactVector force = k * (x_eq - model.contact_points(out.q));
      tangent -= model.jacobian_transpose_derivative(out.q, force);
    }
    const JointVector step = -tangent.partialPivLu().solve(residual);
    if (!step.allFinite()) break;

    // Backtrack until the residual decreases; a full step near the solution.
    double scale = 1.0;
    bool improved = false;
    for (int halvings = 0; halvings < 30; ++halvings, scale *= 0.5) {
      const JointVector trial = out.q + scale * step;
      const JointVector trial_residual = residual_at(trial);
      const double norm = trial_residual.lpNorm<Eigen::Infinity>();
      if (norm < out.residual) {
        out.q = trial;
        residual = trial_residual;
        out.residual = norm;
        improved = true;
        break;
      }
    }
    if (!improved) break;
  }
  out.converged = out.residual <= options.residual_tolerance;
  return out;
}

ContactVector minimum_norm_holding_force(const LimbModel& model, const JointVector& q) {
  const ContactJacobian jac = model.contact_jacobian(q);
  return jac.transpose().completeOrthogonalDecomposition().solve(
      JointVector(model.gravity(q) + model.passive(q)));
}

namespace {

using PushMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, kMaxContacts>;
using PushScalars = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxContacts, 1>;

// The least-norm lambda >= 0 with push * lambda = load, by trying every
// support: the optimum's positive entries are the least-norm solution on its
// own support, so the best consistent, non-negative candidate over all
// 2^n - 1 supports is exact (n <= kMaxContacts = 6: at most 63 small solves).
// Returns false when no push-only balance exists.
bool least_norm_push_only(const PushMatrix& push, const JointVector& load, PushScalars& lambda) {
  const int n = static_cast<int>(push.cols());
  const double tolerance = 1e-9 * (1.0 + load.norm());
  double best = std::numeric_limits<double>::infinity();
  for (unsigned support = 1; support < (1u << n); ++support) {
    int width = 0;
    for (int i = 0; i < n; ++i)
      if (support & (1u << i)) ++width;
    PushMatrix columns(push.rows(), width);
    for (int i = 0, c = 0; i < n; ++i)
      if (support & (1u << i)) columns.col(c++) = push.col(i);
    const PushScalars part = columns.completeOrthogonalDecomposition().solve(load);
    if ((columns * part - load).norm() > tolerance || part.minCoeff() < 0.0) continue;
    if (part.squaredNorm() >= best) continue;
    best = part.squaredNorm();
    lambda.setZero(n);
    for (int i = 0, c = 0; i < n; ++i)
      if (support & (1u << i)) lambda[i] = part[c++];
  }
  return best < std::numeric_limits<double>::infinity();
}

}  // namespace

ContactVector normal_holding_force(const LimbModel& model, const JointVector& q, double min_push) {
  const ContactJacobian jac = model.contact_jacobian(q);
  const ContactVector normals = model.contact_normals(q);
  const int n = model.contacts();
  PushMatrix push(model.joints(), n);
  for (int i = 0; i < n; ++i)
    push.col(i) = -jac.middleRows<2>(kContactDim * i).transpose() * normals.segment<2>(kContactDim * i);
  const JointVector load = model.gravity(q) + model.passive(q);
  PushScalars lambda = push.completeOrthogonalDecomposition().solve(load);
  // With more contacts than joints the least-norm balance may pull on one
  // contact (or leave it unloaded) although other balances push on every
  // one (a heel paddle under a two-link leg): prefer the least-norm balance
  // that pushes at least min_push on each, then one that only pushes. With
  // neither, keep the pulling one, so that callers can say a contact must pull.
  if (lambda.minCoeff() < min_push && n > model.joints()) {
    PushScalars excess;
    const JointVector floor_load = load - push * PushScalars::Constant(n, min_push);
    if (min_push > 0.0 && least_norm_push_only(push, floor_load, excess))
      lambda = excess + PushScalars::Constant(n, min_push);
    else if (lambda.minCoeff() < 0.0 && least_norm_push_only(push, load, excess))
      lambda = excess;
  }
  ContactVector f(model.contact_rows());
  for (int i = 0; i < n; ++i) f.segment<2>(kContactDim * i) = -lambda[i] * normals.segment<2>(kContactDim * i);
  return f;
}

ContactVector equilibrium_positions(const LimbModel& model, const JointVector& q,
                                    const ContactVector& f) {
  return model.contact_points(q) + model.stiffness().partialPivLu().solve(f);
}

}  // namespace limbmpc::limb
