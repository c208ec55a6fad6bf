// horizon_mpc: the paper's MPC looking N control steps ahead (receding
// horizon). At every control instant it plans N moves of the equilibrium
// positions over the same quasistatic model (the condensed QP of
// mpc/horizon_qp.hpp, every stage with Fig. 2's constraints), applies the
// first and plans again at the next instant. The QP goes through the same
// solve-and-fallback chain as paper_mpc (mpc/qp_chain.hpp).
//
// Options (controller: {type: horizon_mpc, horizon_mpc: {...}}):
//   stages        N, the number of control steps planned (1 = paper_mpc)
//   relinearise   false: every stage uses the linearisation at the measured
//                 state; true: a second pass re-linearises each stage at the
//                 pose the first pass predicts for it
//   force_change  weight of ||F_k u_k||^2, the predicted change of force per stage
//   velocity_gain tracking_mpc's damping of the leg's motion relative to its
//                 target (1/s; 0 = none), applied to every stage's target
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "mpc/horizon_qp.hpp"
#include "mpc/limb_controller.hpp"

namespace limbmpc::mpc {

struct HorizonSettings {
  int stages = 5;
  bool relinearise = false;
  double force_change = 0.0;
};

class QpChain;
struct QpAnswer;

// The planning part of horizon_mpc (what the allocation test and the
// benchmark drive): linearise, assemble, solve, return the first move.
class HorizonPlanner {
 public:
  HorizonPlanner(limb::LimbParams model, MpcParams params, HorizonSettings settings);
  ~HorizonPlanner();

  // targets: one absolute joint target per stage. `out.dx_eq` is the first
  // stage's move; q_predicted and f_predicted the one-step prediction.
  void plan(const MeasuredState& state, std::span<const limb::JointVector> targets, MpcStep& out);

  const qp::Problem& last_problem() const { return problem_; }
  const HorizonLayout& last_layout() const { return layout_; }
  const Eigen::VectorXd& last_plan() const;  // all N moves of the answer used
  const limb::LimbModel& model() const { return model_; }
  const HorizonSettings& settings() const { return settings_; }
  int passes() const { return passes_; }  // QP solves the last plan took (2 when re-linearised)
  void record_problems(std::vector<qp::Problem>* sink) { record_ = sink; }
  // Replaces the model (the adaptive controller's estimates); allocates.
  void set_model(const limb::LimbParams& params) { model_ = limb::LimbModel(params); }

 private:
  bool linearise_at(const limb::JointVector& q, const limb::ContactVector& force, HorizonStage& stage) const;
  void solve(const MeasuredState& state, std::span<const limb::JointVector> targets, QpAnswer& answer);

  limb::LimbModel model_;
  MpcParams params_;
  HorizonSettings settings_;
  std::unique_ptr<QpChain> chain_;
  std::unique_ptr<QpAnswer> answer_, first_;
  std::vector<HorizonStage> stages_;
  HorizonWorkspace work_;
  HorizonLayout layout_;
  qp::Problem problem_;
  limb::JointVector pose_;
  int passes_ = 0;
  std::vector<qp::Problem>* record_ = nullptr;
};

std::unique_ptr<LimbController> make_horizon_mpc(const ControllerContext& context);
std::vector<schema::Key> horizon_mpc_options();
HorizonSettings horizon_settings(const ControllerOptions& options);

// The stage targets at `now`: T_0 = q + dq_des, then the waypoints ahead,
// the last repeated (into `targets`, sized N).
void stage_targets(const ControlInstant& now, const limb::JointVector& q, const limb::JointVector& dq_des,
                   std::vector<limb::JointVector>& targets);

}  // namespace limbmpc::mpc
