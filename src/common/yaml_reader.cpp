#include "common/yaml_reader.hpp"

#include <charconv>
#include <map>
#include <sstream>

namespace limbmpc::yaml {
namespace {

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// YAML 1.2 core-schema spellings of infinity that yaml-cpp accepts.
bool is_infinity_word(const std::string& s) {
  static const std::set<std::string> words = {".inf", ".Inf", ".INF", "+.inf", "+.Inf",
                                              "+.INF", "-.inf", "-.Inf", "-.INF"};
  return words.count(s) > 0;
}

std::string printable(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u != 0x7f) {
      out += c;
    } else {
      static constexpr char hex[] = "0123456789abcdef";
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    }
  }
  return out;
}

// yaml-cpp accepts any node as a key (as<std::string>() then throws
// YAML::BadConversion); a config's keys are words.
std::string key_text(const YAML::Node& key, const std::string& file, const std::string& path) {
  if (key.IsScalar()) return key.Scalar();
  if (key.IsNull()) return "null";  // as yaml-cpp spells it
  throw ConfigError(location(key, file) + ": " + (path.empty() ? "<top>" : path) + ": a key must be a word, not a " +
                    (key.IsSequence() ? "list" : "mapping"));
}

}  // namespace

ConfigError::ConfigError(const std::string& message) : std::runtime_error(printable(message)) {}

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  if (std::isinf(v) && !allow_infinite) return false;
  if (min_open ? !(v > min) : !(v >= min)) return false;
  if (max_open ? !(v < max) : !(v <= max)) return false;
  return true;
}

std::string Range::describe() const {
  const bool lo = std::isfinite(min), hi = std::isfinite(max);
  if (lo && hi)
    return std::string("in ") + (min_open ? "(" : "[") + format_number(min) + ", " +
           format_number(max) + (max_open ? ")" : "]");
  if (lo) return std::string(min_open ? "> " : ">= ") + format_number(min);
  if (hi) return std::string(max_open ? "< " : "<= ") + format_number(max);
  return "a finite number";
}

std::optional<double> parse_number(const std::string& text) {
  if (is_infinity_word(text)) return text[0] == '-' ? -INFINITY : INFINITY;
  if (text == ".nan" || text == ".NaN" || text == ".NAN") return NAN;  // so that range checks can name it
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+') ++first;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || ptr != last) return std::nullopt;
  return v;
}

YAML::Node load_file(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot open config file");
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ":" +
                      std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg);
  }
}

YAML::Node load_string(const std::string& text, const std::string& name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(name + ":" + std::to_string(e.mark.line + 1) + ":" +
                      std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg);
  }
}

std::string location(const YAML::Node& node, const std::string& file) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return "--set";
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

Reader::Reader(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (node_.IsNull() || !node_.IsDefined()) {
    node_ = YAML::Node(YAML::NodeType::Map);
    return;
  }
  if (!node_.IsMap())
    throw ConfigError(location(node_, file_) + ": " + (path_.empty() ? "<top>" : path_) +
                      ": expected a mapping of keys");
  // yaml-cpp keeps duplicate keys silently; a config with one is ambiguous.
  std::map<std::string, int> seen;
  for (const auto& kv : node_) {
    const std::string key = key_text(kv.first, file_, path_);
    if (++seen[key] > 1)
      throw ConfigError(location(kv.first, file_) + ": " + key_path(key) + ": duplicate key");
  }
}

std::string Reader::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool Reader::has(const std::string& key) const {
  return node_[key].IsDefined() && !node_[key].IsNull();
}

void Reader::fail_node(const YAML::Node& at, const std::string& key,
                       const std::string& message) const {
  throw ConfigError(location(at, file_) + ": " + key_path(key) + ": " + message);
}

void Reader::fail(const std::string& key, const std::string& message) const {
  const YAML::Node n = node_[key];
  fail_node(n.IsDefined() ? n : node_, key, message);
}

YAML::Node Reader::child(const std::string& key) {
  used_.insert(key);
  return node_[key];
}

