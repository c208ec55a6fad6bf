#include "cli/qp_file.hpp"

#include <charconv>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <tuple>

#include "cli/qp_tree.hpp"
#include "common/yaml_reader.hpp"

namespace limbmpc::cli {
namespace {

using qp_tree::Member;
using qp_tree::Node;
using qp_tree::Pos;
using Kind = qp_tree::Node::Kind;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNoDefault = std::numeric_limits<double>::quiet_NaN();  // null is not allowed

// One set of checks for both formats, on the tree either reader built.
struct QpReader {
  std::string file;

  [[noreturn]] void fail(Pos at, const std::string& key, const std::string& why) const {
    throw yaml::ConfigError(file + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) + ": " + key +
                            ": " + why);
  }

  // A number; null means `unbounded` (only where an infinite value is allowed).
  double number(const Node& n, const std::string& key, double unbounded) const {
    double v = 0.0;
    switch (n.kind) {
      case Kind::null:
        if (std::isnan(unbounded)) fail(n.pos, key, "must be a number, not null");
        return unbounded;
      case Kind::number:
        v = n.number;
        break;
      case Kind::scalar:
        if (const std::optional<double> parsed = yaml::parse_number(n.text)) v = *parsed;
        else fail(n.pos, key, "expected a number, got '" + n.text + "'");
        break;
      case Kind::word:
        fail(n.pos, key, "expected a number, got '" + n.text + "'");
      case Kind::list:
      case Kind::map:
        fail(n.pos, key, "expected a number");
    }
    if (std::isnan(v)) fail(n.pos, key, "must not be NaN");
    if (std::isinf(v) && std::isnan(unbounded)) fail(n.pos, key, "must be finite");
    return v;
  }

  Eigen::VectorXd vector(const Node& n, const std::string& key, double unbounded) const {
    if (n.kind != Kind::list) fail(n.pos, key, "expected a list of numbers");
    Eigen::VectorXd v(n.items.size());
    for (std::size_t i = 0; i < n.items.size(); ++i)
      v[i] = number(n.items[i], key + "[" + std::to_string(i) + "]", unbounded);
    return v;
  }

  Eigen::MatrixXd matrix(const Node& n, const std::string& key, long columns) const {
    if (n.kind != Kind::list) fail(n.pos, key, "expected a list of rows");
    // Row by row into a buffer that grows with the file: allocating rows x
    // columns up front would let a short file with many empty rows ask for
    // gigabytes before the first row's length is checked.
    std::vector<double> values;
    for (std::size_t r = 0; r < n.items.size(); ++r) {
      const Node& row = n.items[r];
      const std::string row_key = key + "[" + std::to_string(r) + "]";
      if (row.kind != Kind::list) fail(row.pos, row_key, "expected a row (a list of numbers)");
      if (static_cast<long>(row.items.size()) != columns)
        fail(row.pos, row_key, "has " + std::to_string(row.items.size()) + " entries, expected " +
                                   std::to_string(columns) + (key == "A" ? " (one per variable)" : ""));
      for (std::size_t c = 0; c < row.items.size(); ++c)
        values.push_back(number(row.items[c], row_key + "[" + std::to_string(c) + "]", kNoDefault));
    }
    return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
        values.data(), static_cast<long>(n.items.size()), columns);
  }
};

const Node* find(const Node& map, std::string_view key) {
  for (const Member& m : map.members)
    if (m.key == key) return &m.value;
  return nullptr;
}

qp::Problem read_problem(const Node& root, const std::string& file) {
  const QpReader rd{file};
  if (root.kind != Kind::map) rd.fail(root.pos, "<top>", "expected a mapping with keys H, g, A, l, u, lb, ub");
  std::set<std::string> seen;
  for (const Member& m : root.members) {
    const std::string& k = m.key;
    if (k != "H" && k != "g" && k != "A" && k != "l" && k != "u" && k != "lb" && k != "ub")
      rd.fail(m.key_pos, k, "unknown key (expected H, g, A, l, u, lb, ub)");
    // yaml-cpp and nlohmann would each quietly pick one of the two.
    if (!seen.insert(k).second) rd.fail(m.key_pos, k, "duplicate key");
  }
  const Node* H = find(root, "H");
  const Node* g = find(root, "g");
  const Node* A = find(root, "A");
  const Node* l = find(root, "l");
  const Node* u = find(root, "u");
  const Node* lb = find(root, "lb");
  const Node* ub = find(root, "ub");
  if (!g) rd.fail(root.pos, "g", "is required");
  if (!H) rd.fail(root.pos, "H", "is required");
  qp::Problem p;
  p.g = rd.vector(*g, "g", kNoDefault);
  const long n = p.g.size();
  if (n == 0) rd.fail(g->pos, "g", "needs at least one entry");
  p.H = rd.matrix(*H, "H", n);
  if (p.H.rows() != n) rd.fail(H->pos, "H", "has " + std::to_string(p.H.rows()) + " rows, expected " + std::to_string(n));
  if ((p.H - p.H.transpose()).cwiseAbs().maxCoeff() > 1e-12 * std::max(1.0, p.H.cwiseAbs().maxCoeff()))
    rd.fail(H->pos, "H", "must be symmetric");
  if (A) {
    p.A = rd.matrix(*A, "A", n);
  } else {
    p.A.resize(0, n);
    if (l) rd.fail(l->pos, "l", "given without A");
    if (u) rd.fail(u->pos, "u", "given without A");
  }
  const long m = p.A.rows();
  p.l = l ? rd.vector(*l, "l", -kInf) : Eigen::VectorXd::Constant(m, -kInf);
  p.u = u ? rd.vector(*u, "u", kInf) : Eigen::VectorXd::Constant(m, kInf);
  for (const auto& [key, node, v] : {std::tuple{"l", l, &p.l}, std::tuple{"u", u, &p.u}})
    if (v->size() != m)
      rd.fail(node->pos, key, "has " + std::to_string(v->size()) + " entries, expected " + std::to_string(m) + " (one per row of A)");
  for (long i = 0; i < m; ++i)
    if (p.l[i] > p.u[i]) rd.fail(l->items[i].pos, "l[" + std::to_string(i) + "]", "exceeds u[" + std::to_string(i) + "]");
  if (lb) p.lb = rd.vector(*lb, "lb", -kInf);
  if (ub) p.ub = rd.vector(*ub, "ub", kInf);
  if (p.lb.size() > 0 && p.ub.size() == 0) p.ub = Eigen::VectorXd::Constant(n, kInf);
  if (p.ub.size() > 0 && p.lb.size() == 0) p.lb = Eigen::VectorXd::Constant(n, -kInf);
  for (const auto& [key, node, v] : {std::tuple{"lb", lb, &p.lb}, std::tuple{"ub", ub, &p.ub}})
    if (v->size() != 0 && v->size() != n)
      rd.fail(node->pos, key, "has " + std::to_string(v->size()) + " entries, expected " + std::to_string(n));
  for (long j = 0; j < p.lb.size(); ++j)
    if (p.lb[j] > p.ub[j]) rd.fail(lb->items[j].pos, "lb[" + std::to_string(j) + "]", "exceeds ub[" + std::to_string(j) + "]");
  qp::validate(p);
  return p;
}

