#include "experiment/protocol/trial.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/number_format.hpp"
#include "experiment/protocol/metrics.hpp"
#include "experiment/protocol/path_planner.hpp"
#include "experiment/protocol/placement.hpp"
#include "experiment/protocol/step_monitor.hpp"
#include "experiment/protocol/world_setup.hpp"
#include "limb/equilibrium.hpp"
#include "limb/limb_model.hpp"
#include "mpc/paper_mpc.hpp"
#include "mpc/trajectory.hpp"
#include "sim/world.hpp"

namespace limbmpc::experiment {

const char* to_string(Phase phase) {
  switch (phase) {
    case Phase::settle: return "settle";
    case Phase::lift: return "lift";
    case Phase::hold_goal: return "hold_goal";
    case Phase::lower: return "lower";
    case Phase::hold_start: return "hold_start";
  }
  return "unknown";
}

namespace {

limb::JointVector joints(const std::vector<double>& v) { return limb::joint_vector(v); }

bool finite(const sim::Measurement& r) {
  if (!r.q.allFinite()) return false;
  for (const auto& p : r.paddles)
    if (!p.force.allFinite() || !p.position.allFinite()) return false;
  return true;
}

std::string two_decimals(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", v);
  return text;
}

// The trial protocol around one controller (whichever the config names).
class TrialRunner {
 public:
  TrialRunner(const sim::Scene& scene, const Config& config, const TrialHooks& hooks)
      : config_(config),
        world_(scene, world_config(config)),
        period_(1.0 / config.controller.rate_hz),
        hooks_(hooks),
        sensing_(config.sensing, config.scene.timestep),
        sensed_on_(config.sensing.active()),
        model_(controller_limb(config)),
        limb_(*world_.scene().ids().limb),
        monitor_(limb_.paddle_count(), config.metrics.lost_contact_time) {
    if (config.output.trace_hz > 0.0)
      trace_every_ = std::max(1L, std::lround(1.0 / (config.output.trace_hz * world_.model()->opt.timestep)));
  }

