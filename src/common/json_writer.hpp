// A small streaming JSON writer with deterministic number formatting
// (shortest round-trip decimal, via std::to_chars), so that the same values
// always print to the same bytes.
#pragma once

#include <Eigen/Core>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace limbmpc::json {

// Shortest decimal that reads back to the same double; non-finite values
// become null, since JSON has no spelling for them.
std::string number(double v);
std::string quote(std::string_view s);

class Writer {
 public:
  explicit Writer(std::ostream& out, int indent = 2) : out_(out), indent_(indent) {}

  Writer& begin_object();
  Writer& end_object();
  Writer& begin_array();
  Writer& end_array();
  Writer& key(std::string_view k);

  Writer& value(double v);
  Writer& value(int v);
  Writer& value(long long v);
  Writer& value(bool v);
  Writer& value(std::string_view s);
  Writer& value(const char* s) { return value(std::string_view(s)); }
  Writer& null();

  // Vectors print as flat arrays; matrices as arrays of rows.
  template <class Derived>
  Writer& value(const Eigen::MatrixBase<Derived>& m) {
    if (m.cols() == 1) {
      begin_inline_array();
      for (Eigen::Index i = 0; i < m.rows(); ++i) value(static_cast<double>(m(i, 0)));
      return end_array();
    }
    begin_array();
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
      begin_inline_array();
      for (Eigen::Index c = 0; c < m.cols(); ++c) value(static_cast<double>(m(r, c)));
      end_array();
    }
    return end_array();
  }
  Writer& value(const std::vector<double>& v);
  Writer& value(const std::vector<int>& v);

  void finish() { out_ << '\n'; }

 private:
  struct Level {
    bool array;
    bool inline_items;
    int count;
  };
  Writer& begin_inline_array();
  void before_value();
  void newline();

  std::ostream& out_;
  int indent_;
  std::vector<Level> stack_;
  bool after_key_ = false;
};

}  // namespace limbmpc::json
