// `limbmpc scene` writes the exact MJCF a trial would simulate; `limbmpc
// model` prints the controller's h(q) and dh/dq for the configured person.
#include <gtest/gtest.h>

#include "common/json.hpp"
#include "experiment/config/config.hpp"
#include "experiment/config/scene_source.hpp"
#include "limb/limb_model.hpp"
#include "support/run_command.hpp"

namespace limbmpc {
namespace {

using testing::read_text;
using testing::run_limbmpc;
using testing::TempDir;

TEST(CliScene, DefaultIsTodaysSceneFileByteForByte) {
  TempDir dir;
  const auto r = run_limbmpc("scene --out " + (dir.path() / "scene.xml").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(dir.path() / "scene.xml"), read_text(LIMBMPC_SOURCE_DIR "/models/supine_human.xml"));
}

TEST(CliScene, WritesTheGeneratedSceneATrialWouldSimulate) {
  TempDir dir;
  const auto out = dir.path() / "f05.xml";
  const auto r = run_limbmpc("scene --set human.preset=female_p05 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const experiment::Config config = experiment::parse_config("human: {preset: female_p05}\n", "c.yaml");
  EXPECT_EQ(read_text(out), experiment::scene_source(config).text);
  // The file compiles as it is.
  EXPECT_NO_THROW(sim::Scene::load(out.string()));
}

TEST(CliScene, BadBodyExitsTwoAndWritesNothing) {
  TempDir dir;
  const auto out = dir.path() / "bad.xml";
  const auto r = run_limbmpc("scene --set human.mass=300 --set human.sex=male --set human.stature=1.8 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--set: human.mass: must be in [35, 160]"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliModel, PrintsHAndDhDqOfThePersonsPassiveMoments) {
  const auto none = run_limbmpc("model --q 0.2,-0.1");
  ASSERT_EQ(none.exit_code, 0) << none.err;
  EXPECT_EQ(Json::parse(none.out)["dh_dq"][0][0].get<double>(), 0.0);
  const auto r = run_limbmpc("model --q 0.2,-0.1 --set human.preset=male_p50 --set human.passive_moments=riener_edrich");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json json = Json::parse(r.out);
  const limb::LimbModel model(experiment::controller_limb(experiment::parse_config(
      "human: {preset: male_p50, passive_moments: riener_edrich}\n", "c.yaml")));
  limb::JointVector q(2);
  q << 0.2, -0.1;
  EXPECT_EQ(json["h"][0].get<double>(), model.passive(q)[0]);
  EXPECT_EQ(json["dh_dq"][1][0].get<double>(), model.passive_jacobian(q)(1, 0));
  EXPECT_NE(json["h"][0].get<double>(), 0.0);
  EXPECT_TRUE(json["parameters"]["passive"].get<bool>());
}

}  // namespace
}  // namespace limbmpc
