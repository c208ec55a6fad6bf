// h(q): moments the limb generates by itself, tau_human = -h(q) (Eq. 5).
//
// The paper's ragdoll has none (h = 0). A passive-elastic joint model such as
// Riener & Edrich's can be plugged in by implementing this interface.
#pragma once

#include "limb/limb_types.hpp"

namespace limbmpc::limb {

class PassiveMoment {
 public:
  virtual ~PassiveMoment() = default;
  // q holds absolute link angles from horizontal.
  virtual JointVector moment(const JointVector& q) const = 0;
  virtual JointMatrix jacobian(const JointVector& q) const = 0;
};

// A linear torsional spring on each joint's relative angle
// (theta_0 = q_0, theta_i = q_i - q_{i-1}): h acts like a joint torque, so it
// is mapped into absolute angles with the same transform as g.
class RelativeJointSpring final : public PassiveMoment {
 public:
  RelativeJointSpring(JointVector stiffness, JointVector rest_angle);
  JointVector moment(const JointVector& q) const override;
  JointMatrix jacobian(const JointVector& q) const override;

 private:
  JointVector stiffness_;   // N m / rad per joint
  JointVector rest_angle_;  // rad, relative
};

}  // namespace limbmpc::limb
