#include "limb/linearisation.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <sstream>

namespace limbmpc::limb {

Linearisation linearise(const LimbModel& model, const JointVector& q,
                        const LinearisationOptions& options, const ContactVector* force) {
  const ContactJacobian jac = model.contact_jacobian(q);
  const ContactMatrix& k = model.stiffness();
  const JointPerContact jt_k = jac.transpose() * k;

  Linearisation out;
  out.stiffness = model.gravity_jacobian(q) + model.passive_jacobian(q) + jt_k * jac;
  if (options.include_geometric_stiffness) {
    if (force == nullptr)
      throw std::invalid_argument("linearise: the geometric term needs the contact force");
    // F(q) = g + h - J(q)^T f(q), with f = K (x_eq - x(q)); dF/dq gains -d(J^T)/dq f.
    out.stiffness -= model.jacobian_transpose_derivative(q, *force);
  }

  const Eigen::JacobiSVD<JointMatrix> svd(out.stiffness);
  const auto& sigma = svd.singularValues();
  const double smallest = sigma[sigma.size() - 1];
  out.condition_number = smallest > 0.0 ? sigma[0] / smallest : INFINITY;
  if (!std::isfinite(out.condition_number) ||
      out.condition_number > options.max_condition_number) {
    std::ostringstream msg;
    msg << "dg/dq + dh/dq + J^T K J is singular or badly conditioned at q = ["
        << q.transpose() << "] (condition number " << out.condition_number << ", limit "
        << options.max_condition_number << ")";
    throw SingularLinearisation(msg.str(), out.condition_number);
  }

  out.dq_dxeq = out.stiffness.partialPivLu().solve(jt_k);   // Eq. 17
  const int rows = model.contact_rows();
  out.df_dxeq = k * (ContactMatrix::Identity(rows, rows) - jac * out.dq_dxeq);  // Eq. 19
  return out;
}

}  // namespace limbmpc::limb
