// The quasistatic planar limb (paper Sec. III): kinematics of the contact
// points, gravity, contact Jacobians and their derivatives.
//
// Coordinates: the hip (base joint) is the origin, x points distally along the
// platform, y points up. q_i is the absolute angle of link i from horizontal,
// as in the paper (0 rad points distally along the platform).
#pragma once

#include "limb/limb_params.hpp"
#include "limb/limb_types.hpp"

namespace limbmpc::limb {

class LimbModel {
 public:
  explicit LimbModel(LimbParams params);  // validates; throws std::invalid_argument

  const LimbParams& params() const { return params_; }
  int joints() const { return static_cast<int>(params_.links.size()); }
  int contacts() const { return static_cast<int>(params_.contacts.size()); }
  int contact_rows() const { return kContactDim * contacts(); }

  // Proximal joint position of link k (k == joints() gives the chain's tip).
  Vec2 joint_position(const JointVector& q, int k) const;

  // x(q): stacked contact points (Eqs. 21-22 generalised to m links).
  ContactVector contact_points(const JointVector& q) const;
  // J = dx/dq (nd x m).
  ContactJacobian contact_jacobian(const JointVector& q) const;
  // d/dq (J^T f) for a fixed force f: the geometric stiffness that Eq. 17
  // neglects by holding J constant between controller steps.
  JointMatrix jacobian_transpose_derivative(const JointVector& q, const ContactVector& f) const;
  // Outward surface normal n_i (away from the limb's interior) and tangent c_i
  // (along the link, distally) at each contact, stacked (nd).
  ContactVector contact_normals(const JointVector& q) const;
  ContactVector contact_tangents(const JointVector& q) const;

  // g(q) and dg/dq in the configured GravityForm.
  JointVector gravity(const JointVector& q) const;
  JointMatrix gravity_jacobian(const JointVector& q) const;
  // h(q) and dh/dq (zero without a PassiveMoment).
  JointVector passive(const JointVector& q) const;
  JointMatrix passive_jacobian(const JointVector& q) const;

  // Block-diagonal K (nd x nd).
  const ContactMatrix& stiffness() const { return stiffness_; }

 private:
  LimbParams params_;
  ContactMatrix stiffness_;
};

}  // namespace limbmpc::limb
