#include "mpc/kinematic_controller.hpp"

#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "limb/equilibrium.hpp"
#include "limb/limb_model.hpp"

namespace limbmpc::mpc {
namespace {

class KinematicController final : public LimbController {
 public:
  explicit KinematicController(const ControllerContext& context)
      : model_(context.model), step_limit_(context.mpc.rows.step_limit ? context.mpc.limits.step : INFINITY) {}

  const std::vector<std::string>& diagnostic_names() const override {
    static const std::vector<std::string> names = {"scale"};
    return names;
  }

  void step(const ControlInstant&, const MeasuredState& state, const limb::JointVector& dq_des,
            ControlStep& out) override {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    const limb::JointVector target = state.q + dq_des;
    const limb::ContactJacobian jac = model_.contact_jacobian(state.q);
    out.dx_eq = jac * dq_des;
    // The holding force at the target pose; a model that gives none there
    // (not finite: a singular or undefined model) only moves. Nothing here
    // is expected to throw, so nothing is caught: an exception is a bug.
    out.reason.clear();
    const limb::ContactVector hold = limb::normal_holding_force(model_, target);
    if (hold.allFinite()) {
      for (int i = 0; i < model_.contacts(); ++i) {
        const limb::Mat2& k = model_.params().contacts[i].stiffness;
        out.dx_eq.segment<2>(2 * i) += k.partialPivLu().solve(hold.segment<2>(2 * i) - state.force.segment<2>(2 * i));
      }
      out.kind = StepKind::hard;
    } else {
      out.kind = StepKind::soft;
      out.reason = "no holding force at the target pose: the model's holding force there is not finite";
    }
    const double largest = out.dx_eq.lpNorm<Eigen::Infinity>();
    const double scale = largest > step_limit_ ? step_limit_ / largest : 1.0;
    out.dx_eq *= scale;
    // It aims at the target but predicts nothing of its own.
    out.q_predicted.setConstant(state.q.size(), nan);
    out.f_predicted.setConstant(state.force.size(), nan);
    out.diagnostics.resize(1);
    out.diagnostics[0] = scale;
    out.solver_iterations = 0;
  }

 private:
  limb::LimbModel model_;
  double step_limit_;
};

}  // namespace

std::unique_ptr<LimbController> make_kinematic_controller(const ControllerContext& context) {
  return std::make_unique<KinematicController>(context);
}

}  // namespace limbmpc::mpc
