#include "limb/equilibrium.hpp"

#include <Eigen/LU>
#include <Eigen/QR>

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

ContactVector normal_holding_force(const LimbModel& model, const JointVector& q) {
  const ContactJacobian jac = model.contact_jacobian(q);
  const ContactVector normals = model.contact_normals(q);
  const int n = model.contacts();
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, kMaxContacts> push(model.joints(), n);
  for (int i = 0; i < n; ++i)
    push.col(i) = -jac.middleRows<2>(kContactDim * i).transpose() * normals.segment<2>(kContactDim * i);
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxContacts, 1> lambda =
      push.completeOrthogonalDecomposition().solve(JointVector(model.gravity(q) + model.passive(q)));
  ContactVector f(model.contact_rows());
  for (int i = 0; i < n; ++i) f.segment<2>(kContactDim * i) = -lambda[i] * normals.segment<2>(kContactDim * i);
  return f;
}

ContactVector equilibrium_positions(const LimbModel& model, const JointVector& q,
                                    const ContactVector& f) {
  return model.contact_points(q) + model.stiffness().partialPivLu().solve(f);
}

}  // namespace limbmpc::limb
