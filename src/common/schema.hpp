// One description per setting: its name, type, default, range and one line
// of doc. A description reads and validates the setting (through a
// yaml::Reader, so errors name file:line:col and the dotted key), writes it
// back as the resolved config does, and makes its row of a key table. A
// controller's options (mpc/limb_controller.hpp) are settings of this kind;
// so are the config's own keys that experiment/config_schema.cpp lists.
#pragma once

#include <map>
#include <string>
#include <variant>
#include <vector>

#include "common/yaml_reader.hpp"

namespace limbmpc::schema {

// A setting's value: a number, a whole number, true/false or a word.
using Value = std::variant<double, long long, bool, std::string>;

enum class Type { number, integer, boolean, choice, text };

struct Key {
  std::string name;            // within its section ("velocity_gain")
  Type type = Type::number;
  Value default_value = 0.0;   // of the type's alternative (double, long long, bool, string)
  yaml::Range range;           // number: the values accepted; integer: [min, max] (closed)
  std::vector<std::string> choices;  // choice: the words accepted
  std::string doc;             // one line, unit first ("1/s: ...")
};

// Builders, so that a description reads as one line.
Key number(std::string name, double default_value, yaml::Range range, std::string doc);
Key integer(std::string name, long long default_value, long long min, long long max, std::string doc);
Key boolean(std::string name, bool default_value, std::string doc);
Key choice(std::string name, std::string default_value, std::vector<std::string> choices, std::string doc);
Key text(std::string name, std::string default_value, std::string doc);

// Reads `key` from the reader's mapping into `value`, validated; leaves it
// untouched when the key is absent (or null). Throws yaml::ConfigError.
void read(yaml::Reader& reader, const Key& key, Value& value);

// The value as a resolved config writes it: numbers as the shortest decimal
// that reads back exactly (.inf, -.inf, .nan), true/false, words as they are.
std::string yaml_text(const Value& value);

// What the key accepts, for tables and messages: "number > 0",
// "whole number in [1, 1000000]", "true or false", "one of a, b".
std::string accepts(const Key& key);

// A key table in Markdown (| key | default | accepts | meaning |), each key
// named `prefix` + its name; markdown_rows is the same without the header.
std::string markdown_table(const std::vector<Key>& keys, const std::string& prefix);
std::string markdown_rows(const std::vector<Key>& keys, const std::string& prefix);

// The values of a set of keys, by name.
class Values {
 public:
  Values() = default;
  // Every key at its default.
  explicit Values(const std::vector<Key>& keys);

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  // Throw std::invalid_argument for a name not held or of another type.
  double number(const std::string& name) const;
  long long integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  const std::string& word(const std::string& name) const;
  const Value& at(const std::string& name) const;

  void set(const std::string& name, Value value) { values_[name] = std::move(value); }
  const std::map<std::string, Value>& all() const { return values_; }
  bool operator==(const Values& other) const { return values_ == other.values_; }

 private:
  std::map<std::string, Value> values_;
};

}  // namespace limbmpc::schema
