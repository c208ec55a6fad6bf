// JSON QP files: nlohmann::json parses (its SAX interface keeps the keys in
// order, duplicates included), then a second pass over the already valid
// text gives every value its line and column, which nlohmann does not report.
#include <nlohmann/json.hpp>

#include <string_view>

#include "cli/qp_tree.hpp"
#include "common/yaml_reader.hpp"

namespace limbmpc::cli::qp_tree {
namespace {

using json = nlohmann::json;

// Line and column of the byte at `index` (0-based; may be text.size()).
Pos position_of(std::string_view text, std::size_t index) {
  index = std::min(index, text.size());
  Pos p;
  for (std::size_t i = 0; i < index; ++i) {
    if (text[i] == '\n') {
      ++p.line;
      p.column = 1;
    } else {
      ++p.column;
    }
  }
  return p;
}

std::string at(const std::string& name, Pos p) {
  return name + ":" + std::to_string(p.line) + ":" + std::to_string(p.column);
}

// Builds the tree from SAX events. Containers deeper than kMaxDepth are
// recorded but their contents skipped (see qp_tree.hpp).
class TreeBuilder final : public nlohmann::json_sax<json> {
 public:
  Node root;

  // Filled by parse_error().
  bool failed = false;
  std::size_t error_byte = 0;
  int error_id = 0;
  std::string error_token, error_what;

  bool null() override { return scalar(Node::Kind::null); }
  bool boolean(bool v) override { return scalar(Node::Kind::word, v ? "true" : "false"); }
  bool number_integer(number_integer_t v) override { return number(static_cast<double>(v)); }
  bool number_unsigned(number_unsigned_t v) override { return number(static_cast<double>(v)); }
  bool number_float(number_float_t v, const string_t&) override { return number(v); }
  bool string(string_t& v) override { return scalar(Node::Kind::word, v); }
  bool binary(binary_t&) override { return true; }  // not produced by JSON text
  bool start_object(std::size_t) override { return open(Node::Kind::map); }
  bool start_array(std::size_t) override { return open(Node::Kind::list); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    if (skipped_ == 0) open_.back()->members.push_back({k, {}, {}});
    return true;
  }
  bool parse_error(std::size_t byte, const std::string& token, const nlohmann::detail::exception& e) override {
    failed = true;
    error_byte = byte;
    error_id = e.id;
    error_token = token;
    error_what = e.what();
    return false;
  }

  // The key path of the value being read when parsing stopped, e.g. "H[0][1]".
  std::string current_path() const {
    std::string path;
    for (std::size_t d = 0; d < open_.size(); ++d) {
      const Node& c = *open_[d];
      // Enclosing containers hold the value in progress as their last child;
      // the innermost one has not stored it yet.
      const bool innermost = d + 1 == open_.size() && skipped_ == 0;
      // Appends: GCC 12 warns falsely (-Wrestrict) on "[" + std::string.
      if (c.kind == Node::Kind::list) {
        path += '[';
        path += std::to_string(innermost ? c.items.size() : c.items.size() - 1);
        path += ']';
      } else if (!c.members.empty()) {
        if (!path.empty()) path += '.';
        path += c.members.back().key;
      }
    }
    return path.empty() ? "<top>" : path;
  }

 private:
  Node& place() {
    if (open_.empty()) return root;
    Node& parent = *open_.back();
    if (parent.kind == Node::Kind::list) return parent.items.emplace_back();
    return parent.members.back().value;  // key() came first
  }
  bool scalar(Node::Kind kind, std::string text = {}) {
    if (skipped_ > 0) return true;
    Node& n = place();
    n.kind = kind;
    n.text = std::move(text);
    return true;
  }
  bool number(double v) {
    if (skipped_ > 0) return true;
    Node& n = place();
    n.kind = Node::Kind::number;
    n.number = v;
    return true;
  }
  bool open(Node::Kind kind) {
    if (skipped_ > 0) {
      ++skipped_;
      return true;
    }
    Node& n = place();
    n.kind = kind;
    // Only ancestors are kept by pointer; adding to the innermost container
    // never moves them.
    if (static_cast<int>(open_.size()) == kMaxDepth) skipped_ = 1;
    else open_.push_back(&n);
    return true;
  }
  bool close() {
    if (skipped_ > 0) --skipped_;
    else open_.pop_back();
    return true;
  }

