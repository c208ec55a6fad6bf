// docs/controllers.md's worked example, compiled and run by ctest
// (Trial.TheReadmesExampleControllerRunsThroughTheProtocol; the docs'
// block is this file from its first #include on, Docs.TheExampleControllerIsTheCompiledFile).
// In a project it would be src/mpc/follow_contacts.cpp plus one line in
// controller_registry.cpp.
//
// Each paddle's equilibrium follows its contact point's desired motion,
// J dq_des, at most step_limit a step; the holding forces are left as they are.
#include <cmath>
#include <memory>

#include "limb/limb_model.hpp"
#include "mpc/limb_controller.hpp"

namespace limbmpc::mpc {
namespace {

class FollowContacts final : public LimbController {
 public:
  explicit FollowContacts(const ControllerContext& context)
      : model_(context.model), step_limit_(context.options.number("step_limit")) {}

  const std::vector<std::string>& diagnostic_names() const override {
    static const std::vector<std::string> names = {"step_scale"};  // a column of steps.csv
    return names;
  }

  void step(const ControlInstant&, const MeasuredState& state, const limb::JointVector& dq_des,
            ControlStep& out) override {
    out.dx_eq = model_.contact_jacobian(state.q) * dq_des;
    const double largest = out.dx_eq.lpNorm<Eigen::Infinity>();
    const double scale = largest > step_limit_ ? step_limit_ / largest : 1.0;
    out.dx_eq *= scale;
    out.kind = StepKind::hard;
    out.reason.clear();
    out.q_predicted.setConstant(state.q.size(), NAN);  // it predicts nothing
    out.f_predicted.setConstant(state.force.size(), NAN);
    out.diagnostics = {scale};
    out.solver_iterations = 0;  // no solver
  }

 private:
  limb::LimbModel model_;  // the controller's own model (model.* in the config)
  double step_limit_;      // m per step and coordinate
};

}  // namespace

// Its options: name, type, default, range and one line of doc each.
std::vector<schema::Key> follow_contacts_options() {
  return {schema::number("step_limit", 0.005, {0.0, 0.1, true, false}, "m: the most a paddle moves per step and coordinate")};
}

std::unique_ptr<LimbController> make_follow_contacts(const ControllerContext& context) {
  return std::make_unique<FollowContacts>(context);
}

}  // namespace limbmpc::mpc
