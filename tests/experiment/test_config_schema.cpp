// The config schema (experiment/config/config_schema.cpp) is what the reader reads,
// validates and writes: every scalar key it describes, set to another valid
// value, is read into the Config, written to config.yaml and read back; a
// value outside its described range is refused naming the key.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "common/yaml_reader.hpp"
#include "experiment/config/config.hpp"
#include "experiment/config/config_dump.hpp"
#include "experiment/config/config_schema.hpp"

namespace limbmpc::experiment {
namespace {

// Keys that mean something only together with another (the model knows the
// tissue only when the person has some; a filter's settings, a tissue's
// scale are written only when there is one, since they change nothing else).
std::vector<std::string> companions(const std::string& path) {
  if (path == "model.tissue" || path == "human.tissue_scale") return {"human.tissue=relaxed"};
  if (path == "sensing.angle_filter_hz") return {"sensing.angle_filter=lowpass"};
  if (path == "sensing.kalman_process_noise") return {"sensing.angle_filter=kalman"};
  return {};
}

bool generic(const ConfigKey& k) { return !k.structured() && !k.read_by_section; }

// Another valid value of the key, as YAML text.
std::string other_value(const ConfigKey& k) {
  const schema::Key& key = k.key;
  switch (key.type) {
    case schema::Type::number: {
      const double d = std::get<double>(key.default_value);
      for (const double v : {d * 1.5, d + 1.0, d * 0.5, key.range.min + 0.5 * (key.range.max - key.range.min)})
        if (v != d && std::isfinite(v) && key.range.contains(v)) return schema::yaml_text(schema::Value(v));
      break;
    }
    case schema::Type::integer: {
      const long long d = std::get<long long>(key.default_value);
      return std::to_string(key.range.contains(static_cast<double>(d + 1)) ? d + 1 : d - 1);
    }
    case schema::Type::boolean: return std::get<bool>(key.default_value) ? "false" : "true";
    case schema::Type::choice: {
      const std::vector<std::string> choices = k.choices_now ? k.choices_now() : key.choices;
      for (const std::string& c : choices)
        if (c != std::get<std::string>(key.default_value)) return c;
      break;
    }
    case schema::Type::text: return "";
  }
  ADD_FAILURE() << k.path() << ": no other valid value";
  return "";
}

TEST(ConfigSchema, EveryKeyHasADocAndOnePath) {
  std::set<std::string> paths;
  for (const ConfigKey& k : config_keys()) {
    EXPECT_FALSE(k.key.doc.empty()) << k.path();
    EXPECT_TRUE(paths.insert(k.path()).second) << k.path() << " is described twice";
    if (k.structured()) {
      EXPECT_FALSE(k.accepts_text.empty()) << k.path();
    }
  }
  for (const auto& k : paddle_keys()) EXPECT_FALSE(k.key.doc.empty()) << k.key.name;
  for (const auto& k : link_keys()) EXPECT_FALSE(k.key.doc.empty()) << k.key.name;
}

TEST(ConfigSchema, TheDefaultsAreTheConfigsOwn) {
  const Config defaults = parse_config("", "empty.yaml");
  for (const ConfigKey& k : config_keys()) {
    if (k.get) {
      EXPECT_EQ(k.get(defaults), k.key.default_value) << k.path();
    }
  }
}

TEST(ConfigSchema, EveryScalarKeyIsReadWrittenAndReadBack) {
  int checked = 0;
  for (const ConfigKey& k : config_keys()) {
    if (!generic(k) || k.key.type == schema::Type::text) continue;
    const std::string text = other_value(k);
    std::vector<std::string> sets = companions(k.path());
    sets.push_back(k.path() + "=" + text);
    SCOPED_TRACE(k.path() + "=" + text);
    Config c;
    ASSERT_NO_THROW(c = parse_config("", "t.yaml", sets));
    EXPECT_NE(k.get(c), k.key.default_value);
    const std::string dumped = dump_config(c);
    // The key is written under its own name, with the value read.
    EXPECT_NE(dumped.find(k.key.name + ": "), std::string::npos) << dumped;
    const Config again = parse_config(dumped, "config.yaml");
    EXPECT_EQ(k.get(again), k.get(c));
    EXPECT_EQ(dump_config(again), dumped);
    ++checked;
  }
  EXPECT_GT(checked, 40);
}

TEST(ConfigSchema, AValueOutsideTheDescribedRangeIsRefusedNamingTheKey) {
  int checked = 0;
  for (const ConfigKey& k : config_keys()) {
    if (!generic(k)) continue;
    std::string bad;
    const yaml::Range& r = k.key.range;
    if (k.key.type == schema::Type::number) {
      if (std::isfinite(r.min)) bad = schema::yaml_text(schema::Value(r.min_open ? r.min : r.min - 1.0));
      else if (std::isfinite(r.max)) bad = schema::yaml_text(schema::Value(r.max + 1.0));
    } else if (k.key.type == schema::Type::integer) {
      bad = std::to_string(static_cast<long long>(r.max) + 1);
    } else if (k.key.type == schema::Type::choice) {
      bad = "no_such_choice";
    } else if (k.key.type == schema::Type::boolean) {
      bad = "maybe";
    }
    if (bad.empty()) continue;
    SCOPED_TRACE(k.path() + "=" + bad);
    try {
      parse_config("", "t.yaml", {k.path() + "=" + bad});
      ADD_FAILURE() << "accepted";
    } catch (const yaml::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(k.key.name), std::string::npos) << e.what();
    }
    ++checked;
  }
  EXPECT_GT(checked, 40);
}

TEST(ConfigSchema, PaddleAndLinkItemsAreReadFromTheirKeys) {
  const Config c = parse_config(
      "leg:\n  links:\n    - {name: thigh, length: 0.4, mass: 10, radius: 0.05, com_fraction: 0.4}\n"
      "    - {name: shank, length: 0.4, mass: 4, radius: 0.04, com_fraction: 0.45}\n"
      "paddles:\n  - {link: thigh, distance: 0.2, stiffness: 900, damping: 500, radius: 0.06, label: knee_side}\n"
      "  - {link: shank, distance: 0.19, stiffness: 1100, damping: 550, pitch_stiffness: 5}\n",
      "items.yaml");
  EXPECT_DOUBLE_EQ(c.leg.links[0].com_fraction, 0.4);
  EXPECT_DOUBLE_EQ(c.paddles[0].radius, 0.06);
  EXPECT_EQ(c.paddles[0].label, "knee_side");
  EXPECT_DOUBLE_EQ(c.paddles[1].pitch_stiffness, 5.0);
  EXPECT_TRUE(std::isnan(c.paddles[1].radius));
  // And written back as read.
  EXPECT_EQ(dump_config(parse_config(dump_config(c), "config.yaml")), dump_config(c));
  // An item key outside its range names the key.
  try {
    parse_config("paddles:\n  - {link: thigh, distance: 0.2, pitch_stiffness: 2000}\n  - {link: shank, distance: 0.2}\n",
                 "bad.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const yaml::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:2:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("pitch_stiffness"), std::string::npos) << e.what();
  }
}

TEST(ConfigSchema, TheKeyTableHasARowPerKey) {
  const std::string table = config_key_table();
  for (const ConfigKey& k : config_keys()) EXPECT_NE(table.find("| `" + k.path() + "` |"), std::string::npos) << k.path();
  for (const auto& k : paddle_keys()) EXPECT_NE(table.find("| `paddles[]." + k.key.name + "` |"), std::string::npos);
  for (const auto& k : link_keys()) EXPECT_NE(table.find("| `leg.links[]." + k.key.name + "` |"), std::string::npos);
}

}  // namespace
}  // namespace limbmpc::experiment
