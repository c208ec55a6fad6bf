#include "mpc/controller.hpp"

#include "qp/active_set_solver.hpp"

namespace limbmpc::mpc {

const char* to_string(StepKind kind) {
  switch (kind) {
    case StepKind::hard: return "hard";
    case StepKind::soft: return "soft";
    case StepKind::failed: return "failed";
  }
  return "unknown";
}

MpcController::MpcController(limb::LimbParams model, MpcParams params)
    : model_(std::move(model)),
      params_(params),
      solver_(params.backend == qp::Backend::active_set ? std::make_unique<qp::ActiveSetSolver>(params.active_set)
                                                        : qp::make_solver(params.backend)),
      fallback_(params.backend == qp::Backend::active_set ? qp::make_solver(qp::Backend::nlopt) : nullptr),
      elastic_(*solver_) {}

void MpcController::step(const MeasuredState& state, const limb::JointVector& dq_des, MpcStep& out) {
  const int nd = model_.contact_rows();
  out.dx_eq.setZero(nd);
  out.relaxed.clear();
  out.message.clear();
  out.iterations = 0;
  limb::Linearisation lin;
  try {
    limb::LinearisationOptions options;
    options.include_geometric_stiffness = params_.geometric_stiffness;
    lin = limb::linearise(model_, state.q, options, &state.force);
  } catch (const limb::SingularLinearisation& e) {
    out.kind = StepKind::failed;
    out.status = qp::Status::failed;
    out.condition_number = e.condition_number();
    out.message = e.what();
    out.q_predicted = state.q;
    out.f_predicted = state.force;
    have_warm_ = false;
    return;
  }
  out.condition_number = lin.condition_number;
  const RowLayout layout =
      assemble_fig2_qp(model_, lin, QpInputs{state.q, state.force, dq_des}, params_.weights, params_.limits, problem_,
                       params_.rows);

  if (record_ != nullptr) record_->push_back(problem_);
  solver_->solve(problem_, result_, have_warm_ ? &warm_ : nullptr);
  out.iterations = result_.iterations;
  bool fell_back = false;
  if ((result_.status == qp::Status::max_iterations || result_.status == qp::Status::failed) && fallback_) {
    // No answer from the active set (never an answer to use as it is): the
    // same hard QP through NLopt.
    out.message = std::string("active-set QP ") + qp::to_string(result_.status) +
                  (result_.message.empty() ? "" : " (" + result_.message + ")") + "; solved by NLopt instead";
    fallback_->solve(problem_, result_, nullptr);
    out.iterations += result_.iterations;
    fell_back = true;
  }
  out.status = result_.status;
  if (result_.status == qp::Status::optimal) {
    out.kind = fell_back ? StepKind::soft : StepKind::hard;
  } else if (params_.soft_mode && result_.status == qp::Status::infeasible) {
    // Rows soft (joint limits, friction, normal band); step limits stay hard.
    soft_.soft.resize(layout.rows());
    for (int r = 0; r < layout.rows(); ++r) soft_.soft[r] = r;
    elastic_.solve(problem_, soft_, result_);
    out.iterations += result_.iterations;
    out.status = result_.status;
    out.kind = result_.status == qp::Status::optimal ? StepKind::soft : StepKind::failed;
    out.relaxed = result_.relaxed;
  } else {
    out.kind = StepKind::failed;
  }
  if (out.kind == StepKind::failed) {
    out.message = (fell_back ? out.message + ": NLopt: " : std::string("QP ")) + qp::to_string(result_.status);
    out.q_predicted = state.q;
    out.f_predicted = state.force;
    out.active.clear();
    have_warm_ = false;
    return;
  }
  out.dx_eq = result_.x;
  out.active = result_.active;
  out.q_predicted = state.q + lin.dq_dxeq * out.dx_eq;
  out.f_predicted = state.force + lin.df_dxeq * out.dx_eq;
  if (out.kind == StepKind::hard) {
    warm_ = result_.active;
    have_warm_ = true;
  }
}

}  // namespace limbmpc::mpc
