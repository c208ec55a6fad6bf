// A dense convex QP:
//   minimise 1/2 x'Hx + g'x  subject to  l <= Ax <= u,  lb <= x <= ub.
// Any bound may be +-infinity; l_i == u_i makes row i an equality. Empty A,
// l, u mean no general constraints; empty lb, ub mean no bounds.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace limbmpc::qp {

struct Problem {
  Eigen::MatrixXd H;   // n x n, symmetric positive (semi)definite
  Eigen::VectorXd g;   // n
  Eigen::MatrixXd A;   // m x n
  Eigen::VectorXd l;   // m
  Eigen::VectorXd u;   // m
  Eigen::VectorXd lb;  // n, or empty
  Eigen::VectorXd ub;  // n, or empty

  int variables() const { return static_cast<int>(g.size()); }
  int rows() const { return static_cast<int>(A.rows()); }
  bool has_bounds() const { return lb.size() > 0 || ub.size() > 0; }
  double objective(const Eigen::VectorXd& x) const { return 0.5 * x.dot(H * x) + g.dot(x); }
};

// Throws std::invalid_argument naming the field (H, g, A, l, u, lb, ub) when
// sizes disagree, a value is NaN, H is not symmetric, or a lower bound
// exceeds its upper bound.
void validate(const Problem& problem);

// Lower and upper bound of x_j, infinite when the problem has no bounds.
double lower_bound(const Problem& p, int j);
double upper_bound(const Problem& p, int j);

}  // namespace limbmpc::qp
