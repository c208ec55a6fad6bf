#include "qp/kkt.hpp"

#include <algorithm>
#include <cmath>

namespace limbmpc::qp {

double KktResiduals::worst() const {
  return std::max({stationarity, primal, dual, complementarity});
}

namespace {

// One constraint value v = a'x in [lo, hi] with multiplier y (positive at
// the upper side): accumulate its primal, dual and complementarity residuals.
void check(double v, double lo, double hi, double y, double row_scale, double y_scale,
           KktResiduals& r) {
  const double scale = std::max({1.0, row_scale, std::isfinite(lo) ? std::abs(lo) : 0.0,
                                 std::isfinite(hi) ? std::abs(hi) : 0.0});
  r.primal = std::max(r.primal, std::max({0.0, lo - v, v - hi}) / scale);
  // A positive multiplier needs a finite upper bound; a negative one a lower.
  if (y > 0.0 && !std::isfinite(hi)) r.dual = std::max(r.dual, y / y_scale);
  if (y < 0.0 && !std::isfinite(lo)) r.dual = std::max(r.dual, -y / y_scale);
  if (lo == hi) return;  // equality: any sign, always tight
  const double gap = y > 0.0 ? hi - v : (y < 0.0 ? v - lo : 0.0);
  if (std::isfinite(gap))
    r.complementarity = std::max(r.complementarity, std::abs(y) * std::abs(gap) / (y_scale * scale));
}

}  // namespace

KktResiduals kkt_residuals(const Problem& p, const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                           const Eigen::VectorXd& y_bounds) {
  KktWorkspace work;
  return kkt_residuals(p, x, y, y_bounds, work);
}

KktResiduals kkt_residuals(const Problem& p, const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                           const Eigen::VectorXd& y_bounds, KktWorkspace& work, double floor) {
  KktResiduals r;
  Eigen::VectorXd& hx = work.hx;
  Eigen::VectorXd& aty = work.aty;
  Eigen::VectorXd& grad = work.grad;
  hx.resize(x.size());
  aty.resize(x.size());
  grad.resize(x.size());
  hx.noalias() = p.H * x;
  if (p.rows() > 0) aty.noalias() = p.A.transpose() * y;
  else aty.setZero();
  grad = hx + p.g + aty + y_bounds;
  const double term_scale = std::max({floor, hx.lpNorm<Eigen::Infinity>(), p.g.lpNorm<Eigen::Infinity>(),
                                      aty.lpNorm<Eigen::Infinity>(), y_bounds.lpNorm<Eigen::Infinity>()});
  r.stationarity = term_scale > 0.0 ? grad.lpNorm<Eigen::Infinity>() / term_scale : 0.0;

  const double y_scale = std::max({floor, y.size() > 0 ? y.lpNorm<Eigen::Infinity>() : 0.0,
                                   y_bounds.lpNorm<Eigen::Infinity>()});
  for (int i = 0; i < p.rows(); ++i) {
    const double v = p.A.row(i).dot(x);
    const double row_scale = p.A.row(i).cwiseAbs().maxCoeff() * x.lpNorm<Eigen::Infinity>();
    check(v, p.l[i], p.u[i], y[i], row_scale, y_scale, r);
  }
  for (int j = 0; j < p.variables(); ++j)
    check(x[j], lower_bound(p, j), upper_bound(p, j), y_bounds[j], std::abs(x[j]), y_scale, r);
  return r;
}

}  // namespace limbmpc::qp
