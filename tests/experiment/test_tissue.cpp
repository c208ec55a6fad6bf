// Soft tissue under the paddles (issue 22): the scene's sprung faces give
// the configured stiffness when a paddle presses a link, the controller's
// model takes the series stiffness when told, and bad tissue input is
// refused.
#include <gtest/gtest.h>

#include <cmath>

#include "experiment/config/config.hpp"
#include "experiment/protocol/placement.hpp"
#include "experiment/config/scene_source.hpp"
#include "experiment/config/tissue.hpp"
#include "experiment/protocol/trial.hpp"
#include "experiment/protocol/world_setup.hpp"
#include "sim/world.hpp"

namespace limbmpc::experiment {
namespace {

struct Press {
  double normal_force;  // N the tissue carries along the face normal
  double depth;         // m: the paddle's distance from the link's axis along the link's normal
};

// Paddle `i` holding the limb at rest under gravity g: the force along the
// paddle face's normal and how far, along it, the paddle's body (the robot's
// end, under the tissue) is from the link's joint. Changing g changes the force; the change of that distance is
// the indentation (the tissue's and the contact's, in series).
Press press(const Config& config, const sim::Scene& scene, double g, int i) {
  sim::WorldConfig wc = world_config(config);
  wc.gravity = g;
  sim::World world(scene, wc);
  world.set_limb_pose(limb::joint_vector(config.protocol.start));
  place_paddles(world);
  sim::Measurement r;
  const int link = world.config().paddle_link[i];
  const int body = scene.ids().links[link];
  Press sum{0.0, 0.0};
  (void)link;
  const int settle = 4000, average = 500;
  for (int k = 0; k < settle + average; ++k) {
    world.step(&r);
    if (k < settle) continue;
    // The paddle face's normal, toward the paddle: the axis the tissue acts along
    // (the free paddle hinge turns the face to the limb's surface under it).
    const mjtNum* rot = world.data()->xmat + 9 * scene.ids().paddles[i].body;
    const limb::Vec2 down(-rot[2], -rot[8]);
    const limb::Vec2 joint(world.data()->xpos[3 * body], world.data()->xpos[3 * body + 2]);
    // The force the tissue carries: the contact's normal force and the sprung
    // face's own weight along its axis (a 0.2 kg plate; it scales with g too).
    sum.normal_force += (-r.paddles[i].force.dot(down) - sim::kTissueFaceMass * g * down.y()) / average;
    sum.depth += (r.paddles[i].position - joint).dot(down) / average;
  }
  return sum;
}

void expect_configured_stiffness(const std::string& text) {
  const Config config = parse_config(text, "tissue.yaml");
  const sim::Scene scene = load_scene(config);
  const std::vector<sim::TissueSpring> springs = tissue_springs(
      config.human.tissue, config.human.tissue_scale, [&] {
        std::vector<std::string> links;
        for (const auto& p : config.paddles) links.push_back(p.link);
        return links;
      }());
  for (int i = 0; i < static_cast<int>(config.paddles.size()); ++i) {
    // Three loads over the working range: 0.5, 1 and 1.5 times the limb's weight on it.
    const Press low = press(config, scene, 0.5 * 9.81, i), mid = press(config, scene, 9.81, i),
                high = press(config, scene, 1.5 * 9.81, i);
    const double k = springs[i].stiffness;
    const double k_low = (mid.normal_force - low.normal_force) / (low.depth - mid.depth);
    const double k_high = (high.normal_force - mid.normal_force) / (mid.depth - high.depth);
    EXPECT_NEAR(k_low / k, 1.0, 0.05) << text << "paddle " << i << ": " << k_low << " N/m against " << k;
    EXPECT_NEAR(k_high / k, 1.0, 0.05) << text << "paddle " << i << ": " << k_high << " N/m against " << k;
    ::testing::Test::RecordProperty(config.paddles[i].link + "_ratio", std::to_string(0.5 * (k_low + k_high) / k));
  }
}

TEST(Tissue, APaddlePressingTheLegFeelsTheConfiguredStiffness) {
  expect_configured_stiffness("human: {tissue: relaxed}\n");
}
TEST(Tissue, TensedTissueOnTheLeg) { expect_configured_stiffness("human: {tissue: tensed}\n"); }
TEST(Tissue, APaddlePressingTheArmFeelsTheConfiguredStiffness) {
  expect_configured_stiffness("limb: right_arm\nhuman: {tissue: relaxed}\n");
}

TEST(Tissue, TheFiguresFollowThePublications) {
  const std::vector<sim::TissueSpring> relaxed = tissue_springs(TissueState::relaxed, 1.0, {"thigh", "shank"});
  const std::vector<sim::TissueSpring> tensed = tissue_springs(TissueState::tensed, 1.0, {"thigh", "shank"});
  EXPECT_DOUBLE_EQ(relaxed[1].stiffness / relaxed[0].stiffness, 1.5);  // shank 1.5 x thigh
  EXPECT_DOUBLE_EQ(tensed[0].stiffness / relaxed[0].stiffness, 2.0);   // tensed 2 x relaxed
  EXPECT_DOUBLE_EQ(tissue_springs(TissueState::relaxed, 1.0, {"upper_arm"})[0].stiffness, 4500.0);
  EXPECT_TRUE(tissue_springs(TissueState::none, 1.0, {"thigh"}).empty());
  EXPECT_DOUBLE_EQ(series_stiffness(1000.0, 3000.0), 750.0);
}

// model.tissue: the controller's K is the series stiffness; without it the paddle's.
TEST(Tissue, TheModelKnowsTheTissueOnlyWhenTold) {
  const Config knows = parse_config("human: {tissue: relaxed}\nmodel: {tissue: true}\n", "t.yaml");
  const Config not_told = parse_config("human: {tissue: relaxed}\n", "t.yaml");
  EXPECT_NEAR(controller_limb(knows).contacts[0].stiffness(0, 0), 750.0, 1e-9);
  EXPECT_NEAR(controller_limb(knows).contacts[1].stiffness(1, 1), 1000.0 * 4500.0 / 5500.0, 1e-9);
  EXPECT_DOUBLE_EQ(controller_limb(not_told).contacts[0].stiffness(0, 0), 1000.0);
}

// With no tissue the scene is the file's bytes; with it, a sprung face per paddle.
TEST(Tissue, TheSceneHasASprungFaceUnderEachPaddle) {
  const SceneSource none = scene_source(parse_config("", "t.yaml"));
  const SceneSource soft = scene_source(parse_config("human: {tissue: relaxed}\n", "t.yaml"));
  EXPECT_FALSE(none.generated());
  EXPECT_EQ(none.text.find("_tissue"), std::string::npos);
  EXPECT_NE(soft.text.find("paddle_thigh_tissue"), std::string::npos);
  EXPECT_NE(soft.text.find("paddle_shank_tissue"), std::string::npos);
  EXPECT_NE(none.digest, soft.digest);
  const sim::Scene scene = load_scene(soft);
  const mjModel* m = scene.model();
  const int j = mj_name2id(m, mjOBJ_JOINT, "paddle_thigh_tissue");
  ASSERT_GE(j, 0);
  EXPECT_DOUBLE_EQ(m->jnt_stiffness[j], 3000.0);
}

// A trial on relaxed tissue runs end to end (Goal 2, short holds).
TEST(Tissue, ATrialOnRelaxedTissue) {
  const Config config = parse_config("human: {tissue: relaxed}\nprotocol: {goal: [0.4, 0.1], hold_time: 1}\n", "t.yaml");
  const TrialResult r = run_trial(load_scene(config), config);
  EXPECT_TRUE(r.metrics.success) << r.metrics.failure;
  RecordProperty("max_force", std::to_string(r.metrics.max_force));
}

}  // namespace
}  // namespace limbmpc::experiment
