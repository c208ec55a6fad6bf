// LimbEnv's engine: the trial protocol (experiment::run_trial) with the
// agent as its controller. The trial runs as a coroutine on a stack of its
// own (ucontext): at each control instant the agent's controller hands the
// observation back to env.step's caller and waits there for the next
// action, so one step is one control period of physics with no thread
// switch and no copy of the protocol. Placement, settling, waypoints,
// failures and the time cap are the trial's own.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <sys/mman.h>
#include <ucontext.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

#include "bindings.hpp"
#include "common/number_format.hpp"
#include "experiment/protocol/replay.hpp"
#include "experiment/config/scene_source.hpp"
#include "experiment/protocol/trial.hpp"
#include "limb/limb_model.hpp"
#include "mpc/limb_controller.hpp"
#include "py_config.hpp"
#include "sim/render_frames.hpp"

namespace py = pybind11;

namespace limbmpc::python {
namespace {

constexpr std::size_t kStackBytes = 16u << 20;  // the trial's stack (touched pages only)

// Reward weights (docs/python.md, "LimbEnv").
struct RewardWeights {
  double progress = 10.0;        // per rad of progress toward the active waypoint
  double force = 0.01;           // per N of normal force outside [f_break, f_discomfort]
  double slip = 100.0;           // per m of growth of the largest slip
  double success = 10.0;         // once, on success
  double failure = 10.0;         // once, on a failure (not on truncation)
};

class EnvEngine final : public experiment::TrialObserver, public mpc::LimbController {
 public:
  EnvEngine(const PyConfig& c, bool lift_only, double time_limit, RewardWeights weights)
      : config_(c.config),
        lift_only_(lift_only),
        time_limit_(time_limit),
        weights_(weights),
        scene_(experiment::load_scene(config_)),
        model_(experiment::controller_limb(config_)),
        links_(model_.joints()),
        paddles_(static_cast<int>(config_.paddles.size())),
        step_limit_(config_.controller.mpc.limits.step) {
    stack_ = mmap(nullptr, kStackBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE | MAP_STACK,
                  -1, 0);
    if (stack_ == MAP_FAILED) throw std::runtime_error("LimbEnv: no memory for the trial's stack");
    obs_.resize(2 * links_ + 2 * paddles_);
    action_.setZero(2 * paddles_);
  }
  ~EnvEngine() override {
    abort_episode();
    munmap(stack_, kStackBytes);
  }

  int observation_size() const { return static_cast<int>(obs_.size()); }
  int action_size() const { return 2 * paddles_; }
  int links() const { return links_; }
  int paddles() const { return paddles_; }
  double step_limit() const { return step_limit_; }
  const limb::LimbModel& model() const { return model_; }

  py::array_t<double> reset(std::optional<std::uint64_t> seed) {
    abort_episode();
    if (seed) config_.sensing.seed = *seed;
    result_ = experiment::TrialResult();
    error_.clear();
    finished_ = false;
    aborting_ = false;
    truncated_ = false;
    world_ = nullptr;
    have_reading_ = false;
    steps_ = 0;
    max_slip_ = 0.0;
    last_ = {};
    getcontext(&trial_context_);
    trial_context_.uc_stack.ss_sp = stack_;
    trial_context_.uc_stack.ss_size = kStackBytes;
    trial_context_.uc_link = &caller_;
    const auto self = reinterpret_cast<std::uintptr_t>(this);
    makecontext(&trial_context_, reinterpret_cast<void (*)()>(&EnvEngine::entry), 2,
                static_cast<unsigned>(self & 0xffffffffu), static_cast<unsigned>(self >> 32));
    running_ = true;
    {
      py::gil_scoped_release free;
      resume();  // placement, settling, up to the first control instant
    }
    if (!error_.empty()) throw std::runtime_error(error_);
    if (finished_) terminal_observation();
    max_slip_ = current_slip();
    return observation();
  }

  // One control period: (observation, reward, terminated, truncated).
  py::tuple act(const py::array_t<double, py::array::c_style | py::array::forcecast>& action) {
    if (!running_) throw std::runtime_error("LimbEnv.step before reset()");
    if (finished_) throw std::runtime_error("LimbEnv.step after the episode ended: call reset()");
    if (action.size() != action_.size())
      throw std::invalid_argument("action has " + std::to_string(action.size()) + " values, LimbEnv needs " +
                                  std::to_string(action_.size()) + " (x and z per paddle)");
    const double* a = action.data();
    for (Eigen::Index i = 0; i < action_.size(); ++i)
      action_[i] = std::isfinite(a[i]) ? std::clamp(a[i], -step_limit_, step_limit_) : 0.0;  // the step limit (Eq. 11)
    const limb::JointVector q0 = obs_.head(links_), waypoint = obs_.segment(links_, links_);
    {
      py::gil_scoped_release free;
      resume();
      if (!finished_ && time_ >= time_limit_) {  // the env's own time cap
        truncated_ = true;
        abort_now();
      }
    }
    if (!error_.empty()) throw std::runtime_error(error_);
    ++steps_;
    if (finished_) terminal_observation();
    // The reward of the action just taken (docs/python.md).
    last_.progress = (waypoint - q0).norm() - (waypoint - obs_.head(links_)).norm();
    last_.force = force_excess();
    const double slip = current_slip();
    last_.slip = std::max(0.0, slip - max_slip_);
    max_slip_ = std::max(max_slip_, slip);
    bool terminated = false, truncated = truncated_;
    if (finished_ && !truncated_) {
      truncated = result_.metrics.failure.rfind("timeout in", 0) == 0;  // the protocol's time cap
      terminated = !truncated;
    }
    double reward = weights_.progress * last_.progress - weights_.force * last_.force - weights_.slip * last_.slip;
    if (terminated) reward += success() ? weights_.success : -weights_.failure;
    return py::make_tuple(observation(), reward, terminated, truncated);
  }

