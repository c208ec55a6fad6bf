#include "qp/problem.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "qp/result.hpp"

namespace limbmpc::qp {
namespace {

void require(bool ok, const std::string& field, const std::string& why) {
  if (!ok) throw std::invalid_argument(field + ": " + why);
}

bool has_nan(const Eigen::MatrixXd& m) { return m.array().isNaN().any(); }

}  // namespace

void validate(const Problem& p) {
  const long n = p.g.size();
  require(n > 0, "g", "the problem needs at least one variable");
  require(p.H.rows() == n && p.H.cols() == n, "H",
          "must be " + std::to_string(n) + " x " + std::to_string(n) + " to match g");
  require(p.H.allFinite(), "H", "must be finite");
  require(p.g.allFinite(), "g", "must be finite");
  require((p.H - p.H.transpose()).cwiseAbs().maxCoeff() <=
              1e-12 * std::max(1.0, p.H.cwiseAbs().maxCoeff()),
          "H", "must be symmetric");
  const long m = p.A.rows();
  require(m == 0 || p.A.cols() == n, "A", "must have " + std::to_string(n) + " columns");
  require(p.A.allFinite(), "A", "must be finite");
  require(p.l.size() == m, "l", "must have one entry per row of A (" + std::to_string(m) + ")");
  require(p.u.size() == m, "u", "must have one entry per row of A (" + std::to_string(m) + ")");
  require(!has_nan(p.l), "l", "must not be NaN");
  require(!has_nan(p.u), "u", "must not be NaN");
  for (long i = 0; i < m; ++i)
    require(p.l[i] <= p.u[i], "l", "l[" + std::to_string(i) + "] exceeds u[" + std::to_string(i) + "]");
  require(p.lb.size() == 0 || p.lb.size() == n, "lb", "must have " + std::to_string(n) + " entries");
  require(p.ub.size() == 0 || p.ub.size() == n, "ub", "must have " + std::to_string(n) + " entries");
  require(!has_nan(p.lb), "lb", "must not be NaN");
  require(!has_nan(p.ub), "ub", "must not be NaN");
  for (int j = 0; j < n; ++j)
    require(lower_bound(p, j) <= upper_bound(p, j), "lb",
            "lb[" + std::to_string(j) + "] exceeds ub[" + std::to_string(j) + "]");
}

double lower_bound(const Problem& p, int j) {
  return p.lb.size() > 0 ? p.lb[j] : -std::numeric_limits<double>::infinity();
}

double upper_bound(const Problem& p, int j) {
  return p.ub.size() > 0 ? p.ub[j] : std::numeric_limits<double>::infinity();
}

const char* to_string(Status status) {
  switch (status) {
    case Status::optimal: return "optimal";
    case Status::infeasible: return "infeasible";
    case Status::max_iterations: return "max_iterations";
    case Status::non_convex: return "non_convex";
    case Status::unbounded: return "unbounded";
    case Status::failed: return "failed";
  }
  return "unknown";
}

}  // namespace limbmpc::qp