  TrialResult run() {
    TrialResult out;
    // Named first: a trial that ends before it moves still speaks of its limb.
    out.link_names = limb_.link_names();
    out.paddle_names = paddle_names(config_);
    TrialMetrics& m = out.metrics;
    const limb::JointVector start = joints(config_.protocol.start), goal = joints(config_.protocol.goal);
    m.allowed_time = allowed_time(config_.protocol);

    // Can the leg get there at all? The goal's clearance, and the path.
    {
      sim::ClearanceProbe probe(world_.scene());
      PathRequest request;
      request.start = start;
      request.goal = goal;
      request.joint_limits = config_.controller.mpc.limits.joint;
      request.margin = config_.protocol.clearance_margin;
      const PathPlan plan = plan_path(clearance_of(probe), request);
      m.reachable = plan.reachable;
      m.unreachable_reason = plan.reason;
      m.goal_clearance = plan.goal_clearance;
      const bool planned = config_.protocol.path == "planned" && plan.reachable && !plan.straight_clear;
      m.planned_path = planned;
      m.path_clearance = planned ? plan.planned_clearance : plan.straight_clearance;
      corners_ = planned ? plan.corners : std::vector<limb::JointVector>{start, goal};
      if (!m.reachable && config_.protocol.skip_unreachable) {
        m.failure = "unreachable: " + plan.reason;
        return finish(out);
      }
    }

    world_.set_limb_pose(start);
    const Placement placement = place_paddles(world_, config_.controller.mpc.limits.f_break);
    // Can paddles that only push hold the limb still at the goal? The static
    // balance of the limb MuJoCo simulates (as the placement reads it) says
    // which normal force each must press with; a negative one is a pull (a
    // forearm leaning past vertical over a paddle below it). No leg goal of
    // the paper's range needs one (the least is 14.8 N).
    if (m.reachable) {
      const limb::LimbModel true_model(placement.true_leg);
      const limb::ContactVector f = limb::normal_holding_force(true_model, goal);
      const limb::ContactVector n = true_model.contact_normals(goal);
      for (int i = 0; i < static_cast<int>(placement.true_leg.contacts.size()) && m.reachable; ++i) {
        const double press = -f.segment<2>(2 * i).dot(n.segment<2>(2 * i));
        if (press >= 0.0) continue;
        m.reachable = false;
        m.unreachable_reason = "holding the " + limb_.noun + " at the goal needs the " + out.paddle_names[i] +
                               " paddle to pull (normal force " + two_decimals(press) + " N); paddles only push";
      }
      if (!m.reachable && config_.protocol.skip_unreachable) {
        m.failure = "unreachable: " + m.unreachable_reason;
        return finish(out);
      }
    }
    // A whole number of steps: summing the timestep in floating point ran
    // one step too many (2001 for 2.0 s).
    const long settle_steps = std::lround(config_.protocol.settle_time / world_.model()->opt.timestep);
    for (long k = 0; k < settle_steps; ++k) step();
    if (world_.faulted()) {
      m.failure = "while settling: " + world_.fault();
      return finish(out);
    }
    world_.measure(reading_);
    m.settle_error = (reading_.q - start).lpNorm<Eigen::Infinity>();
    // From here every physics step is watched (a settling movement can lose contact too).
    monitoring_ = true;
    if (m.settle_error > config_.protocol.trajectory.q_thresh_goal) {
      // The authors moved the leg to the start pose with the controller and
      // the true leg's parameters; so do we, from where it settled.
      const std::unique_ptr<mpc::LimbController> settler = mpc::make_controller(
          config_.controller.settle, mpc::ControllerContext{placement.true_leg, config_.controller.mpc, nullptr,
                                                            config_.controller.options_of(config_.controller.settle)});
      if (!movement(*settler, Phase::settle,
                    mpc::straight_waypoints(reading_.q, start, config_.protocol.trajectory.q_step), 30.0, out,
                    /*record=*/false)) {
        m.failure = "could not settle at the start pose: " + m.failure;
        return finish(out);
      }
    }
    world_.reset_reference();
    time_zero_ = world_.time();
    started_ = true;
    trace_origin_ = world_.steps_taken();
    next_mpc_ = time_zero_;
    // The trial proper starts afresh: nothing the settling did counts.
    streak_ = 0;
    monitor_.reset();
    if (trace_every_ > 0) {
      // Room for the longest trial the caps allow, so that tracing does not allocate as it runs.
      const double longest = 2.0 * config_.protocol.cap_factor * (std::max(m.allowed_time, period_) +
                                                                  std::max(config_.protocol.hold_time, period_));
      out.trace.reserve(static_cast<std::size_t>(longest / world_.model()->opt.timestep / trace_every_) + 16);
    }
    trace_ = trace_every_ > 0 ? &out.trace : nullptr;

    // The controller under test sees the sensing stage's output, the metrics
    // the true state; the stage starts here, its delay line full of now.
    if (sensed_on_) sensing_.reset(reading_);
    out.sensed = sensed_on_;
    std::unique_ptr<mpc::LimbController> made;
    if (hooks_.controller == nullptr)
      made = mpc::make_controller(config_.controller.type,
                                  mpc::ControllerContext{model_.params(), config_.controller.mpc, hooks_.qp_record,
                                                         config_.controller.options_of(config_.controller.type)});
    mpc::LimbController& controller = hooks_.controller != nullptr ? *hooks_.controller : *made;
    controller_name_ = hooks_.controller != nullptr ? "agent" : config_.controller.type;
    out.diagnostic_names = controller.diagnostic_names();
    const double move_cap = config_.protocol.cap_factor * std::max(m.allowed_time, period_);
    const double hold_cap = config_.protocol.cap_factor * std::max(config_.protocol.hold_time, period_);
    double phase_start = elapsed();
    if (!movement(controller, Phase::lift, mpc::polyline_waypoints(corners_, config_.protocol.trajectory.q_step),
                  move_cap, out, true))
      return finish(out);
    m.reached_goal = true;
    m.time_to_goal = on_grid(elapsed() - phase_start);
    if (hooks_.lift_only) return finish(out);
    if (!hold(controller, Phase::hold_goal, goal, hold_cap, out, m.held_goal, m.hold_goal_deviation))
      return finish(out);
    phase_start = elapsed();
    const std::vector<limb::JointVector> back(corners_.rbegin(), corners_.rend());
    if (!movement(controller, Phase::lower, mpc::polyline_waypoints(back, config_.protocol.trajectory.q_step),
                  move_cap, out, true))
      return finish(out);
    m.returned = true;
    m.time_to_start = on_grid(elapsed() - phase_start);
    hold(controller, Phase::hold_start, start, hold_cap, out, m.held_start, m.hold_start_deviation);
    return finish(out);
  }

