// A limb is data: limb files are checked against their scene with the
// file, line and key of what is wrong, and a limb of another size than the
// paper's two links runs a trial end to end.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/yaml_reader.hpp"
#include "experiment/config/config.hpp"
#include "experiment/config/scene_source.hpp"
#include "experiment/protocol/trial.hpp"
#include "experiment/protocol/trial_output.hpp"

namespace limbmpc::experiment {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("limbmpc-limb-" + std::to_string(::getpid()) + "-" +
                                                std::to_string(reinterpret_cast<std::uintptr_t>(this)));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// The paper scene's thigh as a one-link limb: the shin, hinged at the knee,
// is the distal body it carries; both paddles under the thigh.
std::string one_link_limb(const std::string& thigh_body = "r_thigh", const std::string& paddle_link = "thigh") {
  return "name: test_thigh\nnoun: thigh\nscene: " LIMBMPC_SOURCE_DIR "/models/supine_human.xml\n"
         "base: pelvis\nroot_joint: root\n"
         "links:\n"
         "  - name: thigh\n"
         "    body: " + thigh_body + "\n"
         "    joint: r_hip\n"
         "    joint_name: hip\n"
         "    limits: [-0.785, 2.051]\n"
         "    nominal: {length: 0.42672, mass: 17.25, com_fraction: 0.7, radius: 0.0618744}\n"
         "distal: {body: r_shin, joint: r_knee}\n"
         "paddles:\n"
         "  - {body: paddle_thigh, link: thigh, distance: 0.2}\n"
         "  - {body: paddle_shank, link: " + paddle_link + ", distance: 0.4}\n"
         "start: [0.2]\ngoal: [0.26]\n";
}

std::string error_of(const fs::path& config) {
  try {
    load_config(config.string());
  } catch (const yaml::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(LimbFile, AMissingBodyIsRefusedWithTheLimbFilesLineAndKey) {
  TempDir dir;
  write(dir.path / "bad.limb.yaml", one_link_limb("r_thighh"));
  write(dir.path / "c.yaml", "limb: bad.limb.yaml\n");
  const std::string e = error_of(dir.path / "c.yaml");
  EXPECT_NE(e.find("bad.limb.yaml:8:11:"), std::string::npos) << e;
  EXPECT_NE(e.find("links[0].body: the scene supine_human.xml has no body named 'r_thighh'"), std::string::npos) << e;
}

TEST(LimbFile, APaddleOnALinkTheLimbDoesNotHaveIsRefused) {
  TempDir dir;
  write(dir.path / "bad.limb.yaml", one_link_limb("r_thigh", "shank"));
  write(dir.path / "c.yaml", "limb: bad.limb.yaml\n");
  const std::string e = error_of(dir.path / "c.yaml");
  EXPECT_NE(e.find("bad.limb.yaml:16:32:"), std::string::npos) << e;
  EXPECT_NE(e.find("paddles[1].link: names no link of this limb ('shank'; it has thigh)"), std::string::npos) << e;
}

TEST(LimbFile, AGoalOfTheWrongLengthIsRefused) {
  TempDir dir;
  write(dir.path / "one.limb.yaml", one_link_limb());
  write(dir.path / "c.yaml", "limb: one.limb.yaml\nprotocol: {goal: [0.3, 0.1]}\n");
  const std::string e = error_of(dir.path / "c.yaml");
  EXPECT_NE(e.find("c.yaml:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("protocol.goal: expected 1 numbers"), std::string::npos) << e;
}

// A generated body is de Leva's two segments: a limb of another length
// cannot be one, and says so where it asks for it.
TEST(LimbFile, AGeneratedBodyOfAnotherLengthThanTwoLinksIsRefused) {
  TempDir dir;
  write(dir.path / "gen.limb.yaml", one_link_limb() + "generated: leg\n");
  write(dir.path / "c.yaml", "limb: gen.limb.yaml\n");
  const std::string e = error_of(dir.path / "c.yaml");
  EXPECT_NE(e.find("gen.limb.yaml:19:"), std::string::npos) << e;
  EXPECT_NE(e.find("generated: a generated leg has two links (de Leva's segments); this limb has 1"),
            std::string::npos)
      << e;
}

TEST(LimbFile, APaddleLabelThatIsNoWordOrNamesTwoPaddlesIsRefused) {
  TempDir dir;
  std::string limb = one_link_limb();
  limb.replace(limb.find("link: thigh, distance: 0.4"), 11, "link: thigh, label: Heel!");
  write(dir.path / "bad.limb.yaml", limb);
  write(dir.path / "c.yaml", "limb: bad.limb.yaml\n");
  std::string e = error_of(dir.path / "c.yaml");
  EXPECT_NE(e.find("bad.limb.yaml:16:"), std::string::npos) << e;
  EXPECT_NE(e.find("paddles[1].label: 'Heel!' is not a label"), std::string::npos) << e;

  limb = one_link_limb();
  // The second, unlabelled paddle on the thigh would be "thigh" too.
  limb.replace(limb.find("link: thigh, distance: 0.2"), 11, "link: thigh, label: thigh");
  write(dir.path / "twice.limb.yaml", limb);
  write(dir.path / "c2.yaml", "limb: twice.limb.yaml\n");
  e = error_of(dir.path / "c2.yaml");
  EXPECT_NE(e.find("twice.limb.yaml:16:"), std::string::npos) << e;
  EXPECT_NE(e.find("paddles[1].link: two paddles would both be called 'thigh'"), std::string::npos) << e;
}

// The whole protocol runs for a one-link limb and ends in a result whose
// records are sized from it. (This limb, its shin hanging free at the knee,
// loses the thigh paddle while settling: the result says so.)
TEST(LimbFile, AOneLinkLimbWithTwoPaddlesRunsThroughTheProtocolToAResult) {
  TempDir dir;
  write(dir.path / "one.limb.yaml", one_link_limb());
  write(dir.path / "c.yaml", "limb: one.limb.yaml\n");
  const Config config = load_config((dir.path / "c.yaml").string());
  ASSERT_EQ(config.leg.links.size(), 1u);
  ASSERT_EQ(config.paddles.size(), 2u);
  const sim::Scene scene = load_scene(config);
  const TrialResult r = run_trial(scene, config);
  EXPECT_FALSE(r.metrics.success);
  EXPECT_NE(r.metrics.failure.find("lost contact (thigh paddle)"), std::string::npos) << r.metrics.failure;
  EXPECT_EQ(r.link_names, std::vector<std::string>{"thigh"});
  EXPECT_EQ(r.paddle_names, (std::vector<std::string>{"thigh", "thigh_2"}));
  for (const StepRecord& s : r.steps) {
    ASSERT_EQ(s.q.size(), 1);
    ASSERT_EQ(s.force.size(), 4);
    ASSERT_EQ(s.slip.size(), 2);
  }
  // The records are the limb's: one angle column, two paddles' columns.
  const std::string csv = steps_csv_text(r);
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find("q_thigh,qdes_thigh,"), std::string::npos) << header;
  EXPECT_NE(header.find("fn_thigh,fn_thigh_2,"), std::string::npos) << header;
  EXPECT_EQ(header.find("shank"), std::string::npos) << header;
}

}  // namespace
}  // namespace limbmpc::experiment

namespace limbmpc::experiment {
namespace {

// The same leg at the paper's Goal 1, which it lifts only with the heel
// paddle's wrist (models/README.md, "Wrists").
TEST(ThreePaddleLeg, LiftsGoal1AtThePapersSettings) {
  const Config config = load_config(LIMBMPC_SOURCE_DIR "/configs/leg_three_paddles.yaml", {"protocol.goal=[0.628,0.385]"});
  const sim::Scene scene = load_scene(config);
  const TrialResult r = run_trial(scene, config);
  EXPECT_TRUE(r.metrics.success) << r.metrics.failure;
  EXPECT_LE(r.metrics.max_slip_cm, 1.5);
}

// The knee-and-heel support: two links, three paddles (the third under the
// welded foot's heel, far below the shank's axis), at the paper's settings.
TEST(ThreePaddleLeg, LiftsGoal2AtThePapersSettings) {
  const Config config = load_config(LIMBMPC_SOURCE_DIR "/configs/leg_three_paddles.yaml");
  ASSERT_EQ(config.paddles.size(), 3u);
  const sim::Scene scene = load_scene(config);
  const TrialResult r = run_trial(scene, config);
  EXPECT_EQ(r.paddle_names, (std::vector<std::string>{"thigh", "shank", "heel"}));
  EXPECT_TRUE(r.metrics.success) << r.metrics.failure;
  EXPECT_LE(r.metrics.max_slip_cm, 1.5);
  // Every paddle carries part of the leg at every recorded step (Eq. 13's floor, less a margin).
  for (const StepRecord& s : r.steps)
    for (Eigen::Index i = 0; i < 3; ++i) ASSERT_GT(s.normal_force[i], 1.0) << s.time << " paddle " << i;
}

}  // namespace
}  // namespace limbmpc::experiment
