// End-to-end trials in MuJoCo, and the metrics they are judged by.
#include <gtest/gtest.h>

#include <cmath>

#include "experiment/protocol/metrics.hpp"
#include "experiment/protocol/trial.hpp"
#include "experiment/protocol/trial_output.hpp"
#include "support/run_command.hpp"

namespace limbmpc::mpc {
std::unique_ptr<LimbController> make_follow_contacts(const ControllerContext& context);  // follow_contacts_controller.cpp
std::vector<schema::Key> follow_contacts_options();
}  // namespace limbmpc::mpc

namespace limbmpc::experiment {
namespace {

const sim::Scene& scene() {
  static const sim::Scene s = sim::Scene::load(LIMBMPC_SOURCE_DIR "/models/supine_human.xml");
  return s;
}

TEST(Metrics, LinearFitR2) {
  std::vector<double> t, line, noisy;
  for (int i = 0; i < 20; ++i) {
    t.push_back(i);
    line.push_back(0.3 + 0.02 * i);
    noisy.push_back(0.3 + 0.02 * i + (i % 2 ? 0.01 : -0.01));
  }
  EXPECT_NEAR(linear_fit_r2(t, line), 1.0, 1e-12);
  // By hand: SS_tot of y, SS_res of the fit; the alternating +-0.01 is nearly orthogonal to t.
  const double r2 = linear_fit_r2(t, noisy);
  EXPECT_GT(r2, 0.98);
  EXPECT_LT(r2, 0.999);
  EXPECT_TRUE(std::isnan(linear_fit_r2(t, std::vector<double>(20, 0.5))));  // nothing moved
}

// The paper's Goal 1 with nominal stiffness and model (the CI smoke run).
TEST(Trial, SmokeGoal1MeetsThePapersThresholds) {
  const Config config = parse_config("", "<defaults>");
  const TrialResult r = run_trial(scene(), config);
  const TrialMetrics& m = r.metrics;
  EXPECT_TRUE(m.success) << m.failure;
  EXPECT_LT(m.time_to_goal, m.allowed_time);
  EXPECT_LT(m.time_to_start, m.allowed_time);
  EXPECT_LT(m.max_slip_cm, 1.5);
  EXPECT_GE(m.mean_r2, 0.99);
  EXPECT_LE(m.max_force, 150.0);
  EXPECT_FALSE(m.platform_contact);
  EXPECT_LT(m.max_trunk_displacement, 0.002);
  // The linear model predicts the next step better than "nothing changes".
  EXPECT_LT(m.prediction_rms_q, m.change_rms_q);
  EXPECT_LT(m.prediction_rms_f, m.change_rms_f);
  RecordProperty("time_to_goal", std::to_string(m.time_to_goal));
  RecordProperty("mean_r2", std::to_string(m.mean_r2));
  RecordProperty("max_force", std::to_string(m.max_force));
  RecordProperty("mean_slip_cm", std::to_string(m.mean_slip_cm));
  RecordProperty("max_contact_shift_cm", std::to_string(m.max_contact_shift_cm));

  // Same config, same binary: byte-identical files.
  testing::TempDir a, b;
  TrialMeta meta;
  meta.identity.id = "goal1";
  write_trial(a.path(), r, meta);
  write_trial(b.path(), run_trial(scene(), config), meta);
  EXPECT_EQ(testing::read_text(a / "steps.csv"), testing::read_text(b / "steps.csv"));
  EXPECT_EQ(testing::read_text(a / "summary.json"), testing::read_text(b / "summary.json"));
}

TEST(Trial, LowShankGoalHitsThePlatformAndFailsWithAReason) {
  // Thigh 0.157 rad with the shank pointing down: the heel meets the platform.
  const Config config = parse_config("protocol: {goal: [0.157, -0.44], cap_factor: 1.5}\n", "platform.yaml");
  const TrialMetrics m = run_trial(scene(), config).metrics;
  EXPECT_FALSE(m.success);
  EXPECT_TRUE(m.platform_contact);
  EXPECT_FALSE(m.failure.empty());
}

TEST(Trial, CliWritesTheFilesAndRejectsABadOverride) {
  testing::TempDir dir;
  const auto ok = testing::run_limbmpc("trial --set 'protocol.goal=[0.25,-0.05]' --set protocol.hold_time=1 --out '" +
                                       (dir / "small").string() + "'");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  for (const char* f : {"steps.csv", "summary.json", "timing.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir / "small" / f)) << f;
  EXPECT_NE(ok.out.find("\"success\": true"), std::string::npos);
  const auto bad = testing::run_limbmpc("trial --set protocol.gaol=[0.3,0] --out '" + (dir / "x").string() + "'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("protocol.gaol: unknown key"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("--set"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x"));  // nothing written for a bad config
}

// An observer sees every physics step, in phase order, and changes nothing.
TEST(Trial, AnObserverSeesEveryStepAndChangesNothing) {
  struct Counter : TrialObserver {
    long steps = 0;
    std::vector<Phase> phases;
    double first_start = -2.0;
    void on_step(const sim::World&, Phase phase, double trial_start) override {
      ++steps;
      if (phases.empty() || phases.back() != phase) phases.push_back(phase);
      if (trial_start >= 0.0 && first_start < -1.0) first_start = trial_start;
    }
  } counter;
  const Config config = parse_config("", "<defaults>", {"protocol.goal=[0.26,-0.04]", "protocol.hold_time=0.5"});
  TrialHooks hooks;
  hooks.observer = &counter;
  const TrialResult watched = run_trial(scene(), config, hooks);
  const TrialResult alone = run_trial(scene(), config);
  EXPECT_EQ(counter.steps, watched.timing.physics_steps);
  ASSERT_EQ(watched.steps.size(), alone.steps.size());
  for (std::size_t k = 0; k < alone.steps.size(); ++k) ASSERT_EQ(watched.steps[k].q, alone.steps[k].q) << k;
  ASSERT_GE(counter.phases.size(), 3u);
  EXPECT_EQ(counter.phases.front(), Phase::settle);
  EXPECT_EQ(counter.phases[1], Phase::lift);
  EXPECT_GE(counter.first_start, config.protocol.settle_time - 1e-9);
}

// The settle is a whole number of physics steps: adding the timestep to a
// float time ran a 2.0 s settle for 2001 steps (0.001 summed 2000 times
// falls short of 2.0).
TEST(Trial, TheSettleRunsExactlyItsTimeInSteps) {
  struct Counter : TrialObserver {
    long settle_steps = 0;
    double first_start = -2.0;
    void on_step(const sim::World&, Phase phase, double trial_start) override {
      if (phase == Phase::settle && trial_start < 0.0) ++settle_steps;
      if (trial_start >= 0.0 && first_start < -1.0) first_start = trial_start;
    }
  };
  for (const double settle : {2.0, 0.5, 0.3}) {
    Counter counter;
    const Config config = parse_config("", "<defaults>",
                                       {"protocol.goal=[0.26,-0.04]", "protocol.hold_time=0.5",
                                        "protocol.settle_time=" + std::to_string(settle)});
    TrialHooks hooks;
    hooks.observer = &counter;
    const TrialResult r = run_trial(scene(), config, hooks);
    ASSERT_LE(r.metrics.settle_error, config.protocol.trajectory.q_thresh_goal) << "the leg needed a settling move";
    EXPECT_EQ(counter.settle_steps, std::lround(settle / 0.001)) << settle;
    EXPECT_NEAR(counter.first_start, settle, 1e-9) << settle;
  }
}

// A controller defined here and nowhere else, registered at run time: the
// trial, its metrics and its files work with it unchanged.
TEST(Trial, AControllerDefinedInATestRunsThroughTheProtocol) {
  class HoldStill : public mpc::LimbController {
   public:
    const std::vector<std::string>& diagnostic_names() const override {
      static const std::vector<std::string> names = {"calls", "note"};
      return names;
    }
    explicit HoldStill(std::vector<mpc::ControlInstant>* seen) : seen_(seen) {}
    void step(const mpc::ControlInstant& now, const mpc::MeasuredState& state, const limb::JointVector&,
              mpc::ControlStep& out) override {
      seen_->push_back(now);
      out.dx_eq.setZero(state.force.size());
      out.kind = mpc::StepKind::hard;
      out.q_predicted = state.q;
      out.f_predicted = state.force;
      out.diagnostics = {static_cast<long long>(++calls_), std::string("still, as asked")};
    }

   private:
    long long calls_ = 0;
    std::vector<mpc::ControlInstant>* seen_;
  };
  static std::vector<mpc::ControlInstant> seen;  // outlives the registration
  seen.clear();
  mpc::register_controller("test_hold_still", "keeps the paddles where they are",
                           [](const mpc::ControllerContext&) { return std::make_unique<HoldStill>(&seen); });
  const Config config = parse_config("controller: {type: test_hold_still, rate_hz: 4}\n"
                                     "protocol: {goal: [0.3, 0.0], cap_factor: 1.2}\n",
                                     "<test>");
  const TrialResult r = run_trial(scene(), config);
  // step() is told the time of its measurement and the control period.
  ASSERT_EQ(seen.size(), r.steps.size());
  for (std::size_t k = 0; k < seen.size(); ++k) {
    EXPECT_DOUBLE_EQ(seen[k].period, 0.25) << k;
    EXPECT_DOUBLE_EQ(seen[k].time, r.steps[k].time) << k;
    EXPECT_NEAR(seen[k].time, 0.25 * static_cast<double>(k), 1e-9) << k;
  }
  EXPECT_FALSE(r.metrics.success);
  EXPECT_NE(r.metrics.failure.find("timeout in lift"), std::string::npos) << r.metrics.failure;
  ASSERT_EQ(r.diagnostic_names, (std::vector<std::string>{"calls", "note"}));
  ASSERT_FALSE(r.steps.empty());
  EXPECT_EQ(std::get<long long>(r.steps.back().diagnostics[0]), static_cast<long long>(r.steps.size()));
  testing::TempDir dir;
  write_steps_csv(dir / "steps.csv", r);
  const std::string csv = testing::read_text(dir / "steps.csv");
  EXPECT_NE(csv.find(",step,calls,note,slip_thigh,"), std::string::npos);
  EXPECT_NE(csv.find(",hard,1,\"still, as asked\","), std::string::npos);  // CSV-quoted: it has a comma
}

// docs/controllers.md's worked example (follow_contacts_controller.cpp), registered the
// way controller_registry.cpp's one line would: the leg follows it upward.
TEST(Trial, TheReadmesExampleControllerRunsThroughTheProtocol) {
  mpc::register_controller("follow_contacts", "each paddle follows J dq_des, at most step_limit a step",
                           mpc::make_follow_contacts, mpc::follow_contacts_options());
  const Config config = parse_config("controller: {type: follow_contacts, follow_contacts: {step_limit: 0.004}}\n"
                                     "protocol: {goal: [0.35, 0.0], hold_time: 1}\n",
                                     "<test>");
  EXPECT_DOUBLE_EQ(config.controller.options_of("follow_contacts").number("step_limit"), 0.004);
  const TrialResult r = run_trial(scene(), config);
  ASSERT_EQ(r.diagnostic_names, (std::vector<std::string>{"step_scale"}));
  ASSERT_GT(r.steps.size(), 10u);
  double highest = -1.0;
  for (const StepRecord& s : r.steps) {
    const double scale = std::get<double>(s.diagnostics[0]);
    EXPECT_GT(scale, 0.0);
    EXPECT_LE(scale, 1.0);
    highest = std::max(highest, s.q[0]);
  }
  // Lifted from 0.2 rad most of the way to 0.35 rad.
  EXPECT_GT(highest, 0.3) << r.metrics.failure;
  // Its option is its step limit: no paddle's equilibrium moved more in a step.
  for (std::size_t k = 1; k < r.steps.size(); ++k) {
    if (r.steps[k].phase != r.steps[k - 1].phase) continue;
    EXPECT_LE((r.steps[k].x_eq - r.steps[k - 1].x_eq).lpNorm<Eigen::Infinity>(), 0.004 + 1e-12) << k;
  }
  EXPECT_EQ(r.metrics.qp_iterations, 0);  // no solver, none counted
}

// docs/controllers.md's block is the file this test binary compiles, from its first #include on.
TEST(Docs, TheExampleControllerIsTheCompiledFile) {
  const std::string readme = testing::read_text(LIMBMPC_SOURCE_DIR "/docs/controllers.md");
  const std::string file = testing::read_text(LIMBMPC_SOURCE_DIR "/tests/experiment/follow_contacts_controller.cpp");
  const std::string open = "```cpp\n#include <cmath>\n";
  const auto start = readme.find(open);
  ASSERT_NE(start, std::string::npos);
  const auto end = readme.find("```\n", start + 7);
  ASSERT_NE(end, std::string::npos);
  EXPECT_EQ(readme.substr(start + 7, end - start - 7), file.substr(file.find("#include <cmath>")));
}

TEST(Trial, PerfectSensingIsTheTrialWithoutASensingStageAndTheSeedDecidesTheNoise) {
  const std::vector<std::string> base = {"protocol.goal=[0.3,0.05]", "protocol.hold_time=0.5"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> all = base;
    all.insert(all.end(), extra.begin(), extra.end());
    return run_trial(scene(), parse_config("", "<test>", all));
  };
  auto steps_csv = [](const TrialResult& r) {
    testing::TempDir dir;
    write_steps_csv(dir / "steps.csv", r);
    return testing::read_text(dir / "steps.csv");
  };
  const TrialResult plain = with({});
  EXPECT_EQ(steps_csv(plain), steps_csv(with({"sensing.angle_noise=0", "sensing.latency=0", "sensing.seed=5"})));
  const TrialResult noisy = with({"sensing.angle_noise=0.005", "sensing.force_noise=2", "sensing.latency=0.05"});
  EXPECT_EQ(steps_csv(noisy), steps_csv(with({"sensing.angle_noise=0.005", "sensing.force_noise=2", "sensing.latency=0.05"})));
  const TrialResult other = with({"sensing.angle_noise=0.005", "sensing.force_noise=2", "sensing.latency=0.05", "sensing.seed=2"});
  EXPECT_NE(steps_csv(noisy), steps_csv(other));
  ASSERT_TRUE(noisy.sensed);
  const std::string csv = steps_csv(noisy);
  EXPECT_NE(csv.find(",platform,sensed_q_thigh,sensed_q_shank,"), std::string::npos);
  // The controller was given the sensed angles; the record keeps the true ones.
  const StepRecord& s = noisy.steps.front();
  EXPECT_NE(s.sensed_q[0], s.q[0]);
  EXPECT_LT(std::abs(s.sensed_q[0] - s.q[0]), 0.05);
}

// Success is the paper's (Sec. IV-E); a hold that does not complete is an
// outcome of its own and the trial goes on to lower the leg.
TEST(Trial, AHoldThatDoesNotCompleteIsAnOutcomeNotAFailure) {
  const std::vector<std::string> base = {"protocol.goal=[0.26,-0.04]", "protocol.hold_time=1"};
  TrialMetrics held = run_trial(scene(), parse_config("", "<test>", base)).metrics;
  EXPECT_TRUE(held.success) << held.failure;
  EXPECT_TRUE(held.held_goal);
  EXPECT_TRUE(held.held_start);
  EXPECT_LE(held.hold_goal_deviation, 0.05);
  // A cap of one hold time: the leg would have to be inside the threshold
  // from the hold's very first instant, one control period early, so no
  // hold completes; the trial still lowers the leg and succeeds.
  std::vector<std::string> capped = base;
  capped.push_back("protocol.cap_factor=1");
  const TrialResult r = run_trial(scene(), parse_config("", "<test>", capped));
  EXPECT_TRUE(r.metrics.success) << r.metrics.failure;
  EXPECT_FALSE(r.metrics.held_goal);
  EXPECT_FALSE(r.metrics.held_start);
  EXPECT_TRUE(std::isfinite(r.metrics.hold_goal_deviation));
  EXPECT_TRUE(r.metrics.returned);
  bool lowered = false;
  for (const StepRecord& s : r.steps) lowered |= s.phase == Phase::lower;
  EXPECT_TRUE(lowered);
}

}  // namespace
}  // namespace limbmpc::experiment
