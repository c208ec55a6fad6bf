#include "limb/passive_moment.hpp"

#include <stdexcept>

namespace limbmpc::limb {

RelativeJointSpring::RelativeJointSpring(JointVector stiffness, JointVector rest_angle)
    : stiffness_(std::move(stiffness)), rest_angle_(std::move(rest_angle)) {
  if (stiffness_.size() != rest_angle_.size())
    throw std::invalid_argument("RelativeJointSpring: stiffness and rest_angle sizes differ");
}

// theta = T q with theta_0 = q_0, theta_i = q_i - q_{i-1}; the spring's
// potential 1/2 sum k_i (theta_i - rest_i)^2 has gradient T^T k (theta - rest).
JointVector RelativeJointSpring::moment(const JointVector& q) const {
  const int m = static_cast<int>(q.size());
  JointVector joint_torque(m);
  for (int i = 0; i < m; ++i) {
    const double theta = i == 0 ? q[0] : q[i] - q[i - 1];
    joint_torque[i] = stiffness_[i] * (theta - rest_angle_[i]);
  }
  JointVector h(m);
  for (int j = 0; j < m; ++j) h[j] = joint_torque[j] - (j + 1 < m ? joint_torque[j + 1] : 0.0);
  return h;
}

JointMatrix RelativeJointSpring::jacobian(const JointVector& q) const {
  const int m = static_cast<int>(q.size());
  JointMatrix t = JointMatrix::Identity(m, m);
  for (int i = 1; i < m; ++i) t(i, i - 1) = -1.0;
  return t.transpose() * stiffness_.asDiagonal() * t;
}

}  // namespace limbmpc::limb
