// A dual active-set QP solver (Goldfarb & Idnani, 1983) for small dense
// problems, with warm starts, written for the MPC's 4-variable QPs but
// general in size.
//
// Method. The problem is first equilibrated: x = D x~ with D = diag(H)^-1/2
// (Jacobi scaling), and every constraint row is normalised to unit length in
// the scaled variables, so that tolerances are relative. Starting from the
// unconstrained minimum, the most violated constraint is added at each step;
// dual steps drop constraints whose multipliers would turn negative. The
// factorisation J = L^-T Q, J'N = [R; 0] (L the Cholesky factor of H, N the
// active normals) is updated by Givens rotations on every add and drop, and
// x and the multipliers are recomputed from it at the end so that no drift
// from incremental updates remains.
//
// Step lengths are never negative: a multiplier that rounding left a hair
// below zero would otherwise give a step backwards.
//
// A linearly dependent candidate (||J2'n|| <= dependency_tolerance ||J'n||)
// takes a pure dual step; if no active multiplier limits that step the
// problem is infeasible. Ties are broken by lowest constraint index, so
// results are deterministic.
//
// Warm start: the given active set is factorised directly (dependent members
// are skipped), x and the multipliers are computed in closed form, and
// members with negative multipliers are dropped one at a time. That leaves a
// dual-feasible start for the main loop, which finishes at once when the
// guess was right.
//
// Semidefinite H: a proximal-point outer loop solves
//   min 1/2 x'(H + rho I)x + (g - rho x_k)'x
// repeatedly, each solve warm-started from the last active set, until x
// stops moving (x_k converges to a solution of the original problem);
// rho = proximal_weight on the unit scaled diagonal. "Stops moving" is
// relative to x itself (no floor of 1, which stopped a tiny problem at its
// first round). The problem is unbounded only when the rounds take equal
// steps along a direction of zero curvature that lowers the objective and
// that no finite constraint side blocks (a far bound is not "unbounded").
// The loop allocates nothing once the workspace is sized.
//
// Every answer called optimal is checked: the KKT residuals of the original
// problem (qp/kkt.hpp; stationarity and dual sign relative to the problem's
// own gradient, feasibility as feasibility_tolerance means it) must be at
// most kkt_tolerance, else the status is failed with the residuals in
// Result::message.
//
// Iterations. One iteration is one pass of the dual active-set loop (a
// constraint added, or a dependent/blocking one dropped). max_iterations caps
// each inner solve: a strictly convex problem is one solve; with semidefinite
// H every proximal round is one, and the rounds have their own cap,
// max_proximal_iterations (either cap gives Status::max_iterations, with x
// the last iterate: not an answer; the MPC falls back to NLopt).
// Result::iterations is the total over all inner solves,
// Result::proximal_iterations the number of rounds (0 when H is definite).
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <vector>

#include "qp/kkt.hpp"
#include "qp/problem.hpp"
#include "qp/result.hpp"
#include "qp/solver.hpp"

namespace limbmpc::qp {

struct ActiveSetOptions {
  double feasibility_tolerance = 1e-10;  // scaled, relative to max(1, |bound|)
  double dependency_tolerance = 1e-11;
  int max_iterations = 0;                // per inner solve; 0 picks 10 (n + m) + 100
  double proximal_weight = 1e-6;
  int max_proximal_iterations = 2000;    // proximal rounds (semidefinite H only)
  double proximal_tolerance = 1e-14;     // relative change of x that ends the outer loop
  double kkt_tolerance = 1e-6;           // the final check of an optimal answer (kkt_residuals' worst)
};

class ActiveSetSolver final : public QpSolver {
 public:
  explicit ActiveSetSolver(ActiveSetOptions options = {}) : options_(options) {}

  // Solves into `out`, reusing its storage: repeated solves of problems of
  // the same size do not allocate.
  void solve(const Problem& problem, Result& out, const ActiveSet* warm = nullptr) override;
  const char* name() const override { return "active_set"; }
  Result solve(const Problem& problem, const ActiveSet* warm = nullptr) {
    Result r;
    solve(problem, r, warm);
    return r;
  }

  const ActiveSetOptions& options() const { return options_; }

 private:
  // A half-constraint: constraint c (row c < m, bound c - m otherwise) on its
  // lower (normal +a, bound l) or upper side (normal -a, bound -u).
  static int id(int constraint, bool upper) { return 2 * constraint + (upper ? 1 : 0); }
  static int constraint_of(int id) { return id / 2; }
  static bool upper_of(int id) { return (id & 1) != 0; }

  void prepare(const Problem& problem);
  bool factorise(const Eigen::MatrixXd& h);
  Status solve_strict(const Eigen::VectorXd& g, const ActiveSet* warm);
  Status solve_semidefinite(const ActiveSet* warm);
  void write_result(const Problem& problem, Status status, Result& out) const;

  // Normal'x - bound of half-constraint k at the current x.
  double slack(int k) const;
  double bound(int k) const;
  double tolerance(int k) const;
  void update_row_values();  // ax_ = a_ x_
  bool is_equality(int constraint) const { return kind_[constraint] == Kind::equality; }
  void dual_direction(int k);  // d = J'n_k
  void add_constraint(int k);  // uses d_
  void drop_constraint(int position);
  void solve_from_factorisation(const Eigen::VectorXd& g);
  void copy_active_set(ActiveSet& out) const;
  bool blocked_along(const Eigen::VectorXd& direction) const;  // a finite side stops the ray x + t d
  void check_kkt(const Problem& problem, Result& out);

  enum class Kind : unsigned char { none, inequality, equality };

  ActiveSetOptions options_;
  int n_ = 0, m_ = 0;
  // Scaled problem.
  Eigen::MatrixXd h_;      // D H D
  Eigen::VectorXd g_;      // D g
  Eigen::MatrixXd a_;      // unit rows of A D
  Eigen::VectorXd lower_;  // per constraint (rows then bounds), scaled
  Eigen::VectorXd upper_;
  Eigen::VectorXd tol_lower_, tol_upper_;  // feasibility tolerance per side
  Eigen::VectorXd scale_;     // D
  Eigen::VectorXd row_norm_;  // ||row of A D||
  std::vector<Kind> kind_;
  const char* trivially_infeasible_ = nullptr;  // why, when no x can be feasible
  // Factorisation and iterate.
  Eigen::MatrixXd chol_, j0_, j_, r_;
  Eigen::VectorXd x_, ax_, d_, z_, rvec_, u_, w_, work_, g_prox_, x_prev_, direction_, hd_;
  // Semidefinite path and the final check, kept so that repeated solves do not allocate.
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen_;
  Eigen::MatrixXd h_reg_;
  ActiveSet guess_;
  KktWorkspace kkt_;
  std::vector<int> active_;  // half-constraint ids, in factorisation order
  std::vector<char> is_active_;  // per constraint
  int q_ = 0;
  int iterations_ = 0;            // inner iterations, summed over proximal rounds
  int proximal_iterations_ = 0;
  int max_iterations_ = 0;        // per inner solve
};

}  // namespace limbmpc::qp
