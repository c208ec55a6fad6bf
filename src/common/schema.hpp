// One description per setting: its name, type, default, range and one line
// of doc. A description reads and validates the setting (through a
// yaml::Reader, so errors name file:line:col and the dotted key), writes it
// back as the resolved config does, and makes its row of a key table. A
// controller's options (mpc/limb_controller.hpp) are settings of this kind;
// so are the config's own keys that experiment/config_schema.cpp lists.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <type_traits>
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

// Text for a Markdown table cell (a '|' escaped: it would end the cell).
std::string cell(const std::string& text);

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

// A YAML double-quoted string: backslash escapes for quotes, backslashes and
// control characters, so that any name reads back as itself.
std::string quoted(const std::string& text);

// A C++ value as a Value (numbers as double, whole numbers as long long),
// and back.
template <typename T>
Value to_value(const T& v) {
  if constexpr (std::is_same_v<T, bool>) return v;
  else if constexpr (std::is_floating_point_v<T>) return static_cast<double>(v);
  else if constexpr (std::is_integral_v<T>) return static_cast<long long>(v);
  else return std::string(v);
}
template <typename T>
T from_value(const Value& v) {
  if constexpr (std::is_same_v<T, bool>) return std::get<bool>(v);
  else if constexpr (std::is_floating_point_v<T>) return std::get<double>(v);
  else if constexpr (std::is_integral_v<T>) return static_cast<T>(std::get<long long>(v));
  else return std::get<std::string>(v);
}

// A key of each item of a list (a paddle, a link): its description and the
// member of the item it is.
template <typename Item>
struct Field {
  Key key;
  std::function<Value(const Item&)> get;
  std::function<void(Item&, const Value&)> set;
  std::string default_text;  // for tables, where the item's own default is not one ("required")
  bool quoted = false;       // text written double-quoted
  // Written only when this holds (null: always): where it says something.
  std::function<bool(const Item&)> shown;
};

template <typename Item, typename T>
Field<Item> field(Key key, T Item::*member, std::string default_text = "") {
  Field<Item> f;
  f.key = std::move(key);
  f.get = [member](const Item& item) { return to_value(item.*member); };
  f.set = [member](Item& item, const Value& v) { item.*member = from_value<T>(v); };
  f.default_text = std::move(default_text);
  return f;
}

// Reads every field of an item from the reader's mapping (but those in
// `skip`), validated; absent ones keep the item's value.
template <typename Item>
void read_fields(yaml::Reader& reader, const std::vector<Field<Item>>& fields, Item& item,
                 const std::vector<std::string>& skip = {}) {
  for (const Field<Item>& f : fields) {
    bool skipped = false;
    for (const std::string& s : skip) skipped = skipped || s == f.key.name;
    if (skipped) continue;
    Value v = f.get(item);
    read(reader, f.key, v);
    f.set(item, v);
  }
}

// The item as a YAML flow mapping, {link: "thigh", distance: 0.2, ...}.
template <typename Item>
std::string flow_text(const std::vector<Field<Item>>& fields, const Item& item) {
  std::string out;
  for (const Field<Item>& f : fields) {
    if (f.shown && !f.shown(item)) continue;
    const std::string text = yaml_text(f.get(item));
    out += (out.empty() ? "{" : ", ") + f.key.name + ": " + (f.quoted ? quoted(text) : text);
  }
  return out + "}";
}

// Every field's default as the item's own.
template <typename Item>
std::vector<Field<Item>> with_defaults(std::vector<Field<Item>> fields, const Item& defaults = Item{}) {
  for (Field<Item>& f : fields) f.key.default_value = f.get(defaults);
  return fields;
}

}  // namespace limbmpc::schema