 private:
  // Trial time on the physics step grid (whole steps since the trial began),
  // so that recorded times read 0.334, not 0.33399999999996.
  double on_grid(double t) const {
    const double dt = world_.model()->opt.timestep;
    const double per_second = std::round(1.0 / dt);
    // Steps / (steps per second) rounds to the nearest double of the decimal
    // time (28.333), where steps * dt does not (28.333000000000002).
    if (std::abs(per_second * dt - 1.0) < 1e-12) return std::round(t / dt) / per_second;
    return std::round(t / dt) * dt;
  }
  double elapsed() const { return on_grid(world_.time() - time_zero_); }

  // One physics step, shown to the observer. In the trial proper with a
  // sensing stage, every step's reading goes through it.
  void step(sim::Measurement* reading = nullptr) {
    const bool sense = sensed_on_ && started_;
    if ((sense || monitoring_) && reading == nullptr) reading = &scratch_;
    world_.step(reading);
    if (sense) sensing_.push(*reading);
    if (monitoring_) {
      monitor_.update(*reading, world_.time());
      if (trace_ != nullptr && started_ && (world_.steps_taken() - trace_origin_ - 1) % trace_every_ == 0) trace(*reading);
    }
    if (hooks_.observer != nullptr) hooks_.observer->on_step(world_, phase_, started_ ? time_zero_ : -1.0);
  }
  // The reading is taken at the start of the last step.
  double reading_time() const { return on_grid(world_.time() - world_.model()->opt.timestep - time_zero_); }

  // One trace.csv row: the true reading of the step just taken.
  void trace(const sim::Measurement& r) {
    TraceRow row;
    row.time = reading_time();
    row.phase = phase_;
    row.q = r.q;
    const int n = n_paddles();
    row.force.resize(2 * n);
    row.slip.resize(n);
    row.contacts.resize(n);
    for (int i = 0; i < n; ++i) {
      row.force.segment<2>(2 * i) = r.paddles[i].force;
      row.slip[i] = r.paddles[i].slip;
      row.contacts[i] = r.paddles[i].contacts;
    }
    row.platform = r.leg_touches_platform;
    row.trunk_displacement = r.trunk_displacement;
    if (sensed_on_) row.sensed_q = sensing_.output().q;
    trace_->push_back(row);
  }

  // Steps physics up to the next MPC instant and reads the state there.
  // Returns false (with a failure) if the simulation became unstable or a
  // paddle was without contact for too long (judged every physics step).
  bool advance(TrialResult& out) {
    const double dt = world_.model()->opt.timestep;
    while (world_.time() + 0.5 * dt < next_mpc_) {
      step();
      if (monitor_.lost_contact() >= 0 && !world_.faulted()) return lost_contact(out);
    }
    step(&reading_);
    next_mpc_ += period_;
    if (world_.faulted()) {
      out.metrics.failure = world_.fault();
      return false;
    }
    if (!finite(reading_)) {
      out.metrics.failure = "simulation unstable (a non-finite reading)";
      return false;
    }
    if (monitor_.lost_contact() >= 0) return lost_contact(out);
    if (started_ && hooks_.observer != nullptr) hooks_.observer->on_control(reading_, phase_);
    return true;
  }
  bool lost_contact(TrialResult& out) {
    out.metrics.failure = "lost contact (" + out.paddle_names[monitor_.lost_contact()] + " paddle)";
    return false;
  }

