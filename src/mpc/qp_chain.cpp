#include "mpc/qp_chain.hpp"

#include "qp/active_set_solver.hpp"

namespace limbmpc::mpc {

QpChain::QpChain(const MpcParams& params)
    : params_(params),
      solver_(params.backend == qp::Backend::active_set ? std::make_unique<qp::ActiveSetSolver>(params.active_set)
                                                        : qp::make_solver(params.backend)),
      fallback_(params.backend == qp::Backend::active_set ? qp::make_solver(qp::Backend::nlopt) : nullptr),
      elastic_(*solver_) {}

void QpChain::solve(const qp::Problem& problem, int soft_rows, QpAnswer& out) {
  out.relaxed.clear();
  out.message.clear();
  out.iterations = 0;
  solver_->solve(problem, result_, have_warm_ ? &warm_ : nullptr);
  out.iterations = result_.iterations;
  bool fell_back = false;
  if ((result_.status == qp::Status::max_iterations || result_.status == qp::Status::failed) && fallback_) {
    // No answer from the active set (never an answer to use as it is): the
    // same hard QP through NLopt.
    out.message = std::string("active-set QP ") + qp::to_string(result_.status) +
                  (result_.message.empty() ? "" : " (" + result_.message + ")") + "; solved by NLopt instead";
    fallback_->solve(problem, result_, nullptr);
    out.iterations += result_.iterations;
    fell_back = true;
  }
  out.status = result_.status;
  if (result_.status == qp::Status::optimal) {
    out.kind = fell_back ? StepKind::soft : StepKind::hard;
  } else if (params_.soft_mode && result_.status == qp::Status::infeasible) {
    // Rows soft (joint limits, friction, normal band); step limits stay hard.
    soft_.soft.resize(soft_rows);
    for (int r = 0; r < soft_rows; ++r) soft_.soft[r] = r;
    elastic_.solve(problem, soft_, result_);
    out.iterations += result_.iterations;
    out.status = result_.status;
    out.kind = result_.status == qp::Status::optimal ? StepKind::soft : StepKind::failed;
    out.relaxed = result_.relaxed;
  } else {
    out.kind = StepKind::failed;
  }
  if (out.kind == StepKind::failed) {
    out.message = (fell_back ? out.message + ": NLopt: " : std::string("QP ")) + qp::to_string(result_.status);
    out.x.setZero(problem.variables());
    out.active.clear();
    have_warm_ = false;
    return;
  }
  out.x = result_.x;
  out.active = result_.active;
  if (out.kind == StepKind::hard) {
    warm_ = result_.active;
    have_warm_ = true;
  }
}

}  // namespace limbmpc::mpc
