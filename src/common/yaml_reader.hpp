// Strict reading of YAML configs: every key is known, typed and range-checked,
// and every error names the file, line, column and dotted key.
//
// A Reader wraps one mapping. Reading a key marks it used; done() rejects the
// keys nobody asked for. Nodes added by --set overrides carry no position and
// are reported as coming from "--set".
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace limbmpc::yaml {

// Control characters in the message (keys and values are quoted from the
// input) are written as \xNN: a NUL would cut what() short, and an escape
// sequence would reach the user's terminal.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& message);
};

// Closed or open numeric range for checks; the default accepts any finite number.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;
  bool allow_infinite = false;

  static Range positive() { return {0.0, INFINITY, true, false}; }
  static Range non_negative() { return {0.0, INFINITY}; }
  static Range closed(double lo, double hi) { return {lo, hi}; }
  bool contains(double v) const;
  std::string describe() const;
};

// A YAML scalar as a double: a decimal number (optionally with '+'), or one of
// the YAML 1.2 spellings of infinity and NaN. nullopt for anything else,
// including numbers outside the range of a double. Shared by the config and
// QP readers so that both accept the same spellings.
std::optional<double> parse_number(const std::string& text);

// Loads a file; syntax errors become ConfigError with position.
YAML::Node load_file(const std::string& path);
YAML::Node load_string(const std::string& text, const std::string& name);

// "file:line:col" for a node, or "--set" for one without a position.
std::string location(const YAML::Node& node, const std::string& file);

class Reader {
 public:
  Reader(YAML::Node node, std::string file, std::string path = "");

  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  const YAML::Node& node() const { return node_; }
  bool has(const std::string& key) const;

  // Each reader leaves `value` untouched when the key is absent.
  void read(const std::string& key, double& value, const Range& range = {});
  void read(const std::string& key, int& value, int min = std::numeric_limits<int>::min(),
            int max = std::numeric_limits<int>::max());
  void read(const std::string& key, bool& value);
  void read(const std::string& key, std::string& value);
  // One of a fixed set of words.
  void read_choice(const std::string& key, std::string& value,
                   const std::vector<std::string>& choices);
  // A list of numbers; `size` < 0 accepts any length.
  void read(const std::string& key, std::vector<double>& value, int size = -1,
            const Range& range = {});

  Reader map(const std::string& key);                    // key must be a mapping
  std::vector<Reader> list_of_maps(const std::string& key);
  YAML::Node raw(const std::string& key);                // marks used, no checks

  // Throws for the first key not read. Call after reading everything.
  void done() const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  [[noreturn]] void fail_node(const YAML::Node& at, const std::string& key,
                              const std::string& message) const;
  std::string key_path(const std::string& key) const;

 private:
  YAML::Node child(const std::string& key);
  double to_number(const YAML::Node& n, const std::string& key, const Range& range) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> used_;
};

}  // namespace limbmpc::yaml
