// The arm end to end: the default arm trial in MuJoCo judged by the paper's
// thresholds, its records named after the arm's links, and the config
// errors that keep leg settings off the arm.
#include <gtest/gtest.h>

#include "common/yaml_reader.hpp"
#include "experiment/config/config.hpp"
#include "experiment/config/config_dump.hpp"
#include "experiment/config/scene_source.hpp"
#include "experiment/sweep/sweep.hpp"
#include "experiment/protocol/trial.hpp"
#include "experiment/protocol/trial_output.hpp"
#include "support/run_command.hpp"

namespace limbmpc::experiment {
namespace {

std::string config_error(const std::string& text) {
  try {
    parse_config(text, "arm.yaml");
  } catch (const yaml::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ArmTrial, TheDefaultArmTrialMeetsThePapersThresholds) {
  const Config config = parse_config("limb: right_arm\n", "arm.yaml");
  const sim::Scene scene = load_scene(config);
  const TrialResult r = run_trial(scene, config);
  const TrialMetrics& m = r.metrics;
  EXPECT_TRUE(m.success) << m.failure;
  EXPECT_LT(m.time_to_goal, m.allowed_time);
  EXPECT_LT(m.time_to_start, m.allowed_time);
  EXPECT_LT(m.max_slip_cm, 1.5);
  EXPECT_LE(m.max_force, 150.0);
  EXPECT_FALSE(m.platform_contact);
  EXPECT_LT(m.max_trunk_displacement, 0.002);
  // The records speak of the arm.
  const std::string csv = steps_csv_text(r);
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header.find("thigh"), std::string::npos) << header;
  EXPECT_EQ(header.find("shank"), std::string::npos) << header;
  EXPECT_EQ(header.rfind("time,phase,waypoint,q_upper_arm,q_forearm,qdes_upper_arm,qdes_forearm,xeq_upper_arm_x,", 0), 0u)
      << header;
  const Json summary = summary_json(r, TrialMeta{});
  EXPECT_TRUE(summary.contains("r2_lift_upper_arm"));
  EXPECT_TRUE(summary.contains("r2_lower_forearm"));
}

// A forearm leaning past vertical over the paddle below it can only be held
// by a pull: the goal is reported unreachable with the force it would need
// (and MuJoCo agrees: held by that placement, it falls over; results/arm).
TEST(ArmTrial, AGoalThatNeedsAPullingPaddleIsUnreachable) {
  const Config config =
      parse_config("limb: right_arm\nprotocol: {goal: [0.9, 1.9], skip_unreachable: true}\n", "arm.yaml");
  const TrialResult result = run_trial(load_scene(config), config);
  const TrialMetrics& m = result.metrics;
  // A trial that ends before it moves still names the arm's links.
  const std::string csv = steps_csv_text(result);
  EXPECT_EQ(csv.rfind("time,phase,waypoint,q_upper_arm,q_forearm,", 0), 0u) << csv.substr(0, 80);
  EXPECT_TRUE(summary_json(result, TrialMeta{}).contains("r2_lift_forearm"));
  EXPECT_FALSE(m.reachable);
  EXPECT_FALSE(m.success);
  EXPECT_NE(m.unreachable_reason.find("needs the forearm paddle to pull (normal force -8."), std::string::npos)
      << m.unreachable_reason;
  EXPECT_EQ(m.failure, "unreachable: " + m.unreachable_reason);
  // Below vertical it is reachable and pressed on.
  const Config below = parse_config("limb: right_arm\nprotocol: {goal: [0.9, 1.3], skip_unreachable: true}\n", "arm.yaml");
  Config quick = below;
  quick.protocol.cap_factor = 0.01;  // ends at once: only the checks before the movement matter here
  const TrialMetrics r = run_trial(load_scene(quick), quick).metrics;
  EXPECT_TRUE(r.reachable) << r.unreachable_reason;
}

TEST(ArmConfig, LegSettingsAndUnknownLimbsAreRefusedWithFileLineAndKey) {
  EXPECT_NE(config_error("limb: left_arm\n").find("arm.yaml:1:7: limb: 'left_arm' is not a limb"), std::string::npos)
      << config_error("limb: left_arm\n");
  // The arm's joints are the shoulder and the elbow.
  const std::string knee = config_error("limb: right_arm\ncontroller:\n  limits: {knee: [-1, 0]}\n");
  EXPECT_NE(knee.find("arm.yaml:3:"), std::string::npos) << knee;
  EXPECT_NE(knee.find("controller.limits.knee"), std::string::npos) << knee;
  EXPECT_EQ(config_error("limb: right_arm\ncontroller:\n  limits: {elbow: [0.02, 2.5]}\n"), "");
  // Passive moments are a model of the leg's joints.
  const std::string passive = config_error("limb: right_arm\nhuman: {preset: female_p50, passive_moments: andersen}\n");
  EXPECT_NE(passive.find("arm.yaml:2:"), std::string::npos) << passive;
  EXPECT_NE(passive.find("human.passive_moments"), std::string::npos) << passive;
  EXPECT_NE(passive.find("right_arm"), std::string::npos) << passive;
  // Paddles name the arm's links.
  const std::string paddles = config_error("limb: right_arm\npaddles: [{link: thigh, distance: 0.1}]\n");
  EXPECT_NE(paddles.find("arm.yaml:2:"), std::string::npos) << paddles;
  EXPECT_NE(paddles.find("names no link of leg.links ('thigh')"), std::string::npos) << paddles;
}

TEST(ArmConfig, TheArmsDefaultsAndAResolvedConfigThatReadsBackTheSame) {
  const Config arm = parse_config("limb: right_arm\n", "arm.yaml");
  EXPECT_EQ(arm.paddles[0].link, "upper_arm");
  EXPECT_EQ(arm.paddles[1].link, "forearm");
  EXPECT_EQ(arm.leg.links[0].name, "upper_arm");
  EXPECT_DOUBLE_EQ(arm.controller.mpc.limits.joint[1].first, 0.01);
  EXPECT_EQ(load_scene(arm).ids().limb, &sim::right_arm());
  // An index into a list the file leaves out takes the arm's defaults.
  const Config stiff = parse_config("limb: right_arm\n", "arm.yaml", {"paddles[1].stiffness=500"});
  EXPECT_EQ(stiff.paddles[1].link, "forearm");
  EXPECT_DOUBLE_EQ(stiff.paddles[1].stiffness, 500.0);
  EXPECT_DOUBLE_EQ(stiff.paddles[1].distance, 0.13);
  // Whatever the order of --set, the limb is set first; leg.links[i] is the arm's link.
  const Config reordered = parse_config("", "arm.yaml", {"paddles[1].stiffness=500", "limb=right_arm", "leg.links[1].mass=2"});
  EXPECT_EQ(reordered.paddles[1].link, "forearm");
  EXPECT_DOUBLE_EQ(reordered.paddles[1].stiffness, 500.0);
  EXPECT_EQ(reordered.leg.links[1].name, "forearm");
  EXPECT_DOUBLE_EQ(reordered.leg.links[1].mass, 2.0);
  // The resolved text reads back to the same config.
  EXPECT_EQ(dump_config(parse_config(dump_config(arm), "resolved.yaml")), dump_config(arm));
  EXPECT_EQ(dump_config(parse_config(dump_config(reordered), "resolved.yaml")), dump_config(reordered));
  // A leg config says nothing of limbs (its text, hash and ids are as before).
  EXPECT_EQ(config_identity(parse_config("", "leg.yaml")).find("limb:"), std::string::npos);
  const std::string text = config_identity(arm);
  EXPECT_EQ(text.rfind("limb: right_arm\n", 0), 0u);
}

// A --with file is read for the limb of the config it is laid over.
TEST(ArmConfig, AWithFileIsReadForTheBasesLimb) {
  testing::TempDir dir;
  testing::write_text(dir / "elbow.yaml", "controller:\n  limits: {elbow: [0.05, 2.5]}\n");
  const std::string file = (dir / "elbow.yaml").string();
  const std::vector<std::string> o = overrides_from_file(file, "right_arm");
  const Config arm = parse_config("limb: right_arm\n", "arm.yaml", o);
  EXPECT_DOUBLE_EQ(arm.controller.mpc.limits.joint[1].first, 0.05);
  EXPECT_EQ(limb_of("", {"limb=right_arm"}), "right_arm");
  try {
    overrides_from_file(file, "");
    FAIL() << "an elbow limit was accepted over the leg";
  } catch (const yaml::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("elbow.yaml:2:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("controller.limits.elbow: unknown key"), std::string::npos) << e.what();
  }
}

TEST(ArmSweep, ASweepMovesOneLimb) {
  try {
    expand_sweep_text("sweep:\n  variations:\n    - name: limb\n      options:\n        - {name: arm, set: {limb: right_arm}}\n",
                      "s.yaml", {});
    FAIL() << "a sweep varying the limb was accepted";
  } catch (const yaml::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("one limb"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("s.yaml:5:"), std::string::npos) << e.what();
  }
  try {
    expand_sweep_text("limb: right_arm\nsweep:\n  goal_grid: {thigh: [0.3], shank: [0.5]}\n", "s.yaml", {});
    FAIL() << "a leg grid was accepted for the arm";
  } catch (const yaml::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml:3:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("sweep.goal_grid"), std::string::npos) << e.what();
  }
  const Sweep arm = expand_sweep_text("limb: right_arm\nsweep:\n  goals: [[0.5, 0.9], [0.7, 1.2]]\n", "s.yaml", {});
  ASSERT_EQ(arm.trials.size(), 2u);
  EXPECT_EQ(arm.link_names[0], "upper_arm");
}

}  // namespace
}  // namespace limbmpc::experiment
