#include "mpc/horizon_mpc.hpp"

#include "mpc/paper_mpc.hpp"
#include "mpc/qp_chain.hpp"

namespace limbmpc::mpc {

HorizonPlanner::HorizonPlanner(limb::LimbParams model, MpcParams params, HorizonSettings settings)
    : model_(std::move(model)),
      params_(params),
      settings_(settings),
      chain_(std::make_unique<QpChain>(params)),
      answer_(std::make_unique<QpAnswer>()),
      first_(std::make_unique<QpAnswer>()),
      stages_(static_cast<std::size_t>(settings.stages)) {}

HorizonPlanner::~HorizonPlanner() = default;

const Eigen::VectorXd& HorizonPlanner::last_plan() const { return answer_->x; }

bool HorizonPlanner::linearise_at(const limb::JointVector& q, const limb::ContactVector& force,
                                  HorizonStage& stage) const {
  limb::LinearisationOptions options;
  options.include_geometric_stiffness = params_.geometric_stiffness;
  try {
    stage.lin = limb::linearise(model_, q, options, &force);
  } catch (const limb::SingularLinearisation&) {
    return false;
  }
  stage.normals = model_.contact_normals(q);
  stage.tangents = model_.contact_tangents(q);
  return true;
}

void HorizonPlanner::solve(const MeasuredState& state, std::span<const limb::JointVector> targets,
                           QpAnswer& answer) {
  layout_ = assemble_horizon_qp(model_, stages_, state.q, state.force, targets, params_.weights,
                                settings_.force_change, params_.limits, params_.rows, work_, problem_);
  if (record_ != nullptr) record_->push_back(problem_);
  chain_->solve(problem_, layout_.rows(), answer);
  ++passes_;
}

void HorizonPlanner::plan(const MeasuredState& state, std::span<const limb::JointVector> targets, MpcStep& out) {
  const int nd = model_.contact_rows();
  out.dx_eq.setZero(nd);
  out.q_predicted = state.q;
  out.f_predicted = state.force;
  passes_ = 0;
  // Stage 0 is always linearised at the measured state; without
  // re-linearisation every stage is.
  limb::LinearisationOptions options;
  options.include_geometric_stiffness = params_.geometric_stiffness;
  try {
    stages_[0].lin = limb::linearise(model_, state.q, options, &state.force);
  } catch (const limb::SingularLinearisation& e) {
    out.kind = StepKind::failed;
    out.status = qp::Status::failed;
    out.iterations = 0;
    out.condition_number = e.condition_number();
    out.message = e.what();
    out.relaxed.clear();
    out.active.clear();
    chain_->forget();
    return;
  }
  stages_[0].normals = model_.contact_normals(state.q);
  stages_[0].tangents = model_.contact_tangents(state.q);
  for (std::size_t k = 1; k < stages_.size(); ++k) stages_[k] = stages_[0];
  out.condition_number = stages_[0].lin.condition_number;

  QpAnswer& answer = *answer_;
  solve(state, targets, answer);
  int iterations = answer.iterations;
  if (settings_.relinearise && stages_.size() > 1 && answer.kind != StepKind::failed) {
    // Second pass: each later stage linearised where the first plan puts
    // the leg (and its force) before that stage's move.
    *first_ = answer;
    pose_ = state.q;
    limb::ContactVector force = state.force;
    for (std::size_t k = 1; k < stages_.size(); ++k) {
      const auto u = answer.x.segment(static_cast<Eigen::Index>(k - 1) * nd, nd);
      pose_ += stages_[k - 1].lin.dq_dxeq * u;
      force += stages_[k - 1].lin.df_dxeq * u;
      if (!linearise_at(pose_, force, stages_[k])) stages_[k] = stages_[k - 1];
    }
    chain_->warm_start(first_->active);
    solve(state, targets, answer);
    iterations += answer.iterations;
    // A second pass that did worse than the first (soft or failed where the
    // first was hard) does not replace it.
    if (static_cast<int>(answer.kind) > static_cast<int>(first_->kind)) {
      answer = *first_;
      for (std::size_t k = 1; k < stages_.size(); ++k) stages_[k] = stages_[0];
    }
  }
  out.kind = answer.kind;
  out.status = answer.status;
  out.iterations = iterations;
  out.message = answer.message;
  out.relaxed = answer.relaxed;
  out.active = answer.active;
  if (out.kind == StepKind::failed) return;
  out.dx_eq = answer.x.head(nd);
  out.q_predicted = state.q + stages_[0].lin.dq_dxeq * out.dx_eq;
  out.f_predicted = state.force + stages_[0].lin.df_dxeq * out.dx_eq;
}

void stage_targets(const ControlInstant& now, const limb::JointVector& q, const limb::JointVector& dq_des,
                   std::vector<limb::JointVector>& targets) {
  const std::size_t N = targets.size();
  if (N == 0) return;
  targets[0] = q + dq_des;
  for (std::size_t k = 1; k < N; ++k)
    targets[k] = now.ahead.empty() ? targets[0] : now.ahead[std::min(k - 1, now.ahead.size() - 1)];
}

namespace {

class HorizonMpc final : public LimbController {
 public:
  explicit HorizonMpc(const ControllerContext& context)
      : planner_(context.model, context.mpc, horizon_settings(context.options)),
        gain_(context.options.number("velocity_gain")),
        targets_(static_cast<std::size_t>(planner_.settings().stages)) {
    planner_.record_problems(context.qp_record);
  }

