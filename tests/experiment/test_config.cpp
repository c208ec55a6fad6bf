// Config loading: the paper's defaults, and a corpus of broken configs that
// must each fail with a message naming file, line, column and key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/yaml_reader.hpp"
#include "experiment/config/config.hpp"

namespace limbmpc::experiment {
namespace {

namespace fs = std::filesystem;

TEST(Config, DefaultsAreThePapersLeg) {
  const Config c = parse_config("", "empty.yaml");
  ASSERT_EQ(c.leg.links.size(), 2u);
  EXPECT_EQ(c.leg.links[0].name, "thigh");
  EXPECT_DOUBLE_EQ(c.leg.links[0].mass, 12.3);
  EXPECT_DOUBLE_EQ(c.leg.links[0].length, 0.42672);
  EXPECT_DOUBLE_EQ(c.leg.links[0].radius, 0.0618744);
  EXPECT_DOUBLE_EQ(c.leg.links[1].mass, 4.95);
  EXPECT_DOUBLE_EQ(c.leg.links[1].length, 0.41402);
  EXPECT_DOUBLE_EQ(c.leg.links[1].radius, 0.0476123);
  EXPECT_DOUBLE_EQ(c.leg.gravity, 9.81);
  ASSERT_EQ(c.paddles.size(), 2u);
  EXPECT_DOUBLE_EQ(c.paddles[0].distance, 0.2);
  EXPECT_DOUBLE_EQ(c.paddles[1].distance, 0.198);
  EXPECT_DOUBLE_EQ(c.paddles[0].stiffness, 1000.0);
  EXPECT_EQ(c.model.gravity_form, limb::GravityForm::paper_eq20);
}

TEST(Config, ShippedLegConfigEqualsTheDefaults) {
  const Config c = load_config(LIMBMPC_SOURCE_DIR "/configs/paper_leg.yaml");
  const limb::LimbParams a = controller_limb(c), b = controller_limb(Config{});
  ASSERT_EQ(a.links.size(), b.links.size());
  for (std::size_t k = 0; k < a.links.size(); ++k) {
    EXPECT_DOUBLE_EQ(a.links[k].mass, b.links[k].mass);
    EXPECT_DOUBLE_EQ(a.links[k].length, b.links[k].length);
    EXPECT_DOUBLE_EQ(a.links[k].radius, b.links[k].radius);
  }
}

TEST(Config, ControllerModelScalesTheLeg) {
  const Config c = parse_config(
      "model: {mass_scale: 0.85, length_scale: 1.15, gravity_form: energy_gradient}\n"
      "paddles:\n  - {link: thigh, distance: 0.2, stiffness: 500}\n"
      "  - {link: shank, distance: 0.198, stiffness: 2000}\n",
      "scaled.yaml");
  const limb::LimbParams model = controller_limb(c), world = world_limb(c);
  EXPECT_DOUBLE_EQ(model.links[0].mass, 12.3 * 0.85);
  EXPECT_DOUBLE_EQ(model.links[1].length, 0.41402 * 1.15);
  EXPECT_DOUBLE_EQ(world.links[0].mass, 12.3);
  EXPECT_EQ(model.gravity_form, limb::GravityForm::energy_gradient);
  EXPECT_DOUBLE_EQ(model.contacts[0].stiffness(0, 0), 500.0);
  EXPECT_DOUBLE_EQ(model.contacts[1].stiffness(1, 1), 2000.0);
  EXPECT_DOUBLE_EQ(model.contacts[1].stiffness(0, 1), 0.0);
}

// The controller's links are the limb's: a three-link chain over the
// two-link leg is refused where it is written, not when the world is built.
TEST(Config, AChainOfAnotherLengthThanTheLimbIsRefusedWithItsLine) {
  try {
    parse_config(
        "leg:\n  links:\n"
        "    - {name: upper, length: 0.3, mass: 2.0, radius: 0.04}\n"
        "    - {name: fore, length: 0.25, mass: 1.4, radius: 0.03, com_fraction: 0.43}\n"
        "    - {name: hand, length: 0.1, mass: 0.5, radius: 0.02}\n"
        "paddles:\n  - {link: upper, distance: 0.15}\n  - {link: hand, distance: 0.05}\n",
        "arm.yaml");
    FAIL() << "accepted";
  } catch (const yaml::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("arm.yaml:3:5: leg.links: the right_leg has 2 links"), std::string::npos)
        << e.what();
  }
}

// Each file's first line reads "# expect: <substring of the error>".
TEST(Config, EveryBrokenConfigFailsWithFileLineAndKey) {
  const fs::path dir = fs::path(LIMBMPC_SOURCE_DIR) / "tests/experiment/invalid_configs";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    std::ifstream in(entry.path());
    std::string first;
    std::getline(in, first);
    const std::string marker = "# expect: ";
    ASSERT_EQ(first.rfind(marker, 0), 0u) << entry.path() << " lacks an expect line";
    const std::string expected = first.substr(marker.size());
    ++count;
    try {
      load_config(entry.path().string());
      ADD_FAILURE() << entry.path().filename() << " was accepted";
    } catch (const yaml::ConfigError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(entry.path().string(), 0), 0u)
          << "message does not start with the file name: " << message;
      EXPECT_NE(message.find(expected), std::string::npos)
          << entry.path().filename() << "\n  expected: " << expected << "\n  got:      " << message;
    }
  }
  EXPECT_GE(count, 20);
}

