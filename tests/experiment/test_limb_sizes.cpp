// Limbs of one to four links on one to four paddles, each a limb file and a
// scene, run the whole protocol to a result whose records are the limb's;
// the three-link leg (ankle articulated) lifts the paper's Goal 1.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "experiment/config/config.hpp"
#include "experiment/config/scene_source.hpp"
#include "experiment/protocol/trial.hpp"
#include "experiment/protocol/trial_output.hpp"

namespace limbmpc::experiment {
namespace limb_sizes_test {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("limbmpc-sizes-" + std::to_string(::getpid()) + "-" +
                                                std::to_string(reinterpret_cast<std::uintptr_t>(this)));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// Replaces the one occurrence of `what` in `text`.
std::string replaced(std::string text, const std::string& what, const std::string& with) {
  const auto at = text.find(what);
  EXPECT_NE(at, std::string::npos) << what;
  EXPECT_EQ(text.find(what, at + 1), std::string::npos) << what;
  return text.replace(at, what.size(), with);
}

const std::string kModels = LIMBMPC_SOURCE_DIR "/models/";

// A trial of the config, with records sized from its limb.
TrialResult run_and_check_sizes(const fs::path& config_path, int links, int paddles) {
  const Config config = load_config(config_path.string());
  EXPECT_EQ(static_cast<int>(config.paddles.size()), paddles);
  const sim::Scene scene = load_scene(config);
  const TrialResult r = run_trial(scene, config);
  EXPECT_EQ(static_cast<int>(r.link_names.size()), links);
  EXPECT_EQ(static_cast<int>(r.paddle_names.size()), paddles);
  // Records exist once the limb has settled on its paddles; a limb that
  // cannot settle says so.
  if (r.steps.empty()) {
    EXPECT_NE(r.metrics.failure.find("could not settle"), std::string::npos) << r.metrics.failure;
  }
  for (const StepRecord& s : r.steps) {
    EXPECT_EQ(s.q.size(), links);
    EXPECT_EQ(s.force.size(), 2 * paddles);
    EXPECT_EQ(static_cast<int>(s.slip.size()), paddles);
  }
  // A result either way, and a reason when it failed.
  EXPECT_EQ(r.metrics.success, r.metrics.failure.empty()) << r.metrics.failure;
  const std::string csv = steps_csv_text(r);
  const std::string header = csv.substr(0, csv.find('\n'));
  for (const std::string& link : r.link_names) EXPECT_NE(header.find("q_" + link + ","), std::string::npos) << header;
  for (const std::string& p : r.paddle_names) EXPECT_NE(header.find("fn_" + p), std::string::npos) << header;
  return r;
}

// One link, one paddle: the paper scene's thigh with the second paddle taken
// out of the scene; the shin hangs at the knee. (One paddle cannot hold it:
// the result says the thigh paddle lost contact while settling.)
TEST(LimbSizes, OneLinkOnOnePaddleRunsToAResult) {
  TempDir dir;
  std::string scene = read_text(kModels + "supine_human.xml");
  const auto start = scene.find("    <body name=\"paddle_shank\"");
  const auto end = scene.find("    </body>\n", start) + std::string("    </body>\n").size();
  ASSERT_NE(start, std::string::npos);
  scene.erase(start, end - start);
  write(dir.path / "one.xml", scene);
  write(dir.path / "one.limb.yaml",
        "name: one_link\nnoun: thigh\nscene: one.xml\nbase: pelvis\nroot_joint: root\nlinks:\n"
        "  - {name: thigh, body: r_thigh, joint: r_hip, joint_name: hip, limits: [-0.785, 2.051],\n"
        "     nominal: {length: 0.42672, mass: 17.25, com_fraction: 0.7, radius: 0.0618744}}\n"
        "distal: {body: r_shin, joint: r_knee}\n"
        "paddles:\n  - {body: paddle_thigh, link: thigh, distance: 0.3}\n"
        "start: [0.2]\ngoal: [0.26]\n");
  write(dir.path / "c.yaml", "limb: one.limb.yaml\n");
  run_and_check_sizes(dir.path / "c.yaml", 1, 1);
}

// Four links, four paddles: the three-link leg with a made-up toe segment
// hinged to the foot and a fourth paddle under it. (This limb loses the heel
// paddle while settling; the result says so.)
TEST(LimbSizes, FourLinksOnFourPaddlesRunToAResult) {
  TempDir dir;
  std::string scene = read_text(kModels + "supine_human_three_links.xml");
  scene = replaced(scene, "<geom name=\"r_foot\" class=\"leg_collision\" size=\"0.055 0.045 0.125\" pos=\"0.059 0 0.051\"/>",
                   "<geom name=\"r_foot\" class=\"leg_collision\" size=\"0.055 0.045 0.125\" pos=\"0.059 0 0.051\"/>\n"
                   "            <body name=\"r_toes\" pos=\"0.118 0 0\">\n"
                   "              <joint name=\"r_toe\" type=\"hinge\" axis=\"0 -1 0\" range=\"-0.5 0.5\" limited=\"true\"/>\n"
                   "              <inertial pos=\"0.04 0 0\" mass=\"0.3\" diaginertia=\"0.0002 0.0002 0.0002\"/>\n"
                   "              <geom name=\"r_toes\" class=\"leg_collision\" size=\"0.05 0.04 0.04\" pos=\"0.04 0 0\"/>\n"
                   "            </body>");
  const std::string heel = scene.substr(scene.find("    <body name=\"paddle_heel\""));
  std::string toe = heel.substr(0, heel.find("    </body>\n") + std::string("    </body>\n").size());
  for (const char* part : {"paddle_heel\"", "paddle_heel_x\"", "paddle_heel_z\"", "paddle_heel_pitch\"", "paddle_heel\""}) {
    const auto at = toe.find(part);
    if (at != std::string::npos) toe.replace(at, std::string("paddle_heel").size(), "paddle_toes");
  }
  scene = replaced(scene, "  </worldbody>", toe + "  </worldbody>");
  write(dir.path / "four.xml", scene);
  std::string limb = read_text(kModels + "right_leg_three_links.limb.yaml");
  limb = replaced(limb, "name: right_leg_three_links", "name: four_links");
  limb = replaced(limb, "scene: supine_human_three_links.xml", "scene: four.xml");
  limb = replaced(limb, "    scene_length: 0.118\n",
                  "  - name: toes\n    body: r_toes\n    joint: r_toe\n    joint_name: toe\n    limits: [-0.49, 0.49]\n"
                  "    nominal: {length: 0.08, mass: 0.3, com_fraction: 0.5, radius: 0.04}\n    scene_length: 0.08\n");
  limb = replaced(limb, "start: [0.2, -0.1, -0.1]\ngoal: [0.628, 0.385, 0.385]\n",
                  "  - {body: paddle_toes, link: toes, distance: 0.04, stiffness: 1000, damping: 600}\n"
                  "start: [0.2, -0.1, -0.1, -0.1]\ngoal: [0.3, 0.0, 0.0, 0.0]\n");
  write(dir.path / "four.limb.yaml", limb);
  write(dir.path / "c.yaml", "limb: four.limb.yaml\n");
  const TrialResult r = run_and_check_sizes(dir.path / "c.yaml", 4, 4);
  EXPECT_EQ(r.link_names, (std::vector<std::string>{"thigh", "shank", "foot", "toes"}));
  EXPECT_EQ(r.paddle_names, (std::vector<std::string>{"thigh", "shank", "heel", "toes"}));
}

// The QP in three joint angles: thigh, shank and foot on three paddles.
TEST(ThreeLinkLeg, LiftsGoal1AtThePapersSettings) {
  const TrialResult r = run_and_check_sizes(LIMBMPC_SOURCE_DIR "/configs/leg_three_links.yaml", 3, 3);
  EXPECT_EQ(r.link_names, (std::vector<std::string>{"thigh", "shank", "foot"}));
  EXPECT_TRUE(r.metrics.success) << r.metrics.failure;
  EXPECT_LE(r.metrics.max_slip_cm, 1.5);
}

}  // namespace limb_sizes_test
}  // namespace limbmpc::experiment