  std::vector<Node*> open_;
  int skipped_ = 0;
};

// Walks text that nlohmann accepted, in step with the tree built from it,
// recording where each value and key starts.
class Locator {
 public:
  explicit Locator(std::string_view text) : text_(text) {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF")  // nlohmann skips a UTF-8 byte order mark
      for (int k = 0; k < 3; ++k) advance();
  }

  void locate(Node& n) {
    skip_space();
    n.pos = pos_;
    if (n.kind == Node::Kind::list && !n.items.empty()) {
      advance();  // [
      for (Node& item : n.items) {
        locate(item);
        skip_space();
        advance();  // , or ]
      }
    } else if (n.kind == Node::Kind::map && !n.members.empty()) {
      advance();  // {
      for (Member& m : n.members) {
        skip_space();
        m.key_pos = pos_;
        skip_string();
        skip_space();
        advance();  // :
        locate(m.value);
        skip_space();
        advance();  // , or }
      }
    } else {
      skip_value();  // a scalar, an empty container, or one kept without contents
    }
  }

 private:
  bool more() const { return i_ < text_.size(); }
  char peek() const { return text_[i_]; }
  void advance() {
    if (!more()) return;
    if (text_[i_] == '\n') {
      ++pos_.line;
      pos_.column = 1;
    } else {
      ++pos_.column;
    }
    ++i_;
  }
  void skip_space() {
    while (more() && (peek() == ' ' || peek() == '\t' || peek() == '\n' || peek() == '\r')) advance();
  }
  void skip_string() {
    advance();  // opening quote
    while (more() && peek() != '"') {
      if (peek() == '\\') advance();
      advance();
    }
    advance();  // closing quote
  }
  // Iterative, so that deep nesting cannot exhaust the stack.
  void skip_value() {
    skip_space();
    if (!more()) return;
    if (peek() == '"') return skip_string();
    if (peek() != '[' && peek() != '{') {
      while (more() && std::string_view(" \t\r\n,]}").find(peek()) == std::string_view::npos) advance();
      return;
    }
    int depth = 0;
    do {
      if (peek() == '"') {
        skip_string();
        continue;
      }
      if (peek() == '[' || peek() == '{') ++depth;
      else if (peek() == ']' || peek() == '}') --depth;
      advance();
    } while (depth > 0 && more());
  }

  std::string_view text_;
  std::size_t i_ = 0;
  Pos pos_;
};

// "[json.exception.parse_error.101] parse error at line 2, column 10: what"
// -> "what": we give the position ourselves, in the same form as YAML errors.
std::string detail_of(const std::string& what) {
  std::string_view d = what;
  if (const auto close = d.find("] "); !d.empty() && d[0] == '[' && close != std::string_view::npos)
    d.remove_prefix(close + 2);
  if (d.rfind("parse error at line", 0) == 0)
    if (const auto colon = d.find(": "); colon != std::string_view::npos) d.remove_prefix(colon + 2);
  return std::string(d);
}

}  // namespace

Node read_json(const std::string& text, const std::string& name) {
  TreeBuilder builder;
  json::sax_parse(text, &builder);
  if (builder.failed) {
    // nlohmann's byte is the 1-based index of the last character read.
    const std::size_t last = builder.error_byte == 0 ? 0 : builder.error_byte - 1;
    if (builder.error_id == 406) {
      // A number too large for a double, which ends at `last`: name it and
      // where it starts, as the YAML reader does.
      const std::size_t start = last + 1 >= builder.error_token.size() ? last + 1 - builder.error_token.size() : 0;
      throw yaml::ConfigError(at(name, position_of(text, start)) + ": " + builder.current_path() +
                              ": expected a number, got '" + builder.error_token + "'");
    }
    throw yaml::ConfigError(at(name, position_of(text, last)) + ": JSON syntax error: " + detail_of(builder.error_what));
  }
  Locator(text).locate(builder.root);
  return std::move(builder.root);
}

}  // namespace limbmpc::cli::qp_tree