  py::dict info() const {
    py::dict d;
    d["time"] = time_;
    d["phase"] = experiment::to_string(phase_);
    d["steps"] = steps_;
    d["progress"] = last_.progress;
    d["force_excess"] = last_.force;
    d["slip_growth"] = last_.slip;
    d["max_slip_cm"] = 100.0 * max_slip_;
    if (finished_) {
      d["success"] = success();
      d["failure"] = failure();
      d["reached_goal"] = result_.metrics.reached_goal;
      d["max_force"] = result_.metrics.max_force;
    }
    return d;
  }

  // Success: a lift episode reaches the goal within the allowed time T with
  // every paddle's slip within metrics.max_slip (the paper's criteria, Sec.
  // IV-E, for the lift alone); a whole-trial episode is the protocol's success.
  bool success() const { return lift_failure().empty() && finished_ && !truncated_; }
  std::string failure() const { return lift_failure(); }
  std::string lift_failure() const {
    if (truncated_) return "time limit (" + format_number(time_limit_) + " s)";
    if (!finished_) return "";
    const experiment::TrialMetrics& m = result_.metrics;
    if (!lift_only_) return m.failure;
    if (!m.reached_goal) return m.failure;
    if (!(m.max_slip_cm <= 100.0 * config_.metrics.max_slip))
      return "slip above " + format_number(100.0 * config_.metrics.max_slip) + " cm";
    if (!(m.time_to_goal < m.allowed_time)) return "goal reached after the allowed time";
    return "";
  }

  // Physics wall time of this episode so far (MuJoCo's steps and the impedance law).
  double physics_seconds() const {
    return finished_ ? result_.timing.physics_seconds : world_ != nullptr ? world_->physics_seconds() : 0.0;
  }
  long physics_steps() const {
    return finished_ ? result_.timing.physics_steps : world_ != nullptr ? world_->steps_taken() : 0;
  }

  py::array_t<std::uint8_t> render(int width, int height) {
    if (qpos_.empty()) throw std::runtime_error("LimbEnv.render before reset()");
    if (!renderer_ || renderer_->width() != width || renderer_->height() != height) {
      sim::ViewOptions v;  // `limbmpc video`'s fast look: no shadows, no multisampling
      v.font_scale = height >= 600 ? mjFONTSCALE_150 : mjFONTSCALE_100;
      v.samples = 0;
      v.shadow_lights = 0;
      v.shadow_size = 1024;
      renderer_.reset();
      renderer_ = std::make_unique<sim::FrameRenderer>(scene_.model(), width, height, v);
      const std::vector<double> goal = experiment::goal_qpos(scene_, config_);
      renderer_->view().set_ghost(goal.data(), scene_.ids().limb_visual_geoms, {0.3f, 0.8f, 0.3f, 0.35f});
    }
    const std::vector<unsigned char>& rgb = renderer_->render(qpos_.data(), sim::Overlay{});
    py::array_t<std::uint8_t> out({height, width, 3});
    std::copy(rgb.begin(), rgb.end(), out.mutable_data());
    return out;
  }

  // TrialObserver
  void on_step(const sim::World& world, experiment::Phase phase, double) override {
    world_ = &world;
    phase_ = phase;
  }
  void on_control(const sim::Measurement& reading, experiment::Phase phase) override {
    reading_ = reading;  // same sizes every time: no allocation after the first
    have_reading_ = true;
    if (world_ != nullptr) save_qpos();
    phase_ = phase;
  }

  // LimbController: the agent.
  const std::vector<std::string>& diagnostic_names() const override { return no_names_; }
  void step(const mpc::ControlInstant& now, const mpc::MeasuredState& state, const limb::JointVector& dq_des,
            mpc::ControlStep& out) override {
    obs_.head(links_) = state.q;
    obs_.segment(links_, links_) = state.q + dq_des;
    obs_.tail(2 * paddles_) = state.force;
    time_ = now.time;
    suspend();  // to env.step's caller, until the next action
    if (aborting_) throw std::runtime_error("episode ended by the environment");
    out.dx_eq = action_;
    out.kind = mpc::StepKind::hard;
    out.reason.clear();
    out.q_predicted.setConstant(links_, NAN);
    out.f_predicted.setConstant(2 * paddles_, NAN);
    out.diagnostics.clear();
    out.solver_iterations = 0;
  }

