// The one-step MPC (paper Sec. III-D): from a measured state, linearise the
// controller's own leg model, assemble the Fig. 2 QP, solve it and return the
// change of the paddles' equilibrium positions with its predictions.
//
// When the hard QP is infeasible the elastic problem is solved instead (all
// rows soft, the step limits hard) and the step says so; if even that fails
// the step is zero and its status says why. When the active-set solver
// gives no answer (max_iterations, or failed: its final KKT check did not
// hold), NLopt solves the same hard QP; its answer is a soft step whose
// message says so (and an infeasible verdict goes on to the elastic
// problem). Nothing falls back silently.
#pragma once

#include <memory>
#include <string>

#include "limb/linearisation.hpp"
#include "mpc/fig2_qp.hpp"
#include "qp/active_set_solver.hpp"
#include "qp/soft_constraints.hpp"
#include "qp/solver.hpp"

namespace limbmpc::mpc {

struct MpcParams {
  CostWeights weights;
  QpLimits limits;
  QpRows rows;                       // all of Fig. 2's constraint groups, unless an ablation drops one
  qp::Backend backend = qp::Backend::active_set;
  qp::ActiveSetOptions active_set;   // that backend's options (tests cap its iterations)
  bool soft_mode = true;
  bool geometric_stiffness = false;  // exact derivative instead of Eq. 17's constant J
  // Options of one controller (velocity_mpc's velocity_gain) are not here:
  // each controller declares its own (mpc/limb_controller.hpp).
};

// What the controller is given (the paper: current configuration, paddle
// positions, applied forces).
struct MeasuredState {
  limb::JointVector q;
  limb::ContactVector force;  // f_robot per contact, stacked
};

enum class StepKind { hard, soft, failed };
const char* to_string(StepKind kind);

struct MpcStep {
  limb::ContactVector dx_eq;        // change of the equilibrium positions (zero if failed)
  StepKind kind = StepKind::failed;
  qp::Status status = qp::Status::failed;  // of the QP whose answer was used (or the hard one if failed)
  int iterations = 0;
  qp::ActiveSet active;
  std::vector<qp::Relaxation> relaxed;
  limb::JointVector q_predicted;    // q + Q dx
  limb::ContactVector f_predicted;  // f + F dx
  double condition_number = 0.0;
  std::string message;              // why a step was soft (a fallback) or failed; "" otherwise
};

class QpChain;     // mpc/qp_chain.hpp: the solve-and-fallback chain above
struct QpAnswer;

class MpcController {
 public:
  MpcController(limb::LimbParams model, MpcParams params);
  ~MpcController();

  // Solves into `out`, warm-starting from the previous step's active set.
  void step(const MeasuredState& state, const limb::JointVector& dq_des, MpcStep& out);

  const limb::LimbModel& model() const { return model_; }
  const MpcParams& params() const { return params_; }
  // The last QP assembled (for recording and benchmarks).
  const qp::Problem& last_problem() const { return problem_; }
  // When set, every QP assembled is appended here (benchmarks record real
  // trials' QPs this way). Allocates; leave unset in production runs.
  void record_problems(std::vector<qp::Problem>* sink) { record_ = sink; }

 private:
  limb::LimbModel model_;
  MpcParams params_;
  std::unique_ptr<QpChain> chain_;
  std::unique_ptr<QpAnswer> answer_;
  qp::Problem problem_;
  std::vector<qp::Problem>* record_ = nullptr;
};

}  // namespace limbmpc::mpc
