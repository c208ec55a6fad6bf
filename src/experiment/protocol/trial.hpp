// One lift-hold-lower trial (paper Sec. IV-B, IV-D and the authors' main loop):
// place the paddles and settle the leg at the start pose, follow waypoints
// to the goal, hold it, lower back, hold again; the MPC runs at
// controller.rate_hz of simulated time, MuJoCo at the scene's timestep.
#pragma once

#include <cmath>
#include <array>
#include <string>
#include <vector>

#include "experiment/config/config.hpp"
#include "sim/world.hpp"
#include "mpc/limb_controller.hpp"
#include "sim/scene.hpp"

namespace limbmpc::experiment {

enum class Phase { settle, lift, hold_goal, lower, hold_start };
const char* to_string(Phase phase);

// One control step, as recorded in steps.csv.
struct StepRecord {
  double time = 0.0;          // s since the trial started (after settling)
  Phase phase = Phase::lift;
  int waypoint = 0;
  limb::JointVector q, q_des; // measured angles and the active waypoint, one per link
  limb::ContactVector x_eq;   // equilibrium positions after this step (world x-z)
  limb::ContactVector paddle; // paddle centres
  limb::ContactVector force;  // measured force on the leg per paddle
  limb::ContactScalars normal_force, tangential_force;  // -n'f and c'f per paddle (model normals)
  limb::JointVector q_predicted;  // the controller's predictions (NaN if it makes none)
  limb::ContactVector f_predicted;
  mpc::StepKind kind = mpc::StepKind::hard;
  std::vector<mpc::Diagnostic> diagnostics;  // the controller's, named in TrialResult
  long long solver_iterations = 0;           // the controller's typed count (mpc::ControlStep), summed by the metrics
  limb::JointVector sensed_q; // with a sensing stage: what the controller was given
  limb::ContactVector sensed_force;
  limb::ContactScalars slip;          // m, paddle centre along the link since the start
  limb::ContactScalars contact_shift; // m, contact point along the link since the start
  bool platform = false;
  double solve_seconds = 0.0; // wall clock: written to timing.csv only
};

struct TrialMetrics {
  bool success = false;
  std::string failure;          // empty on success
  double allowed_time = 0.0;    // T = max|goal - start| / speed
  bool reached_goal = false, returned = false;
  double time_to_goal = -1.0, time_to_start = -1.0;  // s from the start of each movement
  // The holds that end each movement (hold_time within q_thresh_goal, the
  // authors' rule): not a success criterion (Sec. IV-E), an outcome of its
  // own. A hold that does not complete within its cap ends, and the trial
  // goes on. Deviation: the largest |q - target| (inf-norm) during the hold.
  bool held_goal = false, held_start = false;
  double hold_goal_deviation = NAN, hold_start_deviation = NAN;  // rad
  // The same on the angles the hold was decided on (the sensing stage's
  // estimate; the true angles without a sensing stage).
  double hold_goal_sensed_deviation = NAN, hold_start_sensed_deviation = NAN;  // rad
  // Whether the leg can reach the goal at all: its pose clear of the
  // platform and a path to it (experiment/protocol/path_planner.hpp), checked before
  // the trial with the world's leg shapes. Unreachable goals count apart.
  bool reachable = true;
  std::string unreachable_reason;
  double goal_clearance = NAN;   // m, leg to platform at the goal pose
  double path_clearance = NAN;   // m, smallest along the path the trial follows
  bool planned_path = false;     // the path followed was planned (not the straight line)
  double mean_slip_cm = 0.0;    // mean over paddles of each paddle's largest slip
  double max_slip_cm = 0.0;
  double max_contact_shift_cm = 0.0;  // largest centre-of-pressure shift (not used for success)
  limb::JointVector r2[2];      // [lift, lower], one R^2 per link
  double mean_r2 = 0.0;
  // Over every physics step of the trial proper (experiment/protocol/step_monitor.hpp),
  // as are the slips and contact shifts above.
  double max_force = 0.0;       // N, largest |force| of any paddle
  bool platform_contact = false;
  double max_trunk_displacement = 0.0;  // m
  int mpc_steps = 0, soft_steps = 0, failed_steps = 0;
  long qp_iterations = 0;       // sum of the steps' solver_iterations (mpc::ControlStep)
  // One-step prediction of the linear model: RMS of (measured - predicted)
  // at the next MPC step, and RMS of the measured change itself for scale.
  // Only pairs one controller period apart count (not across a phase change,
  // where an instant passes unrecorded), and none from a failed step.
  double prediction_rms_q = 0.0, change_rms_q = 0.0;   // rad
  double prediction_rms_f = 0.0, change_rms_f = 0.0;   // N
  double settle_error = 0.0;    // rad, after settling, before the trial
  double simulated_time = 0.0;  // s
};

// Wall-clock figures of one trial (machine-dependent: kept out of the
// metrics, written to wall_time.json and the run's timing.csv).
struct TrialTiming {
  double physics_seconds = 0.0;  // inside MuJoCo's step (sim::World::physics_seconds)
  long physics_steps = 0;
};

// The per-paddle peaks of every physics step of the trial proper, from the
// trial's step monitor (experiment/protocol/step_monitor.hpp). Not monitored (a
// trial that ended before it started, synthetic records in tests): the
// metrics fall back on the recorded control steps.
struct PhysicsPeaks {
  bool monitored = false;
  long steps = 0;                           // physics steps watched
  limb::ContactScalars max_force;           // N, largest |f| per paddle
  limb::ContactScalars max_slip;            // m per paddle
  limb::ContactScalars max_contact_shift;   // m per paddle
};

// One physics step of trace.csv (output.trace_hz): the true state, and
// what the controller was given when a sensing stage runs.
struct TraceRow {
  double time = 0.0;  // s since the trial started; the reading's instant
  Phase phase = Phase::lift;
  limb::JointVector q;
  limb::ContactVector force;      // x, z per paddle, N on the limb
  limb::ContactScalars slip;      // m
  limb::ContactScalars contacts;  // MuJoCo contacts per paddle
  bool platform = false;
  double trunk_displacement = 0.0;  // m
  limb::JointVector sensed_q;       // empty without a sensing stage
};

struct TrialResult {
  std::vector<std::string> link_names = {"thigh", "shank"};     // the limb's (columns, keys)
  std::vector<std::string> paddle_names = {"thigh", "shank"};   // per paddle (sim::LimbDescription::paddle_label)
  std::vector<std::string> diagnostic_names;  // the controller's steps.csv columns
  bool sensed = false;                         // a sensing stage ran: steps.csv has its columns
  std::vector<StepRecord> steps;
  PhysicsPeaks physics;
  std::vector<TraceRow> trace;  // empty unless output.trace_hz > 0
  TrialMetrics metrics;
  TrialTiming timing;
};

// Watches a trial as it runs (a video, a live view): called after every
// physics step with the world as it now is, read-only; `time` is the
// world's simulated time and `trial_start` the time the trial proper began
// (after settling; until then, -1). It must not change what it watches.
class TrialObserver {
 public:
  virtual ~TrialObserver() = default;
  virtual void on_step(const sim::World& world, Phase phase, double trial_start) = 0;
  // At every control instant of the trial proper, before the controller is
  // asked: the reading the instant's checks and records use (LimbEnv's
  // observations and rewards).
  virtual void on_control(const sim::Measurement& reading, Phase phase) {
    (void)reading;
    (void)phase;
  }
};

// Optional ways in: `qp_record` receives every QP the trial's MPC assembled,
// in order (benchmarks); `observer` sees every physics step.
// `controller` replaces the config's controller in the trial proper (the
// settle still uses controller.settle): LimbEnv's agent steps through it.
// `lift_only` ends the trial when the lift reaches the goal (LimbEnv's
// episodes).
struct TrialHooks {
  std::vector<qp::Problem>* qp_record = nullptr;
  TrialObserver* observer = nullptr;
  mpc::LimbController* controller = nullptr;
  bool lift_only = false;
};

// Runs a trial. Never throws for a trial that fails: that is a result with a
// reason (a controller whose step throws, a Python one that raises, makes a
// failed trial naming the controller, the step and the error). Throws only for a config that cannot describe a trial (and
// sim::MujocoError when MuJoCo itself fails).
TrialResult run_trial(const sim::Scene& scene, const Config& config, const TrialHooks& hooks = {});

}  // namespace limbmpc::experiment
