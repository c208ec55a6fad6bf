// Bounded-size Eigen types for the planar limb model.
//
// The chain length m and contact count n are run-time values, but every
// matrix has a compile-time upper bound, so nothing here touches the heap:
// the model can be linearised inside a real-time loop.
#pragma once

#include <Eigen/Core>

namespace limbmpc::limb {

inline constexpr int kMaxJoints = 6;          // m: links / pin joints
inline constexpr int kMaxContacts = 6;        // n: point contacts
inline constexpr int kContactDim = 2;         // d: planar model
inline constexpr int kMaxContactRows = kMaxContacts * kContactDim;  // nd

using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;
using JointMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, kMaxJoints>;
// Stacked contact quantities: x, f, x_eq (nd).
using ContactVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxContactRows, 1>;
// J = dx/dq, nd x m.
using ContactJacobian =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxContactRows, kMaxJoints>;
// dq/dx_eq, m x nd.
using JointPerContact =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, kMaxContactRows>;
// K and df/dx_eq, nd x nd.
using ContactMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0,
                                    kMaxContactRows, kMaxContactRows>;

// One number per contact (normal force, slip, ...).
using ContactScalars = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxContacts, 1>;

using Vec2 = Eigen::Vector2d;

// A pose given as a list (a config's start or goal, a --q option).
template <class List>
JointVector joint_vector(const List& angles) {
  JointVector q(static_cast<Eigen::Index>(angles.size()));
  Eigen::Index k = 0;
  for (const double a : angles) q[k++] = a;
  return q;
}
using Mat2 = Eigen::Matrix2d;

}  // namespace limbmpc::limb
