// Classic small QPs shared by the solver tests.
#pragma once

#include "qp/problem.hpp"

namespace limbmpc::qp {

// Hock & Schittkowski 35: min 9 - 8x1 - 6x2 - 4x3 + 2x1^2 + 2x2^2 + x3^2 + 2x1x2 + 2x1x3
// s.t. x1 + x2 + 2x3 <= 3, x >= 0. Optimum (4/3, 7/9, 4/9), f = 1/9 (the 9 is left out).
inline Problem hs35() {
  const double inf = std::numeric_limits<double>::infinity();
  Problem p;
  p.H.resize(3, 3);
  p.H << 4, 2, 2, 2, 4, 0, 2, 0, 2;
  p.g = Eigen::Vector3d(-8, -6, -4);
  p.A = Eigen::RowVector3d(1, 1, 2);
  p.l = Eigen::VectorXd::Constant(1, -inf);
  p.u = Eigen::VectorXd::Constant(1, 3.0);
  p.lb = Eigen::Vector3d::Zero();
  p.ub = Eigen::Vector3d::Constant(inf);
  return p;
}

}  // namespace limbmpc::qp
