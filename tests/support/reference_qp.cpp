#include "support/reference_qp.hpp"

#include <Eigen/LU>
#include <cmath>
#include <vector>

namespace limbmpc::testing {
namespace {

using LMatrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
using LVector = Eigen::Matrix<long double, Eigen::Dynamic, 1>;

struct HalfConstraint {
  LVector normal;    // normal'x >= bound
  long double bound;
  int constraint;    // row or m + j
  bool equality;
};

}  // namespace

ReferenceSolution brute_force_qp(const qp::Problem& p) {
  const int n = p.variables(), m = p.rows();
  const LMatrix h = p.H.cast<long double>();
  const LVector g = p.g.cast<long double>();
  const LMatrix h_inv = h.fullPivLu().inverse();
  const LVector x0 = -h_inv * g;

  std::vector<HalfConstraint> halves;
  auto add = [&](const LVector& a, double lo, double hi, int c) {
    if (lo == hi) {
      halves.push_back({a, static_cast<long double>(lo), c, true});
      return;
    }
    if (std::isfinite(lo)) halves.push_back({a, static_cast<long double>(lo), c, false});
    if (std::isfinite(hi)) halves.push_back({-a, -static_cast<long double>(hi), c, false});
  };
  for (int i = 0; i < m; ++i) add(p.A.row(i).transpose().cast<long double>(), p.l[i], p.u[i], i);
  for (int j = 0; j < n; ++j) {
    LVector e = LVector::Zero(n);
    e[j] = 1;
    add(e, qp::lower_bound(p, j), qp::upper_bound(p, j), m + j);
  }
  const int total = static_cast<int>(halves.size());
  // Gram matrix of all normals in the H^-1 metric and their values at x0.
  LMatrix normals(n, total);
  LVector bounds(total);
  for (int k = 0; k < total; ++k) {
    normals.col(k) = halves[k].normal;
    bounds[k] = halves[k].bound;
  }
  const LMatrix h_inv_n = h_inv * normals;
  const LMatrix gram = normals.transpose() * h_inv_n;
  const LVector at_x0 = normals.transpose() * x0;
  std::vector<long double> scale(total);
  for (int k = 0; k < total; ++k) scale[k] = std::max<long double>(1, std::fabs(bounds[k]));

  std::vector<int> forced, optional;
  for (int k = 0; k < total; ++k) (halves[k].equality ? forced : optional).push_back(k);

  ReferenceSolution out;
  std::vector<int> chosen;
  LVector x(n);
  auto try_set = [&](const std::vector<int>& set) -> bool {
    ++out.subsets_tried;
    const int t = static_cast<int>(set.size());
    LMatrix s(t, t);
    LVector rhs(t);
    for (int a = 0; a < t; ++a) {
      rhs[a] = bounds[set[a]] - at_x0[set[a]];
      for (int b = 0; b < t; ++b) s(a, b) = gram(set[a], set[b]);
    }
    // Cheap screen first (most subsets fail it), exact checks after.
    LVector lambda = LVector::Zero(0);
    if (t > 0) {
      lambda = s.partialPivLu().solve(rhs);
      if (!lambda.allFinite()) return false;
    }
    const long double lambda_scale = t > 0 ? std::max<long double>(1, lambda.cwiseAbs().maxCoeff()) : 1;
    for (int a = 0; a < t; ++a)
      if (!halves[set[a]].equality && lambda[a] < -1e-6L * lambda_scale) return false;
    x = x0;
    for (int a = 0; a < t; ++a) x += lambda[a] * h_inv_n.col(set[a]);
    auto primal_ok = [&](long double relative) {
      for (int k = 0; k < total; ++k) {
        const long double slack = normals.col(k).dot(x) - bounds[k];
        const long double tol = relative * std::max<long double>(scale[k], normals.col(k).cwiseAbs().maxCoeff() *
                                                                               x.cwiseAbs().maxCoeff());
        if (halves[k].equality ? std::fabs(slack) > tol : slack < -tol) return false;
      }
      return true;
    };
    if (!primal_ok(1e-6L)) return false;
    if (t > 0) {
      const Eigen::FullPivLU<LMatrix> lu(s);
      if (lu.rank() < t) return false;
      // The Schur complement N'H^-1 N can be badly conditioned (vertex sets
      // with cond(H) ~ 1e7): refine on the constraint residual.
      lambda = lu.solve(rhs);
      x = x0;
      for (int a = 0; a < t; ++a) x += lambda[a] * h_inv_n.col(set[a]);
      for (int step = 0; step < 3; ++step) {
        LVector residual(t);
        for (int a = 0; a < t; ++a) residual[a] = bounds[set[a]] - normals.col(set[a]).dot(x);
        const LVector delta = lu.solve(residual);
        lambda += delta;
        for (int a = 0; a < t; ++a) x += delta[a] * h_inv_n.col(set[a]);
      }
    }
    const long double refined_scale = t > 0 ? std::max<long double>(1, lambda.cwiseAbs().maxCoeff()) : 1;
    for (int a = 0; a < t; ++a)
      if (!halves[set[a]].equality && lambda[a] < -1e-11L * refined_scale) return false;
    return primal_ok(1e-10L);
  };

  const int max_extra = n - static_cast<int>(forced.size());
  const int count = static_cast<int>(optional.size());
  std::vector<int> set = forced;
  std::vector<int> index;
  // Subsets of `optional` by increasing size, each at most one side of a constraint.
  for (int k = 0; k <= std::max(0, max_extra); ++k) {
    index.assign(k, 0);
    for (int a = 0; a < k; ++a) index[a] = a;
    while (true) {
      bool valid = true;
      for (int a = 1; a < k && valid; ++a)
        valid = halves[optional[index[a]]].constraint != halves[optional[index[a - 1]]].constraint;
      if (valid) {
        set.resize(forced.size());
        for (int a = 0; a < k; ++a) set.push_back(optional[index[a]]);
        if (try_set(set)) {
          out.feasible = true;
          out.x = x.cast<double>();
          out.objective = p.objective(out.x);
          return out;
        }
      }
      int a = k - 1;
      while (a >= 0 && index[a] == count - k + a) --a;
      if (a < 0) break;
      ++index[a];
      for (int b = a + 1; b < k; ++b) index[b] = index[b - 1] + 1;
    }
    if (k >= count) break;
  }
  return out;
}

double relative_x_error(const Eigen::VectorXd& x, const Eigen::VectorXd& reference) {
  return (x - reference).lpNorm<Eigen::Infinity>() /
         std::max(1e-3, reference.lpNorm<Eigen::Infinity>());
}

}  // namespace limbmpc::testing
