// Soft mode: the elastic version of a QP, so that the MPC always has a
// best-effort step when the hard problem is infeasible.
//
// Each chosen constraint c (row of A, or m + j for a bound) gets a slack
// s_c >= 0 that widens it to l_c - s_c <= a_c'x <= u_c + s_c, paid for by an
// exact L1 penalty rho_c s_c (plus 1/2 delta s_c^2 with delta = 1e-9 rho_c,
// which keeps the problem strictly convex without changing which
// constraints relax). With rho_c above the largest multiplier the elastic
// problem returns the hard optimum whenever one exists.
//
// The default penalty is scaled to the multipliers it must exceed: with
// every variable's bounds hard and finite, a unit-norm row's multiplier is
// about the gradient's size over the box, G = max|g| + max|H| max|bound|,
// and rho = 1e4 G (1 if G = 0). For the MPC's QP with the paper's weights
// (alpha = 5e9, steps of 0.01 m) that is about 1e4 times the multipliers,
// where 1e6 max|H| was about 1e16: far past what the solver's tolerances
// can resolve against the cost. Without finite hard bounds there is no such
// scale and the penalty is 1e6 max(1, max|H|, max|g|) as before.
#pragma once

#include <vector>

#include "qp/solver.hpp"

namespace limbmpc::qp {

struct SoftOptions {
  std::vector<int> soft;  // constraint indices allowed to relax
  double penalty = 0.0;   // rho for a unit-norm row; 0 picks the default
};

// The penalty rho chosen when SoftOptions::penalty is 0 (`soft` sorted).
double default_penalty(const Problem& problem, const std::vector<int>& soft);

class ElasticSolver {
 public:
  explicit ElasticSolver(QpSolver& inner) : inner_(inner) {}
  // out.x has the problem's n variables; out.relaxed lists the constraints
  // that were violated and by how much (in their own units).
  void solve(const Problem& problem, const SoftOptions& options, Result& out);

 private:
  QpSolver& inner_;
  Problem elastic_;
  Result inner_result_;
  std::vector<int> row_of_;  // elastic row -> original constraint
};

}  // namespace limbmpc::qp