  // One control step toward `target`; records it. Returns false on a failure.
  bool control(mpc::LimbController& controller, Phase phase, int waypoint, const limb::JointVector& target,
               TrialResult& out, bool record) {
    // What the controller is given: the sensing stage's output in the trial
    // proper, if there is one; the true reading otherwise.
    const bool sensed = sensed_on_ && record;
    state_.q = sensed ? sensing_.estimate().q : reading_.q;
    if (sensed) {
      state_.force = sensing_.estimate().force;
    } else {
      state_.force.resize(2 * n_paddles());
      for (int i = 0; i < n_paddles(); ++i) state_.force.segment<2>(2 * i) = reading_.paddles[i].force;
    }
    const auto t0 = std::chrono::steady_clock::now();
    try {
      controller.step(mpc::ControlInstant{reading_time(), period_, ahead_}, state_, target - state_.q, step_);
      check_step_sizes();
    } catch (const std::exception& e) {
      // A controller that throws (a Python one that raises) fails the trial,
      // which says which controller, at which step, and why.
      const std::string name = record ? controller_name_ : config_.controller.settle;
      out.metrics.failure = "controller " + name + " failed at step " +
                            std::to_string(record ? out.metrics.mpc_steps + 1 : 0) + " (t = " +
                            format_number(reading_time()) + " s, " + to_string(phase) + "): " + e.what();
      return false;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // The Kalman filter's process input: the motion the controller's model
    // predicts for this period (none from a controller without predictions).
    if (sensed) sensing_.set_commanded_rate((step_.q_predicted - state_.q) / period_);
    for (int i = 0; i < n_paddles(); ++i)
      world_.controller().set_equilibrium(i, world_.controller().equilibrium(i) + step_.dx_eq.segment<2>(2 * i));
    world_.set_pitch_targets(state_.q);  // wrists turn with the links the robot senses
    TrialMetrics& m = out.metrics;
    streak_ = step_.kind == mpc::StepKind::hard ? 0 : streak_ + 1;
    if (!record) return streak_ < config_.controller.infeasible_streak;
    ++m.mpc_steps;
    m.soft_steps += step_.kind == mpc::StepKind::soft;
    m.failed_steps += step_.kind == mpc::StepKind::failed;

    StepRecord r;
    r.time = reading_time();
    r.phase = phase;
    r.waypoint = waypoint;
    r.q = reading_.q;
    r.q_des = target;
    const int n = n_paddles();
    r.x_eq.resize(2 * n);
    r.paddle.resize(2 * n);
    r.force.resize(2 * n);
    r.normal_force.resize(n);
    r.tangential_force.resize(n);
    r.slip.resize(n);
    r.contact_shift.resize(n);
    // Normal and tangential parts along the controller's model's normals, at the true angles.
    const limb::ContactVector normals = model_.contact_normals(reading_.q);
    const limb::ContactVector tangents = model_.contact_tangents(reading_.q);
    for (int i = 0; i < n; ++i) {
      r.force.segment<2>(2 * i) = reading_.paddles[i].force;
      r.x_eq.segment<2>(2 * i) = world_.controller().equilibrium(i);
      r.paddle.segment<2>(2 * i) = reading_.paddles[i].position;
      r.normal_force[i] = -normals.segment<2>(2 * i).dot(reading_.paddles[i].force);
      r.tangential_force[i] = tangents.segment<2>(2 * i).dot(reading_.paddles[i].force);
      r.slip[i] = reading_.paddles[i].slip;
      r.contact_shift[i] = reading_.paddles[i].contact_shift;
    }
    r.q_predicted = step_.q_predicted;
    r.f_predicted = step_.f_predicted;
    r.kind = step_.kind;
    r.diagnostics = step_.diagnostics;
    r.solver_iterations = step_.solver_iterations;
    if (sensed) {
      r.sensed_q = state_.q;
      r.sensed_force = state_.force;
    }
    r.platform = reading_.leg_touches_platform;
    r.solve_seconds = seconds;
    out.steps.push_back(std::move(r));
    if (streak_ >= config_.controller.infeasible_streak) {
      m.failure = "hard-infeasible QP streak (" + std::to_string(streak_) + " steps) in " + to_string(phase);
      return false;
    }
    return true;
  }

  bool movement(mpc::LimbController& controller, Phase phase, std::vector<limb::JointVector> waypoints, double cap,
                TrialResult& out, bool record) {
    mpc::WaypointFollower follower(std::move(waypoints), config_.protocol.trajectory);
    phase_ = phase;
    const double begin = world_.time();
    if (!record) next_mpc_ = world_.time();
    for (;;) {
      if (!advance(out)) return false;
      // Arrival and the next waypoint are the robot's decisions: on what it senses.
      if (follower.at_goal(decision_q())) return true;
      if (world_.time() - begin > cap) {
        out.metrics.failure = std::string("timeout in ") + to_string(phase) +
                              (monitor_.platform_contact() ? " (the " + limb_.noun + " touched the platform)" : "");
        return false;
      }
      const limb::JointVector& target = follower.update(decision_q());
      ahead_ = follower.ahead();
      if (!control(controller, phase, follower.active_index(), target, out, record)) return false;
    }
  }

  // Holds `target` until the leg has stayed within q_thresh_goal for
  // hold_time (held) or `cap` has passed (not held: the trial goes on).
  // Returns false only when the trial failed during the hold.
  bool hold(mpc::LimbController& controller, Phase phase, const limb::JointVector& target, double cap,
            TrialResult& out, bool& held, double& deviation) {
    const double begin = world_.time();
    double inside_since = -1.0;
    phase_ = phase;
    held = false;
    deviation = 0.0;
    double& sensed_deviation = phase == Phase::hold_goal ? out.metrics.hold_goal_sensed_deviation
                                                          : out.metrics.hold_start_sensed_deviation;
    sensed_deviation = 0.0;
    for (;;) {
      if (!advance(out)) return false;
      // Whether the limb is held is decided on what the robot senses; the
      // deviation recorded is the true one (and the sensed one beside it).
      const double off = (decision_q() - target).lpNorm<Eigen::Infinity>();
      deviation = std::max(deviation, (reading_.q - target).lpNorm<Eigen::Infinity>());
      sensed_deviation = std::max(sensed_deviation, off);
      const bool inside = off <= config_.protocol.trajectory.q_thresh_goal;
      if (!inside) inside_since = -1.0;
      else if (inside_since < 0.0) inside_since = world_.time();
      if (inside_since >= 0.0 && world_.time() - inside_since >= config_.protocol.hold_time - 1e-9) {
        held = true;
        return true;
      }
      if (world_.time() - begin > cap) return true;
      ahead_ = {};  // a hold: the target is all there is
      if (!control(controller, phase, 0, target, out, true)) return false;
    }
  }

  int n_paddles() const { return limb_.paddle_count(); }
  // The angles the protocol decides on: what the controller is given in the
  // trial proper (the sensing stage's estimate), the truth otherwise.
  const limb::JointVector& decision_q() const {
    return sensed_on_ && started_ ? sensing_.estimate().q : reading_.q;
  }

  // A step's vectors as the limb needs them (a controller written elsewhere,
  // in Python, may get them wrong): throws saying which and how.
  void check_step_sizes() const {
    const auto check = [](const char* what, Eigen::Index got, Eigen::Index want, const char* of) {
      if (got != want)
        throw std::length_error(std::string(what) + " has " + std::to_string(got) + " values, the limb needs " +
                                std::to_string(want) + " (" + of + ")");
    };
    check("dx_eq", step_.dx_eq.size(), 2 * n_paddles(), "x and z per paddle");
    check("q_predicted", step_.q_predicted.size(), limb_.link_count(), "one per link");
    check("f_predicted", step_.f_predicted.size(), 2 * n_paddles(), "x and z per paddle");
  }

  TrialResult& finish(TrialResult& out) {
    // The peaks of every physics step of the trial proper (none before it started).
    if (started_) {
      PhysicsPeaks& p = out.physics;
      const int n = n_paddles();
      p.monitored = true;
      p.steps = monitor_.steps();
      p.max_force.resize(n);
      p.max_slip.resize(n);
      p.max_contact_shift.resize(n);
      for (int i = 0; i < n; ++i) {
        p.max_force[i] = monitor_.max_force(i);
        p.max_slip[i] = monitor_.max_slip(i);
        p.max_contact_shift[i] = monitor_.max_contact_shift(i);
      }
      out.metrics.platform_contact = monitor_.platform_contact();
      out.metrics.max_trunk_displacement = monitor_.max_trunk_displacement();
    }
    compute_metrics(config_, out);
    out.metrics.simulated_time = elapsed();
    out.timing.physics_seconds = world_.physics_seconds();
    out.timing.physics_steps = world_.steps_taken();
    return out;
  }

  const Config& config_;
  sim::World world_;
  double period_;
  double time_zero_ = 0.0, next_mpc_ = 0.0;
  sim::Measurement reading_, scratch_;
  mpc::MeasuredState state_;
  mpc::ControlStep step_;
  std::span<const limb::JointVector> ahead_;  // waypoints after the active one (horizon controllers)
  int streak_ = 0;
  TrialHooks hooks_;
  Phase phase_ = Phase::settle;
  bool started_ = false;
  sim::SensingStage sensing_;
  bool sensed_on_ = false;
  limb::LimbModel model_;  // the controller's model (for the recorded normal forces)
  const sim::LimbDescription& limb_;
  StepMonitor monitor_;     // every physics step's metrics
  bool monitoring_ = false;  // from the first movement on
  long trace_every_ = 0;     // physics steps per trace.csv row; 0: no trace
  long trace_origin_ = 0;
  std::vector<TraceRow>* trace_ = nullptr;
  std::vector<limb::JointVector> corners_;  // the path's corners, start to goal
  std::string controller_name_;  // the trial proper's, for failure texts
};

}  // namespace

TrialResult run_trial(const sim::Scene& scene, const Config& config, const TrialHooks& hooks) {
  TrialRunner runner(scene, config, hooks);
  return runner.run();
}

}  // namespace limbmpc::experiment