  const std::vector<std::string>& diagnostic_names() const override {
    static const std::vector<std::string> names = {"qp_status", "iterations", "relaxed", "active", "passes"};
    return names;
  }

  void step(const ControlInstant& now, const MeasuredState& state, const limb::JointVector& dq_des,
            ControlStep& out) override {
    stage_targets(now, state.q, dq_des, targets_);
    if (gain_ > 0.0) {
      // tracking_mpc's damping of the motion relative to the target, on every stage.
      if (have_previous_) {
        const limb::JointVector motion = (state.q - previous_q_) - (targets_[0] - previous_target_);
        for (auto& t : targets_) t -= (gain_ * now.period) * motion;
      }
      previous_q_ = state.q;
      previous_target_ = state.q + dq_des;
      have_previous_ = true;
    }
    planner_.plan(state, targets_, step_);
    out.dx_eq = step_.dx_eq;
    out.kind = step_.kind;
    out.reason = step_.message;
    out.q_predicted = step_.q_predicted;
    out.f_predicted = step_.f_predicted;
    out.diagnostics.resize(5);
    out.diagnostics[0] = std::string(qp::to_string(step_.status));
    out.diagnostics[1] = static_cast<long long>(step_.iterations);
    out.diagnostics[2] = static_cast<long long>(step_.relaxed.size());
    out.diagnostics[3] = active_set_text(step_.active, planner_.last_problem().rows());
    out.diagnostics[4] = static_cast<long long>(planner_.passes());
    out.solver_iterations = step_.iterations;
  }

 private:
  HorizonPlanner planner_;
  double gain_;
  std::vector<limb::JointVector> targets_;
  limb::JointVector previous_q_, previous_target_;
  bool have_previous_ = false;
  MpcStep step_;
};

}  // namespace

std::vector<schema::Key> horizon_mpc_options() {
  return {
      schema::integer("stages", 5, 1, 20, "N, the control steps planned ahead (1 = the paper's one-step MPC)"),
      schema::boolean("relinearise", false,
                      "re-linearise each later stage at the pose the first plan predicts for it (a second QP)"),
      schema::number("force_change", 0.0, yaml::Range::non_negative(),
                     "weight of the predicted change of force per stage, ||F_k u_k||^2 (1/N^2, as beta)"),
      schema::number("velocity_gain", 0.0, yaml::Range::non_negative(),
                     "1/s: tracking_mpc's damping of the motion relative to the target, on every stage (0 = none)"),
  };
}

HorizonSettings horizon_settings(const ControllerOptions& options) {
  HorizonSettings s;
  s.stages = static_cast<int>(options.integer("stages"));
  s.relinearise = options.boolean("relinearise");
  s.force_change = options.number("force_change");
  return s;
}

std::unique_ptr<LimbController> make_horizon_mpc(const ControllerContext& context) {
  return std::make_unique<HorizonMpc>(context);
}

}  // namespace limbmpc::mpc
