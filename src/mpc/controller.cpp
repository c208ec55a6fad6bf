#include "mpc/controller.hpp"

#include "mpc/qp_chain.hpp"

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
      chain_(std::make_unique<QpChain>(params)),
      answer_(std::make_unique<QpAnswer>()) {}

MpcController::~MpcController() = default;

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
    chain_->forget();
    return;
  }
  out.condition_number = lin.condition_number;
  const RowLayout layout =
      assemble_fig2_qp(model_, lin, QpInputs{state.q, state.force, dq_des}, params_.weights, params_.limits, problem_,
                       params_.rows);

  if (record_ != nullptr) record_->push_back(problem_);
  QpAnswer& answer = *answer_;
  chain_->solve(problem_, layout.rows(), answer);
  out.kind = answer.kind;
  out.status = answer.status;
  out.iterations = answer.iterations;
  out.message = answer.message;
  out.relaxed = answer.relaxed;
  out.active = answer.active;
  if (out.kind == StepKind::failed) {
    out.q_predicted = state.q;
    out.f_predicted = state.force;
    return;
  }
  out.dx_eq = answer.x;
  out.q_predicted = state.q + lin.dq_dxeq * out.dx_eq;
  out.f_predicted = state.force + lin.df_dxeq * out.dx_eq;
}

}  // namespace limbmpc::mpc
