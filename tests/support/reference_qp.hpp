// An exact reference QP solver for tests and benchmarks: enumerates active
// sets in order of size, in long double, and returns the first that meets
// the KKT conditions. For strictly convex H the solution x is unique, so any
// KKT active set gives it. Exponential in size: for small problems only.
#pragma once

#include <Eigen/Core>

#include "qp/problem.hpp"

namespace limbmpc::testing {

struct ReferenceSolution {
  bool feasible = false;  // false: no active set satisfies KKT (infeasible)
  Eigen::VectorXd x;
  double objective = 0.0;
  long subsets_tried = 0;
};

// H must be positive definite.
ReferenceSolution brute_force_qp(const qp::Problem& p);

// Relative distance between two solutions.
double relative_x_error(const Eigen::VectorXd& x, const Eigen::VectorXd& reference);

}  // namespace limbmpc::testing