 private:
  struct Terms {
    double progress = 0.0, force = 0.0, slip = 0.0;
  };

  static void entry(unsigned lo, unsigned hi) {
    auto* self = reinterpret_cast<EnvEngine*>(static_cast<std::uintptr_t>(lo) | (static_cast<std::uintptr_t>(hi) << 32));
    self->run();
  }
  void run() {
    try {
      experiment::TrialHooks hooks;
      hooks.observer = this;
      hooks.controller = this;
      hooks.lift_only = lift_only_;
      result_ = experiment::run_trial(scene_, config_, hooks);
    } catch (const std::exception& e) {
      error_ = e.what();
    } catch (...) {
      error_ = "unknown error in the trial";
    }
    world_ = nullptr;  // the trial's world is gone
    finished_ = true;
  }  // returns to caller_ (uc_link)

  void save_qpos() {
    const mjData* d = world_->data();
    qpos_.assign(d->qpos, d->qpos + world_->model()->nq);
  }

  void resume() { swapcontext(&caller_, &trial_context_); }
  void suspend() { swapcontext(&trial_context_, &caller_); }
  void abort_now() {
    aborting_ = true;
    while (!finished_) resume();
  }
  void abort_episode() {
    if (running_ && !finished_) abort_now();
    running_ = false;
  }

  void terminal_observation() {
    if (!have_reading_) return;  // ended before the trial proper: keep the last observation
    obs_.head(links_) = reading_.q;
    for (int i = 0; i < paddles_; ++i) obs_.segment<2>(2 * links_ + 2 * i) = reading_.paddles[i].force;
    if (!truncated_) time_ = result_.metrics.simulated_time;
  }

  double current_slip() const {
    double s = 0.0;
    if (!have_reading_) return s;
    for (const auto& p : reading_.paddles) s = std::max(s, p.slip);
    return s;
  }
  double force_excess() const {
    if (!have_reading_) return 0.0;
    const limb::ContactVector n = model_.contact_normals(reading_.q);
    const auto& lim = config_.controller.mpc.limits;
    double excess = 0.0;
    for (int i = 0; i < paddles_; ++i) {
      const double normal = -n.segment<2>(2 * i).dot(reading_.paddles[i].force);
      excess += std::max(0.0, normal - lim.f_discomfort) + std::max(0.0, lim.f_break - normal);
    }
    return excess;
  }

  py::array_t<double> observation() const {
    return py::array_t<double>(static_cast<py::ssize_t>(obs_.size()), obs_.data());
  }

  experiment::Config config_;
  bool lift_only_;
  double time_limit_;
  RewardWeights weights_;
  sim::Scene scene_;
  limb::LimbModel model_;
  int links_, paddles_;
  double step_limit_;

  void* stack_ = nullptr;
  ucontext_t caller_{}, trial_context_{};
  bool running_ = false, finished_ = false, aborting_ = false, truncated_ = false;
  std::string error_;
  experiment::TrialResult result_;

  const sim::World* world_ = nullptr;
  experiment::Phase phase_ = experiment::Phase::settle;
  sim::Measurement reading_;
  bool have_reading_ = false;
  std::vector<double> qpos_;
  Eigen::VectorXd obs_;
  limb::ContactVector action_;
  double time_ = 0.0;
  long steps_ = 0;
  double max_slip_ = 0.0;
  Terms last_;
  std::vector<std::string> no_names_;
  std::unique_ptr<sim::FrameRenderer> renderer_;
};

}  // namespace

void bind_env(py::module_& m) {
  py::class_<RewardWeights>(m, "RewardWeights")
      .def(py::init<>())
      .def_readwrite("progress", &RewardWeights::progress)
      .def_readwrite("force", &RewardWeights::force)
      .def_readwrite("slip", &RewardWeights::slip)
      .def_readwrite("success", &RewardWeights::success)
      .def_readwrite("failure", &RewardWeights::failure);
  py::class_<EnvEngine>(m, "EnvEngine")
      .def(py::init<const PyConfig&, bool, double, RewardWeights>(), py::arg("config"), py::arg("lift_only"),
           py::arg("time_limit"), py::arg("weights"))
      .def("reset", &EnvEngine::reset, py::arg("seed") = std::nullopt)
      .def("step", &EnvEngine::act)
      .def("info", &EnvEngine::info)
      .def("render", &EnvEngine::render, py::arg("width"), py::arg("height"))
      .def_property_readonly("observation_size", &EnvEngine::observation_size)
      .def_property_readonly("action_size", &EnvEngine::action_size)
      .def_property_readonly("links", &EnvEngine::links)
      .def_property_readonly("paddles", &EnvEngine::paddles)
      .def_property_readonly("step_limit", &EnvEngine::step_limit)
      .def_property_readonly("model", &EnvEngine::model, "the controller's model of the limb (LimbModel)")
      .def_property_readonly("physics_seconds", &EnvEngine::physics_seconds)
      .def_property_readonly("physics_steps", &EnvEngine::physics_steps);
}

}  // namespace limbmpc::python