YAML::Node Reader::raw(const std::string& key) { return child(key); }

double Reader::to_number(const YAML::Node& n, const std::string& key, const Range& range) const {
  if (!n.IsScalar()) fail_node(n, key, "expected a number");
  const std::string& text = n.Scalar();
  const std::optional<double> v = parse_number(text);
  if (!v) fail_node(n, key, "expected a number, got '" + text + "'");
  if (!range.contains(*v))
    fail_node(n, key, "must be " + range.describe() + " (got " + text + ")");
  return *v;
}

void Reader::read(const std::string& key, double& value, const Range& range) {
  const YAML::Node n = child(key);
  if (!n.IsDefined() || n.IsNull()) return;
  value = to_number(n, key, range);
}

void Reader::read(const std::string& key, int& value, int min, int max) {
  const YAML::Node n = child(key);
  if (!n.IsDefined() || n.IsNull()) return;
  if (!n.IsScalar()) fail_node(n, key, "expected a whole number");
  const std::string& text = n.Scalar();
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size())
    fail_node(n, key, "expected a whole number, got '" + text + "'");
  if (v < min || v > max)
    fail_node(n, key, "must be in [" + std::to_string(min) + ", " + std::to_string(max) +
                          "] (got " + text + ")");
  value = static_cast<int>(v);
}

void Reader::read(const std::string& key, bool& value) {
  const YAML::Node n = child(key);
  if (!n.IsDefined() || n.IsNull()) return;
  if (!n.IsScalar()) fail_node(n, key, "expected true or false");
  const std::string& t = n.Scalar();
  if (t == "true" || t == "True" || t == "TRUE") value = true;
  else if (t == "false" || t == "False" || t == "FALSE") value = false;
  else fail_node(n, key, "expected true or false, got '" + t + "'");
}

void Reader::read(const std::string& key, std::string& value) {
  const YAML::Node n = child(key);
  if (!n.IsDefined() || n.IsNull()) return;
  if (!n.IsScalar()) fail_node(n, key, "expected a string");
  value = n.Scalar();
}

void Reader::read_choice(const std::string& key, std::string& value,
                         const std::vector<std::string>& choices) {
  std::string v = value;
  read(key, v);
  for (const auto& c : choices)
    if (c == v) {
      value = v;
      return;
    }
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  fail(key, "must be one of " + list + " (got '" + v + "')");
}

void Reader::read(const std::string& key, std::vector<double>& value, int size,
                  const Range& range) {
  const YAML::Node n = child(key);
  if (!n.IsDefined() || n.IsNull()) return;
  if (!n.IsSequence()) fail_node(n, key, "expected a list of numbers");
  if (size >= 0 && static_cast<int>(n.size()) != size)
    fail_node(n, key, "expected " + std::to_string(size) + " numbers, got " +
                          std::to_string(n.size()));
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i)
    out.push_back(to_number(n[i], key + "[" + std::to_string(i) + "]", range));
  value = std::move(out);
}

Reader Reader::map(const std::string& key) {
  const YAML::Node n = child(key);
  if (n.IsDefined() && !n.IsNull() && !n.IsMap()) fail_node(n, key, "expected a mapping of keys");
  return Reader(n.IsDefined() ? n : YAML::Node(), file_, key_path(key));
}

std::vector<Reader> Reader::list_of_maps(const std::string& key) {
  const YAML::Node n = child(key);
  std::vector<Reader> out;
  if (!n.IsDefined() || n.IsNull()) return out;
  if (!n.IsSequence()) fail_node(n, key, "expected a list");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string item = key_path(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap())
      throw ConfigError(location(n[i], file_) + ": " + item + ": expected a mapping of keys");
    out.emplace_back(n[i], file_, item);
  }
  return out;
}

void Reader::done() const {
  for (const auto& kv : node_) {
    const std::string key = key_text(kv.first, file_, path_);
    if (used_.count(key) == 0)
      throw ConfigError(location(kv.first, file_) + ": " + key_path(key) + ": unknown key");
  }
}

}  // namespace limbmpc::yaml