// A key as written; yaml-cpp also allows lists and mappings as keys.
std::string key_text(const YAML::Node& k) {
  if (k.IsScalar()) return k.Scalar();
  if (k.IsNull()) return "null";
  return k.IsSequence() ? "<a list>" : "<a mapping>";
}

Pos pos_of(const YAML::Node& n, Pos fallback) {
  const YAML::Mark mark = n.Mark();
  if (mark.line < 0) return fallback;  // e.g. the null document of an empty file
  return {mark.line + 1, mark.column + 1};
}

Node from_yaml(const YAML::Node& y, Pos fallback, int depth) {
  Node n;
  n.pos = pos_of(y, fallback);
  switch (y.Type()) {
    case YAML::NodeType::Scalar:
      n.kind = Kind::scalar;
      n.text = y.Scalar();
      break;
    case YAML::NodeType::Sequence:
      n.kind = Kind::list;
      if (depth < qp_tree::kMaxDepth)
        for (const YAML::Node& item : y) n.items.push_back(from_yaml(item, n.pos, depth + 1));
      break;
    case YAML::NodeType::Map:
      n.kind = Kind::map;
      if (depth < qp_tree::kMaxDepth)
        for (const auto& kv : y) {
          const Pos key_pos = pos_of(kv.first, n.pos);
          n.members.push_back({key_text(kv.first), key_pos, from_yaml(kv.second, key_pos, depth + 1)});
        }
      break;
    default:
      n.kind = Kind::null;
  }
  return n;
}

bool ends_with(const std::string& s, std::string_view tail) {
  return s.size() >= tail.size() && std::string_view(s).substr(s.size() - tail.size()) == tail;
}

bool looks_like_json(const std::string& text, const std::string& name) {
  if (ends_with(name, ".json")) return true;
  if (ends_with(name, ".yaml") || ends_with(name, ".yml")) return false;  // flow-style YAML may start with '{'
  std::size_t i = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
  i = text.find_first_not_of(" \t\r\n", i);
  return i != std::string::npos && text[i] == '{';
}

}  // namespace

namespace qp_tree {

Node read_yaml(const std::string& text, const std::string& name) {
  return from_yaml(yaml::load_string(text, name), Pos{}, 0);
}

}  // namespace qp_tree

qp::Problem parse_qp_text(const std::string& text, const std::string& name) {
  const Node root = looks_like_json(text, name) ? qp_tree::read_json(text, name) : qp_tree::read_yaml(text, name);
  return read_problem(root, name);
}

qp::Problem load_qp_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw yaml::ConfigError(path + ": cannot open QP file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_qp_text(text.str(), path);
}

qp::ActiveSet parse_active_set(const std::string& text, const qp::Problem& p) {
  qp::ActiveSet out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) continue;
    const auto colon = item.find(':');
    const std::string where = item.substr(0, colon), side = colon == std::string::npos ? "lower" : item.substr(colon + 1);
    if (where.size() < 2 || (where[0] != 'r' && where[0] != 'b') || (side != "lower" && side != "upper"))
      throw std::invalid_argument("--warm-start: '" + item + "' is not r<row>:lower|upper or b<variable>:lower|upper");
    // Whole digits only: std::stoi read "r1x" as r1 and "r99999999999" threw out_of_range.
    int index = 0;
    const auto [end, ec] = std::from_chars(where.data() + 1, where.data() + where.size(), index);
    if (ec != std::errc() || end != where.data() + where.size())
      throw std::invalid_argument("--warm-start: '" + item + "' has no index");
    const int limit = where[0] == 'r' ? p.rows() : p.variables();
    if (index < 0 || index >= limit)
      throw std::invalid_argument("--warm-start: '" + item + "' is out of range");
    out.push_back({where[0] == 'r' ? index : p.rows() + index, side == "upper"});
  }
  return out;
}

}  // namespace limbmpc::cli
