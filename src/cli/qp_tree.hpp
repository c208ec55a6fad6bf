// The shape of a QP file as read from YAML or JSON, with the position of
// every value, so that one set of checks (qp_file.cpp) serves both formats.
#pragma once

#include <string>
#include <vector>

namespace limbmpc::cli::qp_tree {

// 1-based line and column (bytes, as yaml-cpp and nlohmann count them).
struct Pos {
  int line = 1;
  int column = 1;
};

// A QP file nests at most three containers deep (the top mapping, a matrix,
// its rows). Containers below that are kept without their contents: the
// checks only need to know that a number was expected there, and the
// readers need not recurse on hostile nesting.
inline constexpr int kMaxDepth = 3;

struct Member;

struct Node {
  enum class Kind {
    null,    // YAML null or JSON null
    number,  // a JSON number: `number` holds it, `text` is empty
    scalar,  // a YAML scalar: `text` as written, converted where a number is expected
    word,    // a JSON string or boolean: `text`, never a number
    list,
    map,
  };
  Kind kind = Kind::null;
  Pos pos;
  double number = 0.0;
  std::string text;
  std::vector<Node> items;        // list
  std::vector<Member> members;    // map, in file order, duplicates kept
};

struct Member {
  std::string key;
  Pos key_pos;
  Node value;
};

// Both throw yaml::ConfigError: syntax errors as "name:line:col: ...".
Node read_yaml(const std::string& text, const std::string& name);
Node read_json(const std::string& text, const std::string& name);

}  // namespace limbmpc::cli::qp_tree
