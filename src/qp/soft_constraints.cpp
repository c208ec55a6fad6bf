#include "qp/soft_constraints.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace limbmpc::qp {

double default_penalty(const Problem& p, const std::vector<int>& soft) {
  const int n = p.variables(), m = p.rows();
  const double h = p.H.cwiseAbs().maxCoeff(), g = p.g.cwiseAbs().maxCoeff();
  double box = 0.0;  // largest |bound| when every variable's bounds are hard and finite
  bool bounded = true;
  for (int j = 0; j < n && bounded; ++j) {
    const double lo = lower_bound(p, j), hi = upper_bound(p, j);
    bounded = std::isfinite(lo) && std::isfinite(hi) && !std::binary_search(soft.begin(), soft.end(), m + j);
    box = std::max({box, std::abs(lo), std::abs(hi)});
  }
  if (!bounded) return 1e6 * std::max({1.0, h, g});
  const double gradient = g + h * box;
  return gradient > 0.0 ? 1e4 * gradient : 1.0;
}

void ElasticSolver::solve(const Problem& p, const SoftOptions& options, Result& out) {
  validate(p);
  const int n = p.variables(), m = p.rows();
  std::vector<int> soft = options.soft;
  std::sort(soft.begin(), soft.end());
  soft.erase(std::unique(soft.begin(), soft.end()), soft.end());
  for (int c : soft)
    if (c < 0 || c >= m + n) throw std::invalid_argument("soft: constraint " + std::to_string(c) + " does not exist");
  const int k = static_cast<int>(soft.size());
  const double rho = options.penalty > 0.0 ? options.penalty : default_penalty(p, soft);
  constexpr double inf = std::numeric_limits<double>::infinity();

  std::vector<int> slack_of(m + n, -1);
  for (int t = 0; t < k; ++t) slack_of[soft[t]] = t;
  // Rows: every hard row once; each soft constraint as up to two one-sided rows.
  int rows = 0;
  for (int i = 0; i < m; ++i) rows += slack_of[i] < 0 ? 1 : 2;
  for (int t = 0; t < k; ++t) rows += soft[t] >= m ? 2 : 0;

  elastic_.H.setZero(n + k, n + k);
  elastic_.H.topLeftCorner(n, n) = p.H;
  elastic_.g.setZero(n + k);
  elastic_.g.head(n) = p.g;
  elastic_.A.setZero(rows, n + k);
  elastic_.l.resize(rows);
  elastic_.u.resize(rows);
  elastic_.lb.resize(n + k);
  elastic_.ub.resize(n + k);
  row_of_.assign(rows, -1);
  std::vector<double> row_scale(k, 1.0);

  int r = 0;
  auto add_row = [&](int constraint, const Eigen::RowVectorXd& a, double lo, double hi, int t) {
    if (t < 0) {
      elastic_.A.row(r).head(n) = a;
      elastic_.l[r] = lo;
      elastic_.u[r] = hi;
      row_of_[r++] = constraint;
      return;
    }
    // Lower side: a'x + s >= lo; upper side: a'x - s <= hi. Infinite sides
    // become empty rows, which the solver ignores.
    elastic_.A.row(r).head(n) = a;
    elastic_.A(r, n + t) = 1.0;
    elastic_.l[r] = lo;
    elastic_.u[r] = inf;
    row_of_[r++] = constraint;
    elastic_.A.row(r).head(n) = a;
    elastic_.A(r, n + t) = -1.0;
    elastic_.l[r] = -inf;
    elastic_.u[r] = hi;
    row_of_[r++] = constraint;
  };
  for (int i = 0; i < m; ++i) {
    if (slack_of[i] >= 0) row_scale[slack_of[i]] = std::max(1e-300, p.A.row(i).norm());
    add_row(i, p.A.row(i), p.l[i], p.u[i], slack_of[i]);
  }
  for (int j = 0; j < n; ++j) {
    const int t = slack_of[m + j];
    elastic_.lb[j] = t >= 0 ? -inf : lower_bound(p, j);
    elastic_.ub[j] = t >= 0 ? inf : upper_bound(p, j);
    if (t >= 0) add_row(m + j, Eigen::RowVectorXd::Unit(n, j), lower_bound(p, j), upper_bound(p, j), t);
  }
  for (int t = 0; t < k; ++t) {
    // Penalty per unit of violation in the row's own units, so a row scaled
    // by 10 pays 10 times as much per unit of slack.
    const double rho_t = rho * row_scale[t];
    elastic_.g[n + t] = rho_t;
    elastic_.H(n + t, n + t) = 1e-9 * rho_t;
    elastic_.lb[n + t] = 0.0;
    elastic_.ub[n + t] = inf;
  }

  inner_.solve(elastic_, inner_result_, nullptr);
  out.status = inner_result_.status;
  out.iterations = inner_result_.iterations;
  out.proximal_iterations = inner_result_.proximal_iterations;
  out.message = inner_result_.message;
  out.x = inner_result_.x.head(n);
  out.objective = p.objective(out.x);
  out.y.setZero(m);
  out.y_bounds = inner_result_.y_bounds.head(n);
  for (int row = 0; row < rows; ++row) {
    const int c = row_of_[row];
    if (c < m) out.y[c] += inner_result_.y[row];
    else out.y_bounds[c - m] += inner_result_.y[row];
  }
  out.active.clear();
  for (const ActiveConstraint& a : inner_result_.active) {
    if (a.index < rows) {
      const int c = row_of_[a.index];
      // A one-sided elastic row's side follows the sign of its slack column.
      const bool upper = slack_of[c] >= 0 ? elastic_.A(a.index, n + slack_of[c]) < 0.0 : a.upper;
      out.active.push_back({c, upper});
    } else if (a.index - rows < n) {
      out.active.push_back({m + (a.index - rows), a.upper});
    }
  }
  out.relaxed.clear();
  for (int t = 0; t < k; ++t) {
    const double s = inner_result_.x[n + t];
    const int c = soft[t];
    const double bound_scale = c < m ? std::max({1.0, std::isfinite(p.l[c]) ? std::abs(p.l[c]) : 0.0,
                                                 std::isfinite(p.u[c]) ? std::abs(p.u[c]) : 0.0})
                                     : 1.0;
    if (s > 1e-9 * bound_scale) out.relaxed.push_back({c, s});
  }
}

}  // namespace limbmpc::qp
