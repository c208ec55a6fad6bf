#include "cli/qp_file.hpp"

#include <limits>
#include <sstream>

#include "common/yaml_reader.hpp"

namespace limbmpc::cli {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct QpReader {
  std::string file;

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& why) const {
    throw yaml::ConfigError(yaml::location(at, file) + ": " + key + ": " + why);
  }

  // A number; null means `unbounded` (only where an infinite value is allowed).
  double number(const YAML::Node& n, const std::string& key, double unbounded) const {
    if (n.IsNull()) {
      if (std::isnan(unbounded)) fail(n, key, "must be a number, not null");
      return unbounded;
    }
    if (!n.IsScalar()) fail(n, key, "expected a number");
    const std::string& t = n.Scalar();
    double v;
    if (t == ".inf" || t == "+.inf" || t == ".Inf") v = kInf;
    else if (t == "-.inf" || t == "-.Inf") v = -kInf;
    else if (t == ".nan" || t == ".NaN" || t == ".NAN") v = std::nan("");
    else {
      try {
        std::size_t used = 0;
        v = std::stod(t, &used);
        if (used != t.size()) throw std::invalid_argument(t);
      } catch (const std::exception&) {
        fail(n, key, "expected a number, got '" + t + "'");
      }
    }
    if (std::isnan(v)) fail(n, key, "must not be NaN");
    if (std::isinf(v) && std::isnan(unbounded)) fail(n, key, "must be finite");
    return v;
  }

  Eigen::VectorXd vector(const YAML::Node& n, const std::string& key, double unbounded) const {
    if (!n.IsSequence()) fail(n, key, "expected a list of numbers");
    Eigen::VectorXd v(n.size());
    for (std::size_t i = 0; i < n.size(); ++i)
      v[i] = number(n[i], key + "[" + std::to_string(i) + "]", unbounded);
    return v;
  }

  Eigen::MatrixXd matrix(const YAML::Node& n, const std::string& key, long columns) const {
    if (!n.IsSequence()) fail(n, key, "expected a list of rows");
    Eigen::MatrixXd m(n.size(), columns);
    for (std::size_t r = 0; r < n.size(); ++r) {
      const std::string row = key + "[" + std::to_string(r) + "]";
      if (!n[r].IsSequence()) fail(n[r], row, "expected a row (a list of numbers)");
      if (static_cast<long>(n[r].size()) != columns)
        fail(n[r], row, "has " + std::to_string(n[r].size()) + " entries, expected " +
                            std::to_string(columns) + (key == "A" ? " (one per variable)" : ""));
      for (std::size_t c = 0; c < n[r].size(); ++c)
        m(r, c) = number(n[r][c], row + "[" + std::to_string(c) + "]", std::nan(""));
    }
    return m;
  }
};

}  // namespace

qp::Problem load_qp_file(const std::string& path) {
  const YAML::Node root = yaml::load_file(path);
  const QpReader rd{path};
  if (!root.IsMap()) rd.fail(root, "<top>", "expected a mapping with keys H, g, A, l, u, lb, ub");
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>();
    if (k != "H" && k != "g" && k != "A" && k != "l" && k != "u" && k != "lb" && k != "ub")
      rd.fail(kv.first, k, "unknown key (expected H, g, A, l, u, lb, ub)");
  }
  if (!root["g"]) rd.fail(root, "g", "is required");
  if (!root["H"]) rd.fail(root, "H", "is required");
  qp::Problem p;
  p.g = rd.vector(root["g"], "g", std::nan(""));
  const long n = p.g.size();
  if (n == 0) rd.fail(root["g"], "g", "needs at least one entry");
  p.H = rd.matrix(root["H"], "H", n);
  if (p.H.rows() != n) rd.fail(root["H"], "H", "has " + std::to_string(p.H.rows()) + " rows, expected " + std::to_string(n));
  if ((p.H - p.H.transpose()).cwiseAbs().maxCoeff() > 1e-12 * std::max(1.0, p.H.cwiseAbs().maxCoeff()))
    rd.fail(root["H"], "H", "must be symmetric");
  if (root["A"]) {
    p.A = rd.matrix(root["A"], "A", n);
  } else {
    p.A.resize(0, n);
    for (const char* k : {"l", "u"})
      if (root[k]) rd.fail(root[k], k, "given without A");
  }
  const long m = p.A.rows();
  p.l = root["l"] ? rd.vector(root["l"], "l", -kInf) : Eigen::VectorXd::Constant(m, -kInf);
  p.u = root["u"] ? rd.vector(root["u"], "u", kInf) : Eigen::VectorXd::Constant(m, kInf);
  for (const auto& [key, v] : {std::pair<const char*, const Eigen::VectorXd*>{"l", &p.l}, {"u", &p.u}})
    if (v->size() != m)
      rd.fail(root[key], key, "has " + std::to_string(v->size()) + " entries, expected " + std::to_string(m) + " (one per row of A)");
  for (long i = 0; i < m; ++i)
    if (p.l[i] > p.u[i]) rd.fail(root["l"][i], "l[" + std::to_string(i) + "]", "exceeds u[" + std::to_string(i) + "]");
  if (root["lb"]) p.lb = rd.vector(root["lb"], "lb", -kInf);
  if (root["ub"]) p.ub = rd.vector(root["ub"], "ub", kInf);
  if (p.lb.size() > 0 && p.ub.size() == 0) p.ub = Eigen::VectorXd::Constant(n, kInf);
  if (p.ub.size() > 0 && p.lb.size() == 0) p.lb = Eigen::VectorXd::Constant(n, -kInf);
  for (const char* key : {"lb", "ub"}) {
    const Eigen::VectorXd& v = std::string(key) == "lb" ? p.lb : p.ub;
    if (v.size() != 0 && v.size() != n)
      rd.fail(root[key], key, "has " + std::to_string(v.size()) + " entries, expected " + std::to_string(n));
  }
  for (long j = 0; j < p.lb.size(); ++j)
    if (p.lb[j] > p.ub[j]) rd.fail(root["lb"][j], "lb[" + std::to_string(j) + "]", "exceeds ub[" + std::to_string(j) + "]");
  qp::validate(p);
  return p;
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
    int index = 0;
    try {
      index = std::stoi(where.substr(1));
    } catch (const std::exception&) {
      throw std::invalid_argument("--warm-start: '" + item + "' has no index");
    }
    const int limit = where[0] == 'r' ? p.rows() : p.variables();
    if (index < 0 || index >= limit)
      throw std::invalid_argument("--warm-start: '" + item + "' is out of range");
    out.push_back({where[0] == 'r' ? index : p.rows() + index, side == "upper"});
  }
  return out;
}

}  // namespace limbmpc::cli
