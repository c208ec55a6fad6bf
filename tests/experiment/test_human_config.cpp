// The human section: the default is the paper's ragdoll and today's
// controller model exactly; presets and bodies give de Leva legs and
// generated scenes; h(q) follows the human unless the model says otherwise;
// the dump round-trips and the hash follows the body.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "support/paper_leg.hpp"
#include "experiment/config/config.hpp"
#include "experiment/config/config_dump.hpp"
#include "experiment/config/human.hpp"
#include "experiment/config/scene_source.hpp"
#include "experiment/sweep/sweep.hpp"
#include "limb/anthropometry.hpp"

namespace limbmpc::experiment {
namespace {

std::string hash_of(const Config& c) { return hash_text(config_identity(c)); }

TEST(HumanConfig, DefaultIsThePaperRagdollAndTodaysControllerModel) {
  const Config c = parse_config("", "<defaults>");
  EXPECT_TRUE(c.human.is_paper_ragdoll());
  const limb::LimbParams model = controller_limb(c), paper = testing::paper_leg();
  ASSERT_EQ(model.links.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(model.links[k].name, paper.links[k].name);
    EXPECT_EQ(model.links[k].length, paper.links[k].length);
    EXPECT_EQ(model.links[k].mass, paper.links[k].mass);
    EXPECT_EQ(model.links[k].radius, paper.links[k].radius);
    EXPECT_EQ(model.links[k].com_fraction, paper.links[k].com_fraction);
  }
  // The lower layers' tests use that fixture for the paper's leg: it is the
  // limb file's (contacts and the MPC's joint limits too), so neither can
  // drift from the other.
  ASSERT_EQ(model.contacts.size(), paper.contacts.size());
  for (std::size_t i = 0; i < paper.contacts.size(); ++i) {
    EXPECT_EQ(model.contacts[i].link, paper.contacts[i].link);
    EXPECT_EQ(model.contacts[i].distance, paper.contacts[i].distance);
    EXPECT_EQ(model.contacts[i].stiffness, paper.contacts[i].stiffness);
  }
  EXPECT_EQ(c.controller.mpc.limits.joint, testing::paper_limits().joint);
  EXPECT_EQ(Config{}.controller.mpc.limits.joint, testing::paper_limits().joint);
  EXPECT_EQ(model.gravity_form, paper.gravity_form);
  EXPECT_EQ(model.passive, nullptr);
  EXPECT_EQ(c.model.passive_moments, limb::PassiveModelKind::none);
  // The scene is today's file, byte for byte, named by its digest as before.
  const SceneSource s = scene_source(c);
  EXPECT_FALSE(s.generated());
  std::ifstream in(LIMBMPC_SOURCE_DIR "/models/supine_human.xml", std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  EXPECT_EQ(s.text, bytes.str());
  EXPECT_EQ(s.digest, file_digest(scene_path(c)));
}

TEST(HumanConfig, APresetGivesDeLevasLegToTheController) {
  const Config c = parse_config("human: {preset: female_p05}\n", "f.yaml");
  EXPECT_EQ(c.human.sex, limb::Sex::female);
  EXPECT_DOUBLE_EQ(c.human.stature, 1.52);
  const limb::BodySegments b = limb::de_leva_body(limb::Sex::female, 1.52, 47.5);
  const limb::LimbParams model = controller_limb(c);
  EXPECT_DOUBLE_EQ(model.links[0].length, b.thigh.length);
  EXPECT_DOUBLE_EQ(model.links[0].mass, b.thigh.mass);
  EXPECT_DOUBLE_EQ(model.links[0].com_fraction, b.thigh.com_fraction);
  EXPECT_DOUBLE_EQ(model.links[1].mass, b.shank.mass + b.foot.mass);  // the foot lumped in, as the paper did
  EXPECT_GT(model.links[0].radius, 0.0);
  EXPECT_TRUE(scene_source(c).generated());
  // Model error stays a scale on top of the person's leg.
  const Config scaled = parse_config("human: {preset: female_p05}\nmodel: {mass_scale: 1.15}\n", "f.yaml");
  EXPECT_DOUBLE_EQ(controller_limb(scaled).links[0].mass, 1.15 * b.thigh.mass);
  // leg.links is still an explicit override.
  const Config explicit_leg = parse_config(
      "human: {preset: female_p05}\nleg:\n  links:\n    - {name: thigh, length: 0.4, mass: 9, radius: 0.05}\n"
      "    - {name: shank, length: 0.4, mass: 4, radius: 0.04}\n",
      "f.yaml");
  EXPECT_DOUBLE_EQ(controller_limb(explicit_leg).links[0].mass, 9.0);
}

TEST(HumanConfig, SexStatureAndMassMakeABodyAndOverrideAPreset) {
  const Config c = parse_config("human: {sex: male, stature: 1.9, mass: 120}\n", "b.yaml");
  EXPECT_EQ(c.human.preset, "");
  EXPECT_DOUBLE_EQ(c.human.mass, 120.0);
  const Config heavier = parse_config("human: {preset: male_p50, mass: 100}\n", "b.yaml");
  EXPECT_EQ(heavier.human.preset, "");
  EXPECT_DOUBLE_EQ(heavier.human.stature, 1.755);
  // Restating a preset's own values keeps it that preset (the dump does this).
  const Config same = parse_config("human: {preset: male_p50, sex: male, stature: 1.755, mass: 74.2}\n", "b.yaml");
  EXPECT_EQ(same.human.preset, "male_p50");
}

TEST(HumanConfig, ModelPassiveMomentsFollowTheHumanUnlessGiven) {
  const Config c = parse_config("human: {passive_moments: riener_edrich, passive_scale: 2}\n", "p.yaml");
  EXPECT_EQ(c.model.passive_moments, limb::PassiveModelKind::riener_edrich);
  EXPECT_DOUBLE_EQ(c.model.passive_scale, 2.0);
  EXPECT_NE(controller_limb(c).passive, nullptr);
  const Config without = parse_config(
      "human: {passive_moments: riener_edrich, passive_scale: 2}\nmodel: {passive_moments: none}\n", "p.yaml");
  EXPECT_EQ(controller_limb(without).passive, nullptr);
  const Config other = parse_config("model: {passive_moments: andersen, passive_scale: 0.5}\n", "p.yaml");
  EXPECT_EQ(other.human.passive_moments, limb::PassiveModelKind::none);
  EXPECT_EQ(other.model.passive_moments, limb::PassiveModelKind::andersen);
  EXPECT_DOUBLE_EQ(other.model.passive_scale, 0.5);
}

TEST(HumanConfig, DumpRoundTripsEveryKindOfBody) {
  for (const char* text : {"", "human: {preset: female_p95, passive_moments: andersen}\n",
                           "human: {sex: female, stature: 1.5, mass: 45.5}\nmodel: {passive_moments: riener_edrich}\n",
                           "human: {preset: male_p05, mass: 90, passive_moments: riener_edrich, passive_scale: 2}\n"}) {
    const std::string once = dump_config(parse_config(text, "c.yaml"));
    const std::string twice = dump_config(parse_config(once, "dump.yaml"));
    EXPECT_EQ(once, twice) << text;
  }
}

TEST(HumanConfig, TheHashFollowsTheBodyAndItsPassiveMoments) {
  const std::string ragdoll = hash_of(parse_config("", "c.yaml"));
  const std::string m50 = hash_of(parse_config("human: {preset: male_p50}\n", "c.yaml"));
  const std::string f50 = hash_of(parse_config("human: {preset: female_p50}\n", "c.yaml"));
  const std::string heavy = hash_of(parse_config("human: {preset: male_p50, mass: 74.3}\n", "c.yaml"));
  const std::string stiff = hash_of(parse_config("human: {preset: male_p50, passive_moments: riener_edrich}\n", "c.yaml"));
  EXPECT_EQ(m50, hash_of(parse_config("human: {preset: male_p50}\n", "other.yaml")));
  for (const auto& other : {ragdoll, f50, heavy, stiff}) EXPECT_NE(m50, other);
  // Two bodies that only the generated scene tells apart still hash apart:
  // the same dump but a different scene text.
  Config a = parse_config("human: {preset: male_p50}\n", "c.yaml"), b = a;
  b.human.stature = 1.756;
  EXPECT_NE(scene_source(a).digest, scene_source(b).digest);
  EXPECT_NE(hash_of(a), hash_of(b));
}

TEST(HumanConfig, SweepOverBodiesGivesOneSceneEachAndDistinctHashes) {
  const Sweep s = expand_sweep_text(
      "sweep:\n  goals: [{name: g1, q: [0.628, 0.385]}]\n  variations:\n    - name: body\n      options:\n"
      "        - {name: ragdoll}\n        - {name: f05, set: {human.preset: female_p05}}\n"
      "        - {name: m95, set: {human.preset: male_p95}}\n",
      "s.yaml", {});
  ASSERT_EQ(s.trials.size(), 3u);
  EXPECT_NE(s.trials[0].hash, s.trials[1].hash);
  EXPECT_NE(s.trials[1].hash, s.trials[2].hash);
  EXPECT_NE(scene_source(s.trials[1].config).digest, scene_source(s.trials[2].config).digest);
  EXPECT_NE(s.trials[1].config_text.find("preset: female_p05"), std::string::npos);
}

}  // namespace
}  // namespace limbmpc::experiment
