#include "mpc/adaptive_mpc.hpp"

#include "mpc/horizon_mpc.hpp"
#include "mpc/model_estimator.hpp"
#include "mpc/paper_mpc.hpp"

namespace limbmpc::mpc {
namespace {

EstimatorSettings estimator_settings(const ControllerOptions& o) {
  EstimatorSettings s;
  s.forgetting = o.number("forgetting");
  s.excitation = o.number("excitation");
  s.prior_sd = o.number("prior_sd");
  s.torque_sd = o.number("torque_sd");
  s.force_sd = o.number("force_sd");
  return s;
}

class AdaptiveMpc final : public LimbController {
 public:
  explicit AdaptiveMpc(const ControllerContext& context)
      : planner_(context.model, context.mpc, horizon_settings(context.options)),
        estimator_(context.model, estimator_settings(context.options)),
        gain_(context.options.number("velocity_gain")),
        targets_(static_cast<std::size_t>(planner_.settings().stages)) {
    planner_.record_problems(context.qp_record);
  }

  const std::vector<std::string>& diagnostic_names() const override {
    static const std::vector<std::string> names = {"qp_status", "iterations", "relaxed",      "active",
                                                   "passes",    "est_mass",   "est_length",   "est_passive",
                                                   "est_stiffness", "excited"};
    return names;
  }

  void step(const ControlInstant& now, const MeasuredState& state, const limb::JointVector& dq_des,
            ControlStep& out) override {
    // Learn from what the last step did, then plan with what was learnt.
    estimator_.observe(state.q, state.force, have_previous_ ? &last_dx_ : nullptr);
    planner_.set_model(estimator_.adapted());
    stage_targets(now, state.q, dq_des, targets_);
    if (gain_ > 0.0 && have_previous_) {
      const limb::JointVector motion = (state.q - previous_q_) - (targets_[0] - previous_target_);
      for (auto& t : targets_) t -= (gain_ * now.period) * motion;
    }
    previous_q_ = state.q;
    previous_target_ = state.q + dq_des;
    planner_.plan(state, targets_, step_);
    last_dx_ = step_.dx_eq;
    have_previous_ = true;
    out.dx_eq = step_.dx_eq;
    out.kind = step_.kind;
    out.reason = step_.message;
    out.q_predicted = step_.q_predicted;
    out.f_predicted = step_.f_predicted;
    const ModelScales s = estimator_.scales();
    out.diagnostics.resize(10);
    out.diagnostics[0] = std::string(qp::to_string(step_.status));
    out.diagnostics[1] = static_cast<long long>(step_.iterations);
    out.diagnostics[2] = static_cast<long long>(step_.relaxed.size());
    out.diagnostics[3] = active_set_text(step_.active, planner_.last_problem().rows());
    out.diagnostics[4] = static_cast<long long>(planner_.passes());
    out.diagnostics[5] = s.mass;
    out.diagnostics[6] = s.length;
    out.diagnostics[7] = s.passive;
    out.diagnostics[8] = s.stiffness;
    out.diagnostics[9] = static_cast<long long>(estimator_.excited_directions());
    out.solver_iterations = step_.iterations;
  }

 private:
  HorizonPlanner planner_;
  ModelEstimator estimator_;
  double gain_;
  std::vector<limb::JointVector> targets_;
  limb::JointVector previous_q_, previous_target_;
  limb::ContactVector last_dx_;
  bool have_previous_ = false;
  MpcStep step_;
};

}  // namespace

std::vector<schema::Key> adaptive_mpc_options() {
  std::vector<schema::Key> keys = horizon_mpc_options();
  for (auto& k : keys)
    if (k.name == "stages") k = schema::integer("stages", 1, 1, 20, "N, the control steps planned ahead (1 = one-step)");
  const EstimatorSettings d;
  keys.push_back(schema::number("forgetting", d.forgetting, yaml::Range{0.5, 1.0},
                                "RLS forgetting factor per excited step (only along excited directions)"));
  keys.push_back(schema::number("excitation", d.excitation, yaml::Range::positive(),
                                "least eigenvalue of a step's information (in 1/scale^2) that counts as excited"));
  keys.push_back(schema::number("prior_sd", d.prior_sd, yaml::Range::positive(),
                                "prior standard deviation of each scale about 1 (the configured model)"));
  keys.push_back(schema::number("torque_sd", d.torque_sd, yaml::Range::positive(),
                                "N m: assumed noise of a static-balance row"));
  keys.push_back(schema::number("force_sd", d.force_sd, yaml::Range::positive(),
                                "N: assumed noise of a force-change row"));
  return keys;
}

std::unique_ptr<LimbController> make_adaptive_mpc(const ControllerContext& context) {
  return std::make_unique<AdaptiveMpc>(context);
}

}  // namespace limbmpc::mpc
