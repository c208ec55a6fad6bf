// The config's keys, each described once: where it lives, its type, range
// and one line of doc (a schema::Key, as a controller's options are), how
// it is reached in a Config, and when a resolved config writes it. From
// this one list config.cpp reads and validates the scalar keys, config_dump
// writes every key (in this order) and `limbmpc schema` prints the key
// table of configs/README.md. The defaults are the Config's own (the
// structs' initialisers and the limb file), never written here.
//
// A structured key (a list whose length is the limb's, the paddles, the
// links, a body) is listed here with its doc and how it is written; its
// section's code in config.cpp reads it, since it is checked against other
// keys (a paddle against the links, a preset against sex, stature, mass).
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "common/schema.hpp"
#include "common/yaml_reader.hpp"
#include "experiment/config.hpp"

namespace limbmpc::experiment {

struct ConfigKey {
  std::string section;  // dotted: "" (top level), "scene", "controller.limits"
  schema::Key key;      // its name within the section, type, range and doc; default from Config{}
  // A scalar key's value in a Config, and setting it.
  std::function<schema::Value(const Config&)> get;
  std::function<void(Config&, const schema::Value&)> set;
  // A choice whose words are known only when the config is read (the controller registry grows at run time).
  std::function<std::vector<std::string>()> choices_now;
  bool quoted = false;           // text written double-quoted
  bool flow = false;             // its section is one line: weights: {alpha: 5e9, beta: 500, gamma: 1}
  bool read_by_section = false;  // its section's code reads it (checked against other keys)
  // Written only when this holds (null: always): the keys added after
  // results were committed appear only when set, so that the configs of
  // those results (their hashes, trial ids) read as they were.
  std::function<bool(const Config&, bool derived)> shown;
  // A structured key writes its own lines, its section's indentation
  // included; its section's code reads it.
  std::function<void(std::ostream&, const Config&, bool derived)> write;
  // The table's default where the Config's is not one (a structured key's,
  // or a body's size: "the preset's"), and a structured key's "accepts".
  std::string default_text, accepts_text;

  std::string path() const { return section.empty() ? key.name : section + "." + key.name; }
  bool structured() const { return static_cast<bool>(write); }
};

// Every key, in the order a resolved config writes them.
const std::vector<ConfigKey>& config_keys();

// paddles[] and leg.links[] (also limb.links[]): sim/limb_fields.hpp's
// descriptions, which a limb file's paddles and links are read with too.
const std::vector<schema::Field<PaddleConfig>>& paddle_keys();
const std::vector<schema::Field<limb::LinkParams>>& link_keys();

// Reads the scalar keys of `section` (exactly that one, not its subsections)
// from `reader`'s mapping into `config`, validated (file:line:col on error).
void read_section_keys(yaml::Reader& reader, const std::string& section, Config& config);

// The config as YAML, every key in order (config_dump.hpp says which
// `derived` writes).
void write_config_keys(std::ostream& out, const Config& config, bool derived);

// The key table (| key | default | accepts | meaning |) of the leg's config.
std::string config_key_table();


}  // namespace limbmpc::experiment
