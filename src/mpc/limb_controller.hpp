// The controller interface a trial runs through. The paper's MPC is one
// implementation; its ablations and baselines are others. As with
// mujoco_mpc's planners, the protocol never knows which one runs: at each
// control instant it hands over the measured state and the desired joint
// motion, and gets back the change of the paddles' equilibrium positions and
// a small step record.
//
// Adding a controller: one file that implements LimbController and a
// factory, plus one line in controller_registry.cpp (or, at run time,
// register_controller) that names it, says what it is and declares its
// options. docs/controllers.md has a worked example.
//
// A controller's options are its own: each is declared once (name, type,
// default, range, one line of doc: a schema::Key), read from the config's
// section named after the controller (controller: {type: velocity_mpc,
// velocity_mpc: {velocity_gain: 9}}), validated like every key, and only the
// options of the controllers a trial uses enter its config hash.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "common/schema.hpp"
#include "limb/limb_params.hpp"
#include "mpc/controller.hpp"

namespace limbmpc::mpc {

// A diagnostic value for steps.csv: a number, a count or a short text.
using Diagnostic = std::variant<double, long long, std::string>;

// One control step, as the trial records it.
struct ControlStep {
  limb::ContactVector dx_eq;          // change of the equilibrium positions, x and z per paddle
  StepKind kind = StepKind::failed;   // hard: as designed; soft: a degraded step; failed: no step
  std::string reason;                 // why a step was soft or failed ("" otherwise)
  limb::JointVector q_predicted;      // the controller's prediction for the next instant
  limb::ContactVector f_predicted;    // (NaN where it makes none)
  std::vector<Diagnostic> diagnostics;  // one per LimbController::diagnostic_names(), in order
  long long solver_iterations = 0;    // iterations of the solver(s) this step ran (0 without one); metrics sum them
};

// When a control step happens: the time of its measurement and the control
// period (the time until the next step), both in s of simulated time, so that
// a controller's gains can be rates (per s) rather than per step.
// `ahead` are the waypoints after the active one (the target dq_des points
// at), in order: what a controller that plans over a horizon aims at next
// (empty in a hold, at the last waypoint, or when the caller gives none).
struct ControlInstant {
  double time = 0.0;    // s since the trial proper started (negative while settling)
  double period = 0.0;  // s, 1 / controller.rate_hz
  std::span<const limb::JointVector> ahead = {};
};

// The values of one controller's options (every declared option, defaults
// filled in), read with options.number("velocity_gain") and the like.
using ControllerOptions = schema::Values;

// What a controller is built from.
struct ControllerContext {
  limb::LimbParams model;            // the controller's own model of the limb
  MpcParams mpc;                     // the Fig. 2 QP's weights, limits and solver, shared: each uses what applies
  std::vector<qp::Problem>* qp_record = nullptr;  // where QP-based controllers append their QPs (benchmarks)
  ControllerOptions options = {};    // this controller's own options; make_controller fills in the defaults
};

class LimbController {
 public:
  virtual ~LimbController() = default;
  // Column names of the diagnostics this controller reports in steps.csv.
  virtual const std::vector<std::string>& diagnostic_names() const = 0;
  // One control step at `now` from the measured state toward dq_des (the
  // active waypoint minus the measured angles). Fills `out` entirely.
  virtual void step(const ControlInstant& now, const MeasuredState& state, const limb::JointVector& dq_des,
                    ControlStep& out) = 0;
};

using ControllerFactory = std::function<std::unique_ptr<LimbController>(const ControllerContext&)>;

// The registry. Built-in controllers are listed in controller_registry.cpp;
// register_controller adds (or replaces) one at run time, with its options.
void register_controller(const std::string& name, const std::string& description, ControllerFactory factory,
                         std::vector<schema::Key> options = {});
bool has_controller(const std::string& name);
std::vector<std::string> controller_names();           // sorted
std::string controller_description(const std::string& name);
// The options a controller declares (none for an unknown name).
std::vector<schema::Key> controller_options(const std::string& name);
// Every declared option at its default, overlaid with those `given` holds.
// Throws std::invalid_argument for a name `given` holds that the controller
// does not declare, or of the wrong type.
ControllerOptions resolve_options(const std::string& name, const ControllerOptions& given);
// Throws std::invalid_argument naming the known controllers for an unknown
// name; context.options go through resolve_options.
std::unique_ptr<LimbController> make_controller(const std::string& name, const ControllerContext& context);

}  // namespace limbmpc::mpc
