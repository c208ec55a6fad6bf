#include "mpc/paper_mpc.hpp"

namespace limbmpc::mpc {
namespace {

class PaperMpc final : public LimbController {
 public:
  explicit PaperMpc(const ControllerContext& context) : mpc_(context.model, context.mpc) {
    mpc_.record_problems(context.qp_record);
  }

  const std::vector<std::string>& diagnostic_names() const override {
    static const std::vector<std::string> names = {"qp_status", "iterations", "relaxed", "active"};
    return names;
  }

  void step(const ControlInstant&, const MeasuredState& state, const limb::JointVector& dq_des,
            ControlStep& out) override {
    mpc_.step(state, dq_des, step_);
    out.dx_eq = step_.dx_eq;
    out.kind = step_.kind;
    out.reason = step_.message;
    out.q_predicted = step_.q_predicted;
    out.f_predicted = step_.f_predicted;
    out.diagnostics.resize(4);
    out.diagnostics[0] = std::string(qp::to_string(step_.status));
    out.diagnostics[1] = static_cast<long long>(step_.iterations);
    out.diagnostics[2] = static_cast<long long>(step_.relaxed.size());
    out.diagnostics[3] = active_set_text(step_.active, mpc_.last_problem().rows());
    out.solver_iterations = step_.iterations;
  }

 private:
  MpcController mpc_;
  MpcStep step_;
};

}  // namespace

std::string active_set_text(const qp::ActiveSet& active, int rows) {
  std::string s;
  for (const auto& a : active) {
    // Appends, not "r" + std::string: GCC 12 warns falsely (-Wrestrict) on the latter.
    if (!s.empty()) s += ' ';
    s += a.index < rows ? 'r' : 'b';
    s += std::to_string(a.index < rows ? a.index : a.index - rows);
    s += a.upper ? ":u" : ":l";
  }
  return s;
}

std::unique_ptr<LimbController> make_paper_mpc(const ControllerContext& context) {
  return std::make_unique<PaperMpc>(context);
}

}  // namespace limbmpc::mpc
