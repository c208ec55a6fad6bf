#include "common/schema.hpp"

#include <climits>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/number_format.hpp"

namespace limbmpc::schema {
namespace {

// The integer limits of a range, clamped to int (what yaml::Reader reads).
int int_limit(double v) {
  if (!(v > INT_MIN)) return INT_MIN;
  if (!(v < INT_MAX)) return INT_MAX;
  return static_cast<int>(v);
}

std::string word_list(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

}  // namespace

std::string cell(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

Key number(std::string name, double default_value, yaml::Range range, std::string doc) {
  return {std::move(name), Type::number, default_value, range, {}, std::move(doc)};
}
Key integer(std::string name, long long default_value, long long min, long long max, std::string doc) {
  return {std::move(name), Type::integer, default_value,
          yaml::Range::closed(static_cast<double>(min), static_cast<double>(max)), {}, std::move(doc)};
}
Key boolean(std::string name, bool default_value, std::string doc) {
  return {std::move(name), Type::boolean, default_value, {}, {}, std::move(doc)};
}
Key choice(std::string name, std::string default_value, std::vector<std::string> choices, std::string doc) {
  return {std::move(name), Type::choice, std::move(default_value), {}, std::move(choices), std::move(doc)};
}
Key text(std::string name, std::string default_value, std::string doc) {
  return {std::move(name), Type::text, std::move(default_value), {}, {}, std::move(doc)};
}

void read(yaml::Reader& reader, const Key& key, Value& value) {
  switch (key.type) {
    case Type::number: {
      double v = std::holds_alternative<double>(value) ? std::get<double>(value) : 0.0;
      reader.read(key.name, v, key.range);
      value = v;
      return;
    }
    case Type::integer: {
      int v = std::holds_alternative<long long>(value) ? static_cast<int>(std::get<long long>(value)) : 0;
      reader.read(key.name, v, int_limit(key.range.min), int_limit(key.range.max));
      value = static_cast<long long>(v);
      return;
    }
    case Type::boolean: {
      bool v = std::holds_alternative<bool>(value) && std::get<bool>(value);
      reader.read(key.name, v);
      value = v;
      return;
    }
    case Type::choice: {
      std::string v = std::holds_alternative<std::string>(value) ? std::get<std::string>(value) : "";
      reader.read_choice(key.name, v, key.choices);
      value = v;
      return;
    }
    case Type::text: {
      std::string v = std::holds_alternative<std::string>(value) ? std::get<std::string>(value) : "";
      reader.read(key.name, v);
      value = v;
      return;
    }
  }
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned char>(c));
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string yaml_text(const Value& value) {
  if (const auto* d = std::get_if<double>(&value)) {
    if (std::isinf(*d)) return *d > 0 ? ".inf" : "-.inf";
    if (std::isnan(*d)) return ".nan";
    return format_number(*d);
  }
  if (const auto* i = std::get_if<long long>(&value)) return std::to_string(*i);
  if (const auto* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  return std::get<std::string>(value);
}

std::string accepts(const Key& key) {
  switch (key.type) {
    case Type::number: return "number " + key.range.describe();
    case Type::integer:
      return "whole number in [" + std::to_string(int_limit(key.range.min)) + ", " +
             std::to_string(int_limit(key.range.max)) + "]";
    case Type::boolean: return "true or false";
    case Type::choice: return "one of " + word_list(key.choices);
    case Type::text: return "text";
  }
  return "";
}

std::string markdown_table(const std::vector<Key>& keys, const std::string& prefix) {
  return "| key | default | accepts | meaning |\n|---|---|---|---|\n" + markdown_rows(keys, prefix);
}

std::string markdown_rows(const std::vector<Key>& keys, const std::string& prefix) {
  std::string out;
  for (const Key& k : keys)
    out += "| `" + prefix + k.name + "` | `" + cell(yaml_text(k.default_value)) + "` | " + cell(accepts(k)) + " | " +
           cell(k.doc) + " |\n";
  return out;
}

Values::Values(const std::vector<Key>& keys) {
  for (const Key& k : keys) values_[k.name] = k.default_value;
}

const Value& Values::at(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw std::invalid_argument("no option named '" + name + "'");
  return it->second;
}

namespace {
template <typename T>
const T& typed(const Values& v, const std::string& name, const char* what) {
  const T* p = std::get_if<T>(&v.at(name));
  if (p == nullptr) throw std::invalid_argument("option '" + name + "' is not " + what);
  return *p;
}
}  // namespace

double Values::number(const std::string& name) const { return typed<double>(*this, name, "a number"); }
long long Values::integer(const std::string& name) const { return typed<long long>(*this, name, "a whole number"); }
bool Values::boolean(const std::string& name) const { return typed<bool>(*this, name, "true or false"); }
const std::string& Values::word(const std::string& name) const { return typed<std::string>(*this, name, "a word"); }

}  // namespace limbmpc::schema
