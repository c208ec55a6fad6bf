// The MPC's solve-and-fallback chain, shared by every QP-based controller
// (the paper's one-step MPC and horizon_mpc): the configured backend first;
// when the active-set solver gives no answer (max_iterations, or failed: its
// final KKT check did not hold), NLopt solves the same hard QP and the step is
// soft with a message saying so; when the hard QP is infeasible (in soft mode)
// the elastic problem is solved instead: the chosen rows soft, the bounds
// (the step limits) hard. Nothing falls back silently.
//
// The warm start (the last hard answer's active set) lives here too, so that
// every controller warm-starts the same way.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "mpc/controller.hpp"

namespace limbmpc::mpc {

// What the chain returns: the answer used (x empty-sized to the problem and
// zero when failed), how it was found and why it is not a hard one.
struct QpAnswer {
  Eigen::VectorXd x;
  StepKind kind = StepKind::failed;
  qp::Status status = qp::Status::failed;
  int iterations = 0;
  qp::ActiveSet active;
  std::vector<qp::Relaxation> relaxed;
  std::string message;  // "" for a hard answer
};

class QpChain {
 public:
  explicit QpChain(const MpcParams& params);

  // Solves `problem`; rows [0, soft_rows) of A may relax in the elastic
  // retry. Warm-starts from the last hard answer unless forget() was called.
  // Reuses `out`'s storage.
  void solve(const qp::Problem& problem, int soft_rows, QpAnswer& out);
  // The next solve starts cold (after a failed step, or a new problem size).
  void forget() { have_warm_ = false; }
  // Sets the warm start explicitly (a second pass over a changed problem of the same size).
  void warm_start(const qp::ActiveSet& active) {
    warm_ = active;
    have_warm_ = true;
  }

 private:
  MpcParams params_;
  std::unique_ptr<qp::QpSolver> solver_;
  std::unique_ptr<qp::QpSolver> fallback_;  // NLopt behind the active-set solver (null for nlopt itself)
  qp::ElasticSolver elastic_;
  qp::SoftOptions soft_;
  qp::Result result_;
  qp::ActiveSet warm_;
  bool have_warm_ = false;
};

}  // namespace limbmpc::mpc
