// Random QP families for tests and benchmarks.
#pragma once

#include <random>

#include "mpc/fig2_qp.hpp"
#include "qp/problem.hpp"

namespace limbmpc::testing {

// The Fig. 2 QP at a random leg state: random pose within the joint limits,
// random stiffness, model mass/length error, forces near those that hold the
// true leg, desired step, and weights alpha in [1, 5e9] (log-uniform).
qp::Problem mpc_shaped_qp(std::mt19937& rng);

// A leg state from which a Fig. 2 QP is built; drift() moves it as one MPC
// step would (a few mrad, about a newton), so consecutive QPs form the
// sequence a warm-started controller sees.
struct MpcState {
  double stiffness = 1000.0, mass_scale = 1.0, length_scale = 1.0;
  limb::JointVector q;
  limb::ContactVector force;
  limb::JointVector dq_des;
  mpc::CostWeights weights;
};
MpcState random_mpc_state(std::mt19937& rng, bool paper_weights);
void drift(std::mt19937& rng, MpcState& state);
qp::Problem build_mpc_qp(const MpcState& state);

// Strictly convex, feasible by construction: a random point satisfies every
// row and bound; condition of H up to `condition`; some bounds infinite,
// some rows equalities when `equalities` is set.
qp::Problem random_dense_qp(std::mt19937& rng, int n, int m, double condition, bool equalities);

// Problems whose solution x* is known by construction (a KKT point with
// chosen multipliers); the families are degenerate on purpose.
struct KnownSolution {
  qp::Problem problem;
  Eigen::VectorXd x;
};
enum class Degeneracy { duplicate_rows, parallel_rows, redundant_rows, crowded_vertex };
KnownSolution degenerate_qp(std::mt19937& rng, int n, Degeneracy kind);
// Positive semidefinite H (rank < n), unique solution at a vertex.
KnownSolution semidefinite_qp(std::mt19937& rng, int n);

// Infeasible by a Farkas certificate: a positive combination of rows is zero
// while the same combination of their lower bounds is positive.
qp::Problem infeasible_qp(std::mt19937& rng, int n, int m);

}  // namespace limbmpc::testing
