#include "common/json_writer.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace limbmpc::json {

std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  if (v == 0.0) return "0";  // also folds -0 so that output does not depend on signed zeros
  char buf[32];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, ptr);
}

std::string quote(std::string_view s) {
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
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

void Writer::newline() {
  out_ << '\n';
  for (std::size_t i = 0; i < stack_.size() * indent_; ++i) out_ << ' ';
}

void Writer::before_value() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (stack_.empty()) return;
  Level& level = stack_.back();
  if (level.count++ > 0) out_ << (level.inline_items ? ", " : ",");
  if (!level.inline_items) newline();
}

Writer& Writer::begin_object() {
  before_value();
  out_ << '{';
  stack_.push_back({false, false, 0});
  return *this;
}

Writer& Writer::end_object() {
  const bool empty = stack_.back().count == 0;
  stack_.pop_back();
  if (!empty) newline();
  out_ << '}';
  return *this;
}

Writer& Writer::begin_array() {
  before_value();
  out_ << '[';
  stack_.push_back({true, false, 0});
  return *this;
}

Writer& Writer::begin_inline_array() {
  before_value();
  out_ << '[';
  stack_.push_back({true, true, 0});
  return *this;
}

Writer& Writer::end_array() {
  const Level level = stack_.back();
  stack_.pop_back();
  if (!level.inline_items && level.count > 0) newline();
  out_ << ']';
  return *this;
}

Writer& Writer::key(std::string_view k) {
  before_value();
  out_ << quote(k) << ": ";
  after_key_ = true;
  return *this;
}

Writer& Writer::value(double v) {
  before_value();
  out_ << number(v);
  return *this;
}
Writer& Writer::value(int v) {
  before_value();
  out_ << v;
  return *this;
}
Writer& Writer::value(long long v) {
  before_value();
  out_ << v;
  return *this;
}
Writer& Writer::value(bool v) {
  before_value();
  out_ << (v ? "true" : "false");
  return *this;
}
Writer& Writer::value(std::string_view s) {
  before_value();
  out_ << quote(s);
  return *this;
}
Writer& Writer::null() {
  before_value();
  out_ << "null";
  return *this;
}
Writer& Writer::value(const std::vector<double>& v) {
  begin_inline_array();
  for (double x : v) value(x);
  return end_array();
}
Writer& Writer::value(const std::vector<int>& v) {
  begin_inline_array();
  for (int x : v) value(x);
  return end_array();
}

}  // namespace limbmpc::json
