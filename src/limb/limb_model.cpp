#include "limb/limb_model.hpp"

#include <cmath>

namespace limbmpc::limb {
namespace {

Vec2 direction(double angle) { return {std::cos(angle), std::sin(angle)}; }
// d/dangle of direction(angle).
Vec2 direction_derivative(double angle) { return {-std::sin(angle), std::cos(angle)}; }
// Outward normal of a link's underside: the link direction turned by -pi/2.
Vec2 underside_normal(double angle) { return {std::sin(angle), -std::cos(angle)}; }

// dU/dq_j = lever_weight(j) * cos(q_j) for the potential U = g * sum_k m_k y_com_k
// in absolute angles: link j's own weight at its centre of mass, plus every
// distal link's weight carried through its length.
double lever_weight(const LimbParams& p, int j) {
  double distal_mass = 0.0;
  for (std::size_t k = j + 1; k < p.links.size(); ++k) distal_mass += p.links[k].mass;
  const LinkParams& link = p.links[j];
  return p.gravity * link.length * (link.com_fraction * link.mass + distal_mass);
}

}  // namespace

LimbModel::LimbModel(LimbParams params) : params_(std::move(params)) {
  validate(params_);
  const int rows = contact_rows();
  stiffness_.setZero(rows, rows);
  for (int i = 0; i < contacts(); ++i)
    stiffness_.block<2, 2>(kContactDim * i, kContactDim * i) = params_.contacts[i].stiffness;
}

Vec2 LimbModel::joint_position(const JointVector& q, int k) const {
  Vec2 p = Vec2::Zero();
  for (int j = 0; j < k; ++j) p += params_.links[j].length * direction(q[j]);
  return p;
}

ContactVector LimbModel::contact_points(const JointVector& q) const {
  ContactVector x(contact_rows());
  for (int i = 0; i < contacts(); ++i) {
    const ContactParams& c = params_.contacts[i];
    const double r = params_.contact_radius(i);
    x.segment<2>(kContactDim * i) = joint_position(q, c.link) + c.distance * direction(q[c.link]) +
                                    r * underside_normal(q[c.link]);
  }
  return x;
}

ContactJacobian LimbModel::contact_jacobian(const JointVector& q) const {
  ContactJacobian jac = ContactJacobian::Zero(contact_rows(), joints());
  for (int i = 0; i < contacts(); ++i) {
    const ContactParams& c = params_.contacts[i];
    for (int j = 0; j < c.link; ++j)
      jac.block<2, 1>(kContactDim * i, j) = params_.links[j].length * direction_derivative(q[j]);
    const double r = params_.contact_radius(i);
    // d/dq of r * (sin q, -cos q) is r * (cos q, sin q).
    jac.block<2, 1>(kContactDim * i, c.link) =
        c.distance * direction_derivative(q[c.link]) + r * direction(q[c.link]);
  }
  return jac;
}

JointMatrix LimbModel::jacobian_transpose_derivative(const JointVector& q,
                                                      const ContactVector& f) const {
  // Each term of x_i depends on a single angle, so d^2 x_i / dq_j dq_k vanishes
  // for j != k and equals minus that angle's own terms for j == k.
  JointMatrix result = JointMatrix::Zero(joints(), joints());
  for (int i = 0; i < contacts(); ++i) {
    const ContactParams& c = params_.contacts[i];
    const Vec2 fi = f.segment<2>(kContactDim * i);
    for (int j = 0; j < c.link; ++j)
      result(j, j) -= params_.links[j].length * direction(q[j]).dot(fi);
    const double r = params_.contact_radius(i);
    result(c.link, c.link) -=
        (c.distance * direction(q[c.link]) + r * underside_normal(q[c.link])).dot(fi);
  }
  return result;
}

ContactVector LimbModel::contact_normals(const JointVector& q) const {
  ContactVector n(contact_rows());
  for (int i = 0; i < contacts(); ++i)
    n.segment<2>(kContactDim * i) = underside_normal(q[params_.contacts[i].link]);
  return n;
}

ContactVector LimbModel::contact_tangents(const JointVector& q) const {
  ContactVector t(contact_rows());
  for (int i = 0; i < contacts(); ++i)
    t.segment<2>(kContactDim * i) = direction(q[params_.contacts[i].link]);
  return t;
}

JointVector LimbModel::gravity(const JointVector& q) const {
  const int m = joints();
  JointVector energy(m);
  for (int j = 0; j < m; ++j) energy[j] = lever_weight(params_, j) * std::cos(q[j]);
  if (params_.gravity_form == GravityForm::energy_gradient) return energy;
  // Eq. 20: row i is the moment about joint i of all links from i outward,
  // which is the sum of the absolute-angle gradients from i outward.
  JointVector torque(m);
  double tail = 0.0;
  for (int i = m - 1; i >= 0; --i) {
    tail += energy[i];
    torque[i] = tail;
  }
  return torque;
}

JointMatrix LimbModel::gravity_jacobian(const JointVector& q) const {
  const int m = joints();
  JointVector curvature(m);  // d/dq_j of the absolute-angle gradient j
  for (int j = 0; j < m; ++j) curvature[j] = -lever_weight(params_, j) * std::sin(q[j]);
  JointMatrix dg = JointMatrix::Zero(m, m);
  if (params_.gravity_form == GravityForm::energy_gradient) {
    dg.diagonal() = curvature;
    return dg;
  }
  for (int i = 0; i < m; ++i)
    for (int j = i; j < m; ++j) dg(i, j) = curvature[j];
  return dg;
}

JointVector LimbModel::passive(const JointVector& q) const {
  if (!params_.passive) return JointVector::Zero(joints());
  return params_.passive->moment(q);
}

JointMatrix LimbModel::passive_jacobian(const JointVector& q) const {
  if (!params_.passive) return JointMatrix::Zero(joints(), joints());
  return params_.passive->jacobian(q);
}

}  // namespace limbmpc::limb
