// The controller registry, the ablations' QPs and the kinematic baseline.
#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <stdexcept>

#include "support/paper_leg.hpp"
#include "limb/equilibrium.hpp"
#include "mpc/limb_controller.hpp"

namespace limbmpc::mpc {
namespace {

ControllerContext paper_context() { return ControllerContext{testing::paper_leg(), testing::paper_mpc_params(), nullptr}; }

// A control instant at the paper's 3 Hz.
constexpr ControlInstant kAt3Hz{0.0, 1.0 / 3.0};

MeasuredState holding_state(const limb::LimbModel& model, double thigh, double shank) {
  MeasuredState s;
  s.q.resize(2);
  s.q << thigh, shank;
  s.force = limb::normal_holding_force(model, s.q);
  return s;
}

TEST(Controllers, TheRegistryKnowsTheBuiltInsAndRefusesUnknownNames) {
  for (const char* name : {"paper_mpc", "paper_mpc_no_force_cost", "paper_mpc_no_friction_cone",
                           "paper_mpc_no_normal_band", "paper_mpc_no_step_limit", "kinematic", "velocity_mpc",
                           "tracking_mpc", "horizon_mpc", "adaptive_mpc"}) {
    EXPECT_TRUE(has_controller(name)) << name;
    EXPECT_FALSE(controller_description(name).empty()) << name;
    EXPECT_NE(make_controller(name, paper_context()), nullptr) << name;
  }
  try {
    make_controller("pid", paper_context());
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("known: adaptive_mpc, horizon_mpc, kinematic, paper_mpc"), std::string::npos) << e.what();
  }
}

TEST(Controllers, ThePapersMpcReportsItsQpAndTheAblationsDropTheirRows) {
  std::vector<qp::Problem> recorded;
  const limb::LimbModel model(testing::paper_leg());
  const MeasuredState state = holding_state(model, 0.3, 0.0);
  limb::JointVector dq(2);
  dq << 0.01, 0.01;
  auto rows_of = [&](const char* name) {
    recorded.clear();
    ControllerContext context = paper_context();
    context.qp_record = &recorded;
    ControlStep step;
    make_controller(name, context)->step(kAt3Hz, state, dq, step);
    EXPECT_EQ(recorded.size(), 1u) << name;
    return recorded.empty() ? qp::Problem{} : recorded.front();
  };
  const qp::Problem full = rows_of("paper_mpc");
  EXPECT_EQ(full.rows(), 2 + 4 + 2);  // joints, friction cones (two sides each), normal bands
  EXPECT_EQ(rows_of("paper_mpc_no_friction_cone").rows(), 2 + 2);
  EXPECT_EQ(rows_of("paper_mpc_no_normal_band").rows(), 2 + 4);
  const qp::Problem free_steps = rows_of("paper_mpc_no_step_limit");
  EXPECT_TRUE(std::isinf(free_steps.ub[0]) && std::isinf(free_steps.lb[0]));
  EXPECT_DOUBLE_EQ(full.ub[0], 0.01);
  // Without force costs the Hessian is the tracking term's alone.
  const qp::Problem no_force = rows_of("paper_mpc_no_force_cost");
  EXPECT_LT((no_force.H - full.H).norm(), full.H.norm());
  EXPECT_GT((no_force.H - full.H).norm(), 0.0);

  ControlStep step;
  make_controller("paper_mpc", paper_context())->step(kAt3Hz, state, dq, step);
  const auto* status = std::get_if<std::string>(&step.diagnostics[0]);
  ASSERT_NE(status, nullptr);
  EXPECT_EQ(*status, "optimal");
  EXPECT_NE(step.kind, StepKind::failed);
  EXPECT_TRUE(step.q_predicted.allFinite());
}

TEST(Controllers, TheKinematicBaselineMovesTheContactsAlongJdqWithinTheStepLimit) {
  const limb::LimbModel model(testing::paper_leg());
  const std::unique_ptr<LimbController> c = make_controller("kinematic", paper_context());
  // Holding forces already right and a small desired motion: dx = J dq_des
  // plus the holding offset's change, within 0.01 m.
  const MeasuredState state = holding_state(model, 0.3, 0.0);
  limb::JointVector dq(2);
  dq << 0.002, -0.001;
  ControlStep step;
  c->step(kAt3Hz, state, dq, step);
  EXPECT_EQ(step.kind, StepKind::hard);
  limb::JointVector target = state.q + dq;
  const limb::ContactVector hold = limb::normal_holding_force(model, target);
  limb::ContactVector expected = model.contact_jacobian(state.q) * dq;
  for (int i = 0; i < 2; ++i) expected.segment<2>(2 * i) += (hold - state.force).segment<2>(2 * i) / 1000.0;
  EXPECT_LT((step.dx_eq - expected).norm(), 1e-12);
  EXPECT_FALSE(step.q_predicted.allFinite());  // it predicts nothing
  // A large request is scaled down to the step limit, keeping its direction.
  dq << 0.3, 0.3;
  c->step(kAt3Hz, state, dq, step);
  EXPECT_NEAR(step.dx_eq.lpNorm<Eigen::Infinity>(), 0.01, 1e-15);
  EXPECT_LT(std::get<double>(step.diagnostics[0]), 1.0);
}

// The baseline's only expected trouble is a pose with no holding force
// (a step that only moves, marked soft); any exception is a bug to report,
// not a soft step (it used to catch every std::exception).
TEST(Controllers, TheKinematicBaselineLetsUnexpectedErrorsThrough) {
  struct Throwing final : limb::PassiveMoment {
    limb::JointVector moment(const limb::JointVector&) const override { throw std::logic_error("passive model bug"); }
    limb::JointMatrix jacobian(const limb::JointVector& q) const override {
      return limb::JointMatrix::Zero(q.size(), q.size());
    }
  };
  struct Undefined final : limb::PassiveMoment {
    limb::JointVector moment(const limb::JointVector& q) const override {
      return limb::JointVector::Constant(q.size(), std::numeric_limits<double>::quiet_NaN());
    }
    limb::JointMatrix jacobian(const limb::JointVector& q) const override {
      return limb::JointMatrix::Zero(q.size(), q.size());
    }
  };
  const limb::LimbModel plain(testing::paper_leg());
  const MeasuredState state = holding_state(plain, 0.3, 0.0);
  limb::JointVector dq(2);
  dq << 0.002, -0.001;
  ControlStep step;

  ControllerContext throwing = paper_context();
  throwing.model.passive = std::make_shared<Throwing>();
  EXPECT_THROW(make_controller("kinematic", throwing)->step(kAt3Hz, state, dq, step), std::logic_error);

  ControllerContext undefined = paper_context();
  undefined.model.passive = std::make_shared<Undefined>();
  make_controller("kinematic", undefined)->step(kAt3Hz, state, dq, step);
  EXPECT_EQ(step.kind, StepKind::soft);
  EXPECT_NE(step.reason.find("no holding force at the target pose"), std::string::npos) << step.reason;
  EXPECT_TRUE(step.dx_eq.allFinite()) << step.dx_eq.transpose();
}

// velocity_mpc asks the paper's QP for dq_des - k (q - q_prev); tracking_mpc
// damps only the motion relative to the target, so a leg that follows a
// moving target is not slowed, and in a hold the two are the same.
TEST(Controllers, TrackingMpcDampsOnlyMotionRelativeToItsTarget) {
  const limb::LimbModel model(testing::paper_leg());
  // The default gain, 9 per s, is 3 per step at 3 Hz (as it was).
  const double k = resolve_options("velocity_mpc", {}).number("velocity_gain") * kAt3Hz.period;
  EXPECT_EQ(k, 3.0);
  // The linear cost term of the QP a controller builds at its second step.
  auto second_qp = [&](const char* name, const MeasuredState& s1, const limb::JointVector& dq1,
                       const MeasuredState& s2, const limb::JointVector& dq2) {
    std::vector<qp::Problem> recorded;
    ControllerContext context = paper_context();
    context.qp_record = &recorded;
    const std::unique_ptr<LimbController> c = make_controller(name, context);
    ControlStep step;
    c->step(kAt3Hz, s1, dq1, step);
    c->step(kAt3Hz, s2, dq2, step);
    EXPECT_EQ(recorded.size(), 2u) << name;
    return recorded.back().g;
  };
  auto paper_qp = [&](const MeasuredState& s, const limb::JointVector& dq) {
    std::vector<qp::Problem> recorded;
    ControllerContext context = paper_context();
    context.qp_record = &recorded;
    ControlStep step;
    make_controller("paper_mpc", context)->step(kAt3Hz, s, dq, step);
    return recorded.back().g;
  };
  const MeasuredState s1 = holding_state(model, 0.30, 0.00);
  const MeasuredState s2 = holding_state(model, 0.32, -0.01);
  const limb::JointVector moved = s2.q - s1.q;
  limb::JointVector dq1(2);
  dq1 << 0.01, 0.005;
  // The target moved exactly as the leg did: tracking asks for dq_des as it is.
  const limb::JointVector dq_following = (s1.q + dq1 + moved) - s2.q;
  EXPECT_LT((second_qp("tracking_mpc", s1, dq1, s2, dq_following) - paper_qp(s2, dq_following)).norm(), 1e-12);
  const Eigen::VectorXd damped = paper_qp(s2, dq_following - k * moved);
  EXPECT_LT((second_qp("velocity_mpc", s1, dq1, s2, dq_following) - damped).norm(), 1e-12);
  EXPECT_GT((damped - paper_qp(s2, dq_following)).norm(), 1e-6);  // the damping is not nothing
  // A hold: the target stays put, so both damp the whole motion alike.
  const limb::JointVector dq_hold = (s1.q + dq1) - s2.q;
  const Eigen::VectorXd hold_tracking = second_qp("tracking_mpc", s1, dq1, s2, dq_hold);
  EXPECT_LT((hold_tracking - second_qp("velocity_mpc", s1, dq1, s2, dq_hold)).norm(), 1e-12);
  EXPECT_LT((hold_tracking - paper_qp(s2, dq_hold - k * moved)).norm(), 1e-12);
}

// velocity_gain is per second: at 6 Hz the same gain damps the measured
// motion with half the per-step factor it has at 3 Hz (gain x period).
TEST(Controllers, VelocityMpcsGainIsPerSecondAtAnyRate) {
  const limb::LimbModel model(testing::paper_leg());
  const MeasuredState s1 = holding_state(model, 0.30, 0.00);
  const MeasuredState s2 = holding_state(model, 0.31, -0.005);
  limb::JointVector dq(2);
  dq << 0.01, 0.005;
  auto linear_term = [&](const char* name, double gain, const ControlInstant& first, const ControlInstant& second,
                         const limb::JointVector& dq2) {
    std::vector<qp::Problem> recorded;
    ControllerContext context = paper_context();
    context.qp_record = &recorded;
    if (gain >= 0.0) context.options.set("velocity_gain", gain);
    const std::unique_ptr<LimbController> c = make_controller(name, context);
    ControlStep step;
    if (&second != &first) c->step(first, s1, dq, step);  // else one step only, at the second state
    c->step(second, s2, dq2, step);
    return recorded.back().g;
  };
  constexpr ControlInstant at6Hz_0{0.0, 1.0 / 6.0}, at6Hz_1{1.0 / 6.0, 1.0 / 6.0};
  const limb::JointVector moved = s2.q - s1.q;
  const double gain = 12.0;  // 1/s
  const Eigen::VectorXd velocity = linear_term("velocity_mpc", gain, at6Hz_0, at6Hz_1, dq);
  const Eigen::VectorXd expected = linear_term("paper_mpc", -1.0, at6Hz_1, at6Hz_1, dq - (gain / 6.0) * moved);
  EXPECT_LT((velocity - expected).norm(), 1e-9 * expected.norm());
  // Not what the same number per step would give (12 x moved), nor no damping.
  EXPECT_GT((velocity - linear_term("paper_mpc", -1.0, at6Hz_1, at6Hz_1, dq - gain * moved)).norm(), 1e-6);
  EXPECT_GT((velocity - linear_term("paper_mpc", -1.0, at6Hz_1, at6Hz_1, dq)).norm(), 1e-6);
  // The same gain at 3 Hz is twice the per-step factor.
  constexpr ControlInstant at3Hz_1{1.0 / 3.0, 1.0 / 3.0};
  EXPECT_LT((linear_term("velocity_mpc", gain, kAt3Hz, at3Hz_1, dq) -
             linear_term("paper_mpc", -1.0, at3Hz_1, at3Hz_1, dq - (gain / 3.0) * moved))
                .norm(),
            1e-9 * expected.norm());
}

TEST(Controllers, OptionsAreDeclaredPerControllerAndUnknownOnesRefused) {
  const std::vector<schema::Key> keys = controller_options("velocity_mpc");
  ASSERT_EQ(keys.size(), 1u);
  EXPECT_EQ(keys[0].name, "velocity_gain");
  EXPECT_EQ(keys[0].type, schema::Type::number);
  EXPECT_FALSE(keys[0].doc.empty());
  EXPECT_TRUE(controller_options("paper_mpc").empty());
  EXPECT_DOUBLE_EQ(resolve_options("tracking_mpc", {}).number("velocity_gain"), 9.0);
  ControllerOptions wrong;
  wrong.set("velocity_gain", 1.0);
  try {
    resolve_options("paper_mpc", wrong);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("controller paper_mpc has no option 'velocity_gain'"), std::string::npos);
  }
  ControllerContext context = paper_context();
  context.options = wrong;
  EXPECT_THROW(make_controller("kinematic", context), std::invalid_argument);
  wrong.set("velocity_gain", std::string("fast"));
  EXPECT_THROW(resolve_options("velocity_mpc", wrong), std::invalid_argument);
}

// The solver's iterations are a typed field of the step (the metrics sum
// it), the same count as paper_mpc's "iterations" column of steps.csv.
TEST(Controllers, StepsReportTheirSolverIterationsInATypedField) {
  const limb::LimbModel model(testing::paper_leg());
  const MeasuredState state = holding_state(model, 0.3, 0.0);
  limb::JointVector dq(2);
  dq << 0.05, 0.05;  // far enough that the step limit binds: the active set works
  ControlStep step;
  step.solver_iterations = -1;
  make_controller("paper_mpc", paper_context())->step(kAt3Hz, state, dq, step);
  EXPECT_GT(step.solver_iterations, 0);
  EXPECT_EQ(step.solver_iterations, std::get<long long>(step.diagnostics[1]));
  step.solver_iterations = -1;
  make_controller("kinematic", paper_context())->step(kAt3Hz, state, dq, step);
  EXPECT_EQ(step.solver_iterations, 0);
}

}  // namespace
}  // namespace limbmpc::mpc