TEST(Config, MissingFileIsAConfigError) {
  EXPECT_THROW(load_config("/nonexistent/limbmpc.yaml"), yaml::ConfigError);
}

}  // namespace
}  // namespace limbmpc::experiment

#include "experiment/config/config_dump.hpp"

namespace limbmpc::experiment {
namespace {

TEST(ConfigDump, RoundTripsEveryKey) {
  const Config c = parse_config(
      "controller: {rate_hz: 2.5, weights: {alpha: 1e9}, solver: nlopt, soft_mode: false}\n"
      "protocol: {goal: [0.4, 0.1], hold_time: 2}\n"
      "paddles:\n  - {link: thigh, distance: 0.25, stiffness: 500, damping: 424}\n"
      "  - {link: shank, distance: 0.15, stiffness: 2000, damping: 849}\n"
      "model: {mass_scale: 0.85}\n",
      "c.yaml");
  const std::string once = dump_config(c);
  const std::string twice = dump_config(parse_config(once, "dump.yaml"));
  EXPECT_EQ(once, twice);
  EXPECT_NE(once.find("solver: nlopt"), std::string::npos);
  EXPECT_NE(once.find("mass_scale: 0.85"), std::string::npos);
  EXPECT_EQ(hash_text(once), hash_text(twice));
  EXPECT_NE(hash_text(once), hash_text(dump_config(Config{})));
}

// Each controller's options, in its own section of `controller`.
std::string config_error(const std::string& text) {
  try {
    parse_config(text, "c.yaml");
  } catch (const yaml::ConfigError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(ControllerOptions, AreReadFromTheSectionNamedAfterTheController) {
  const Config c = parse_config("controller:\n  type: velocity_mpc\n  velocity_mpc:\n    velocity_gain: 12\n", "c.yaml");
  EXPECT_DOUBLE_EQ(c.controller.options_of("velocity_mpc").number("velocity_gain"), 12.0);
  // Every declared option is filled in: the default where the file says nothing.
  const Config d = parse_config("controller: {type: tracking_mpc}\n", "c.yaml");
  EXPECT_DOUBLE_EQ(d.controller.options.at("tracking_mpc").number("velocity_gain"), 9.0);
  // Dumped where it differs from its default, and read back the same.
  const std::string text = dump_config(c);
  EXPECT_NE(text.find("  velocity_mpc:\n    velocity_gain: 12\n"), std::string::npos) << text;
  EXPECT_EQ(dump_config(parse_config(text, "dump.yaml")), text);
}

TEST(ControllerOptions, AnOptionOfAnotherControllerIsRefusedWithItsLine) {
  EXPECT_NE(config_error("controller:\n  type: paper_mpc\n  velocity_mpc:\n    velocity_gain: 12\n")
                .find("c.yaml:3:3: controller.velocity_mpc: options of controller velocity_mpc, which this config "
                      "does not use (controller.type is paper_mpc, controller.settle paper_mpc)"),
            std::string::npos)
      << config_error("controller:\n  type: paper_mpc\n  velocity_mpc:\n    velocity_gain: 12\n");
  // tracking_mpc's section is not velocity_mpc's, though their options share a name.
  EXPECT_NE(config_error("controller: {type: tracking_mpc, velocity_mpc: {velocity_gain: 12}}\n")
                .find("c.yaml:1:34: controller.velocity_mpc: options of controller velocity_mpc"),
            std::string::npos);
  // Via --set too.
  try {
    parse_config("", "<defaults>", {"controller.kinematic.step=0.1"});
    FAIL();
  } catch (const yaml::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--set: controller.kinematic: options of controller kinematic"),
              std::string::npos)
        << e.what();
  }
}

TEST(ControllerOptions, UnknownOrOutOfRangeOptionsAreRefusedWithTheirLine) {
  EXPECT_NE(config_error("controller:\n  type: velocity_mpc\n  velocity_mpc:\n    velocity_gain: -1\n")
                .find("c.yaml:4:20: controller.velocity_mpc.velocity_gain: must be >= 0 (got -1)"),
            std::string::npos);
  EXPECT_NE(config_error("controller:\n  type: velocity_mpc\n  velocity_mpc:\n    gain: 2\n")
                .find("c.yaml:4:5: controller.velocity_mpc.gain: unknown key"),
            std::string::npos);
  EXPECT_NE(config_error("controller: {type: velocity_mpc, velocity_mpc: 3}\n")
                .find("c.yaml:1:48: controller.velocity_mpc: expected a mapping of keys"),
            std::string::npos)
      << config_error("controller: {type: velocity_mpc, velocity_mpc: 3}\n");
  // paper_mpc declares none: any key of its section is unknown.
  EXPECT_NE(config_error("controller: {paper_mpc: {velocity_gain: 9}}\n")
                .find("c.yaml:1:26: controller.paper_mpc.velocity_gain: unknown key"),
            std::string::npos);
}

// velocity_gain was a shared key, per step; every resolved config carries
// it as the fixed line "velocity_gain: 3", which is still read (and means
// nothing). Any other value points to the controller's own option.
TEST(ControllerOptions, TheFormerSharedVelocityGainIsReadOnlyAsTheFixedLine) {
  EXPECT_EQ(config_error("controller: {velocity_gain: 3}\n"), "(accepted)");
  EXPECT_EQ(config_error("controller: {type: velocity_mpc, velocity_gain: 3}\n"), "(accepted)");
  const std::string moved = config_error("controller:\n  type: velocity_mpc\n  velocity_gain: 2\n");
  EXPECT_NE(moved.find("c.yaml:3:18: controller.velocity_gain: is velocity_mpc's and tracking_mpc's own option now, "
                       "in 1/s: write controller.velocity_mpc.velocity_gain"),
            std::string::npos)
      << moved;
}

// Only the options of the controllers a trial uses are its identity, and
// the default config's text (so its hash and every committed trial id) is
// what it was before controllers had options.
TEST(ControllerOptions, OnlyTheOptionsOfTheControllersInUseEnterTheIdentity) {
  const Config base = default_config("right_leg");
  Config other = base;
  mpc::ControllerOptions gains;
  gains.set("velocity_gain", 20.0);
  other.controller.options["velocity_mpc"] = gains;  // velocity_mpc is not in use
  EXPECT_EQ(dump_config(other), dump_config(base));
  EXPECT_EQ(config_identity(other), config_identity(base));
  // In use, it does.
  other.controller.type = "velocity_mpc";
  Config velocity = other;
  velocity.controller.options["velocity_mpc"] = mpc::ControllerOptions{};
  EXPECT_NE(hash_text(config_identity(other)), hash_text(config_identity(velocity)));
  // As the settling controller too.
  other.controller.type = "paper_mpc";
  other.controller.settle = "velocity_mpc";
  Config settle_default = other;
  settle_default.controller.options.erase("velocity_mpc");
  EXPECT_NE(dump_config(other), dump_config(settle_default));
  EXPECT_NE(dump_config(settle_default), dump_config(base));  // the settling controller is named
  // The default's controller section as it always was.
  EXPECT_NE(dump_config(base).find("  geometric_stiffness: false\n  velocity_gain: 3\n  infeasible_streak: 45\n"),
            std::string::npos);
  // velocity_mpc at its default gain writes what it wrote before the option was its own.
  Config v = parse_config("controller: {type: velocity_mpc}\n", "v.yaml");
  EXPECT_NE(dump_config(v).find("  velocity_gain: 3\n  infeasible_streak: 45\n"), std::string::npos);
}

TEST(ControllerOptions, TheSettlingControllerIsConfigurable) {
  const Config c = parse_config("controller:\n  settle: velocity_mpc\n  velocity_mpc: {velocity_gain: 6}\n", "c.yaml");
  EXPECT_EQ(c.controller.settle, "velocity_mpc");
  EXPECT_EQ(c.controller.type, "paper_mpc");
  EXPECT_DOUBLE_EQ(c.controller.options_of("velocity_mpc").number("velocity_gain"), 6.0);
  const std::string text = dump_config(c);
  EXPECT_NE(text.find("  settle: \"velocity_mpc\"\n  velocity_mpc:\n    velocity_gain: 6\n"), std::string::npos)
      << text;
  EXPECT_EQ(dump_config(parse_config(text, "dump.yaml")), text);
  EXPECT_EQ(Config{}.controller.settle, "paper_mpc");
  EXPECT_NE(config_error("controller: {settle: pid}\n").find("c.yaml:1:22: controller.settle: must be one of"),
            std::string::npos);
}

TEST(ConfigOverrides, SetChangesAnyKeyWithTheSameValidation) {
  const Config c = parse_config("", "<defaults>", {"protocol.goal=[0.5,0.1]", "model.mass_scale=1.15"});
  EXPECT_DOUBLE_EQ(c.protocol.goal[0], 0.5);
  EXPECT_DOUBLE_EQ(c.model.mass_scale, 1.15);
  try {
    parse_config("", "<defaults>", {"model.mass_scale=-1"});
    FAIL();
  } catch (const yaml::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--set: model.mass_scale: must be > 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_config("", "<defaults>", {"nonsense"}), yaml::ConfigError);
  EXPECT_THROW(parse_config("", "<defaults>", {"paddles[3].stiffness=5"}), yaml::ConfigError);
  // Indices are read strictly: std::stoi threw std::out_of_range / std::invalid_argument here.
  for (const char* bad : {"paddles[99999999999].stiffness=5", "paddles[x].stiffness=5", "paddles[-1].stiffness=5",
                          "paddles[].stiffness=5", "paddles[ 1].stiffness=5"}) {
    try {
      parse_config("", "<defaults>", {bad});
      ADD_FAILURE() << bad << " accepted";
    } catch (const yaml::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("is not a list index"), std::string::npos) << e.what();
    }
  }
  // A list the file does not have comes from the defaults.
  const Config k = parse_config("", "<defaults>", {"paddles[1].stiffness=500"});
  EXPECT_DOUBLE_EQ(k.paddles[1].stiffness, 500.0);
  EXPECT_DOUBLE_EQ(k.paddles[0].stiffness, 1000.0);
  EXPECT_DOUBLE_EQ(k.paddles[1].distance, 0.198);
}

// --with: a config file's leaves laid over another config, before --set.
TEST(ConfigOverrides, WithLaysAFilesKeysOverTheBaseAndItsErrorsNameIt) {
  const std::vector<std::string> beyond = overrides_from_file(LIMBMPC_SOURCE_DIR "/configs/beyond_paper.yaml");
  const Config c = parse_config("protocol: {goal: [0.5, 0.1]}\ncontroller: {rate_hz: 2.5}\n", "base.yaml", beyond);
  EXPECT_EQ(c.controller.type, "tracking_mpc");
  EXPECT_DOUBLE_EQ(c.controller.options_of("tracking_mpc").number("velocity_gain"), 9.0);
  EXPECT_EQ(c.protocol.path, "planned");
  EXPECT_TRUE(c.protocol.skip_unreachable);
  EXPECT_DOUBLE_EQ(c.protocol.goal[0], 0.5);         // the base's keys the file does not name stay
  EXPECT_DOUBLE_EQ(c.controller.rate_hz, 2.5);
  // Later overrides win, and lists are laid over whole.
  std::vector<std::string> o = beyond;
  o.push_back("controller.tracking_mpc.velocity_gain=5");
  EXPECT_DOUBLE_EQ(parse_config("", "<defaults>", o).controller.options_of("tracking_mpc").number("velocity_gain"), 5.0);

  const fs::path dir = fs::temp_directory_path() / "limbmpc_with_test";
  fs::create_directories(dir);
  auto write = [&](const char* name, const char* text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  const std::string lists = write("lists.yaml", "protocol:\n  goal: [0.3, -0.2]\nscene: {noslip_iterations: 2}\n");
  const Config l = parse_config("", "<defaults>", overrides_from_file(lists));
  EXPECT_DOUBLE_EQ(l.protocol.goal[1], -0.2);
  EXPECT_EQ(l.scene.noslip_iterations, 2);
  const std::string bad = write("bad.yaml", "controller:\n  type: tracking_mpc\n  tracking_mpc:\n    velocity_gain: fast\n");
  try {
    overrides_from_file(bad);
    FAIL();
  } catch (const yaml::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:4:20: controller.tracking_mpc.velocity_gain"), std::string::npos) << e.what();
  }
  const std::string sweep = write("sweep.yaml", "sweep:\n  goals: [[0.3, 0.1]]\n");
  try {
    overrides_from_file(sweep);
    FAIL();
  } catch (const yaml::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("sweep.yaml:2:3: sweep"), std::string::npos) << e.what();
  }
  // A section with no value says nothing (it used to replace the other
  // config's section with null, resetting it to the defaults).
  const std::string empty = write("empty.yaml", "model:\n  # mass_scale: 2\ncontroller: {tracking_mpc: ~}\n");
  const Config kept = parse_config("model: {mass_scale: 1.15}\ncontroller: {type: tracking_mpc, tracking_mpc: {velocity_gain: 4}}\n",
                                   "base.yaml",
                                   overrides_from_file(empty));
  EXPECT_DOUBLE_EQ(kept.model.mass_scale, 1.15);
  EXPECT_DOUBLE_EQ(kept.controller.options_of("tracking_mpc").number("velocity_gain"), 4.0);
  // A scene file named relative to the laid-over file is found beside it.
  fs::copy_file(LIMBMPC_SOURCE_DIR "/models/supine_human.xml", dir / "scene.xml", fs::copy_options::overwrite_existing);
  const std::string scene = write("scene.yaml", "scene: {model: scene.xml}\n");
  EXPECT_EQ(fs::path(parse_config("", "<defaults>", overrides_from_file(scene)).scene.model), dir / "scene.xml");
  // A file that sets only the start (its own goal would be no movement) is
  // accepted: the config it is laid over gives the goal.
  const std::string start = write("start.yaml", "protocol: {start: [0.628, 0.385]}\n");
  EXPECT_NO_THROW(overrides_from_file(start));
  std::vector<std::string> lower = overrides_from_file(start);
  lower.push_back("protocol.goal=[0.2,-0.1]");
  EXPECT_DOUBLE_EQ(parse_config("", "<defaults>", lower).protocol.goal[0], 0.2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace limbmpc::experiment
