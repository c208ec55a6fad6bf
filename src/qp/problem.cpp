#include "qp/problem.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "qp/result.hpp"

namespace limbmpc::qp {
namespace {

// Messages are built only on failure: validate() runs before every solve.
[[noreturn]] void fail(const std::string& field, const std::string& why) {
  throw std::invalid_argument(field + ": " + why);
}

template <class Derived>
bool has_nan(const Eigen::DenseBase<Derived>& m) {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      if (std::isnan(m(i, j))) return true;
  return false;
}

}  // namespace

void validate(const Problem& p) {
  const long n = p.g.size();
  if (n <= 0) fail("g", "the problem needs at least one variable");
  if (p.H.rows() != n || p.H.cols() != n)
    fail("H", "must be " + std::to_string(n) + " x " + std::to_string(n) + " to match g");
  if (!p.H.allFinite()) fail("H", "must be finite");
  if (!p.g.allFinite()) fail("g", "must be finite");
  double largest = 1.0, asymmetry = 0.0;
  for (long j = 0; j < n; ++j)
    for (long i = 0; i < n; ++i) {
      largest = std::max(largest, std::abs(p.H(i, j)));
      asymmetry = std::max(asymmetry, std::abs(p.H(i, j) - p.H(j, i)));
    }
  if (asymmetry > 1e-12 * largest) fail("H", "must be symmetric");
  const long m = p.A.rows();
  if (m > 0 && p.A.cols() != n) fail("A", "must have " + std::to_string(n) + " columns");
  if (!p.A.allFinite()) fail("A", "must be finite");
  if (p.l.size() != m) fail("l", "must have one entry per row of A (" + std::to_string(m) + ")");
  if (p.u.size() != m) fail("u", "must have one entry per row of A (" + std::to_string(m) + ")");
  if (has_nan(p.l)) fail("l", "must not be NaN");
  if (has_nan(p.u)) fail("u", "must not be NaN");
  for (long i = 0; i < m; ++i)
    if (!(p.l[i] <= p.u[i]))
      fail("l", "l[" + std::to_string(i) + "] exceeds u[" + std::to_string(i) + "]");
  if (p.lb.size() != 0 && p.lb.size() != n) fail("lb", "must have " + std::to_string(n) + " entries");
  if (p.ub.size() != 0 && p.ub.size() != n) fail("ub", "must have " + std::to_string(n) + " entries");
  if (has_nan(p.lb)) fail("lb", "must not be NaN");
  if (has_nan(p.ub)) fail("ub", "must not be NaN");
  for (int j = 0; j < n; ++j)
    if (!(lower_bound(p, j) <= upper_bound(p, j)))
      fail("lb", "lb[" + std::to_string(j) + "] exceeds ub[" + std::to_string(j) + "]");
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
