#include "mpc/velocity_mpc.hpp"

#include "mpc/paper_mpc.hpp"

namespace limbmpc::mpc {
namespace {

// The paper's MPC, inside, asked for an aim that anticipates the motion.
class VelocityMpc final : public LimbController {
 public:
  VelocityMpc(const ControllerContext& context, bool relative)
      : mpc_(make_paper_mpc(context)), gain_(context.options.number("velocity_gain")), relative_(relative) {}

  const std::vector<std::string>& diagnostic_names() const override { return mpc_->diagnostic_names(); }

  void step(const ControlInstant& now, const MeasuredState& state, const limb::JointVector& dq_des,
            ControlStep& out) override {
    // The motion to anticipate: the leg's since the last step or, relative,
    // its motion away from the target (the target itself moving along the
    // waypoints is motion the leg should make, not damp).
    const limb::JointVector target = state.q + dq_des;
    limb::JointVector aim = dq_des;
    if (have_previous_) {
      limb::JointVector motion = state.q - previous_q_;
      if (relative_) motion -= target - previous_target_;
      // A gain per s times the period: the same damping at any rate.
      aim -= (gain_ * now.period) * motion;
    }
    previous_q_ = state.q;
    previous_target_ = target;
    have_previous_ = true;
    mpc_->step(now, state, aim, out);
  }

 private:
  std::unique_ptr<LimbController> mpc_;
  double gain_;  // 1/s
  bool relative_;
  limb::JointVector previous_q_, previous_target_;
  bool have_previous_ = false;
};

}  // namespace

std::vector<schema::Key> velocity_mpc_options() {
  return {schema::number("velocity_gain", 9.0, yaml::Range::non_negative(),
                         "1/s: the aim is dq_des - velocity_gain T (q - q_previous), T the control period "
                         "(9 = the former 3 per step at 3 Hz)")};
}

std::unique_ptr<LimbController> make_velocity_mpc(const ControllerContext& context) {
  return std::make_unique<VelocityMpc>(context, false);
}

std::unique_ptr<LimbController> make_tracking_mpc(const ControllerContext& context) {
  return std::make_unique<VelocityMpc>(context, true);
}

}  // namespace limbmpc::mpc
