#include "qp/active_set_solver.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace limbmpc::qp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Givens rotation (c, s) with [c s; -s c] [a; b] = [h; 0].
inline void givens(double a, double b, double& c, double& s, double& h) {
  h = std::sqrt(a * a + b * b);  // inputs are scaled to about 1: no overflow, and hypot is slow
  if (h == 0.0) {
    c = 1.0;
    s = 0.0;
  } else {
    c = a / h;
    s = b / h;
  }
}

// J <- J G' on columns i, i+1: keeps J'N consistent after G is applied on the left of J'N.
inline void rotate_columns(Eigen::MatrixXd& j, int i, double c, double s) {
  for (int row = 0; row < j.rows(); ++row) {
    const double a = j(row, i), b = j(row, i + 1);
    j(row, i) = c * a + s * b;
    j(row, i + 1) = -s * a + c * b;
  }
}

// Feasibility tolerance of one side, relative to its bound. An infinite side
// is never active and gets the plain tolerance: tol * |inf| would make every
// violation test on it inf/inf = NaN (or -inf * 0 with tol = 0).
inline double side_tolerance(double tol, double bound) {
  return std::isfinite(bound) ? tol * std::max(1.0, std::abs(bound)) : tol;
}

}  // namespace

void ActiveSetSolver::prepare(const Problem& p) {
  n_ = p.variables();
  m_ = p.rows();
  const int constraints = m_ + n_;
  if (static_cast<int>(kind_.size()) != constraints) kind_.resize(constraints);
  if (active_.capacity() < static_cast<std::size_t>(n_)) active_.reserve(n_);
  if (guess_.capacity() < static_cast<std::size_t>(n_)) guess_.reserve(n_);

  // Jacobi scaling; a zero diagonal (semidefinite H) keeps its variable's scale.
  scale_.resize(n_);
  g_.resize(n_);
  h_.resize(n_, n_);
  for (int j = 0; j < n_; ++j) scale_[j] = p.H(j, j) > 0.0 ? 1.0 / std::sqrt(p.H(j, j)) : 1.0;
  for (int j = 0; j < n_; ++j) {
    g_[j] = scale_[j] * p.g[j];
    for (int i = 0; i < n_; ++i) h_(i, j) = scale_[i] * p.H(i, j) * scale_[j];
  }

  a_.resize(m_, n_);
  row_norm_.resize(m_);
  lower_.resize(constraints);
  upper_.resize(constraints);
  tol_lower_.resize(constraints);
  tol_upper_.resize(constraints);
  trivially_infeasible_ = nullptr;
  const double tol = options_.feasibility_tolerance;
  for (int i = 0; i < m_; ++i) {
    double norm2 = 0.0;
    for (int j = 0; j < n_; ++j) {
      const double v = p.A(i, j) * scale_[j];
      a_(i, j) = v;
      norm2 += v * v;
    }
    const double norm = std::sqrt(norm2);
    row_norm_[i] = norm;
    const double lo = p.l[i], hi = p.u[i];
    if (!(norm > 1e-300)) {
      // An all-zero row constrains nothing, unless 0 lies outside [l, u].
      kind_[i] = Kind::none;
      if (lo > side_tolerance(tol, lo) || hi < -side_tolerance(tol, hi))
        trivially_infeasible_ = "a zero row of A has 0 outside [l, u]";
      lower_[i] = -kInf;
      upper_[i] = kInf;
      continue;
    }
    const double inv = 1.0 / norm;
    for (int j = 0; j < n_; ++j) a_(i, j) *= inv;
    lower_[i] = lo * inv;
    upper_[i] = hi * inv;
    // l = u = +-inf: no finite x meets it.
    if (lo == hi && std::isinf(lo)) trivially_infeasible_ = "a row of A has l = u = +-inf";
    if (lo == hi) kind_[i] = Kind::equality;
    else if (std::isinf(lo) && std::isinf(hi)) kind_[i] = Kind::none;
    else kind_[i] = Kind::inequality;
  }
  for (int j = 0; j < n_; ++j) {
    const int c = m_ + j;
    const double lo = lower_bound(p, j), hi = upper_bound(p, j);
    lower_[c] = lo / scale_[j];
    upper_[c] = hi / scale_[j];
    if (lo == hi && std::isinf(lo)) trivially_infeasible_ = "a variable has lb = ub = +-inf";
    if (lo == hi) kind_[c] = Kind::equality;
    else if (std::isinf(lo) && std::isinf(hi)) kind_[c] = Kind::none;
    else kind_[c] = Kind::inequality;
  }
  for (int c = 0; c < constraints; ++c) {
    tol_lower_[c] = side_tolerance(tol, lower_[c]);
    tol_upper_[c] = side_tolerance(tol, upper_[c]);
  }
  if (static_cast<int>(is_active_.size()) != constraints) is_active_.resize(constraints);

  x_.resize(n_);
  ax_.resize(m_);
  d_.resize(n_);
  z_.resize(n_);
  rvec_.resize(n_);
  u_.resize(n_ + 1);
  w_.resize(n_);
  work_.resize(n_);
  max_iterations_ = options_.max_iterations > 0 ? options_.max_iterations : 10 * (n_ + m_) + 100;
}

bool ActiveSetSolver::factorise(const Eigen::MatrixXd& h) {
  // Cholesky H = L L' by hand: for the MPC's 4 x 4 this beats the blocked
  // library routine several times over.
  chol_.resize(n_, n_);
  double smallest = kInf, largest = 0.0;
  for (int j = 0; j < n_; ++j) {
    double d = h(j, j);
    for (int k = 0; k < j; ++k) d -= chol_(j, k) * chol_(j, k);
    if (!(d > 0.0)) return false;
    const double pivot = std::sqrt(d);
    chol_(j, j) = pivot;
    smallest = std::min(smallest, pivot);
    largest = std::max(largest, pivot);
    for (int i = j + 1; i < n_; ++i) {
      double v = h(i, j);
      for (int k = 0; k < j; ++k) v -= chol_(i, k) * chol_(j, k);
      chol_(i, j) = v / pivot;
    }
  }
  if (!(smallest > 1e-7 * largest)) return false;  // pivot^2 below 1e-14 of the largest
  // J0 = L^-T, upper triangular: L' J0 = I column by column.
  j0_.setZero(n_, n_);
  for (int c = 0; c < n_; ++c) {
    j0_(c, c) = 1.0 / chol_(c, c);
    for (int i = c - 1; i >= 0; --i) {
      double v = 0.0;
      for (int k = i + 1; k <= c; ++k) v += chol_(k, i) * j0_(k, c);
      j0_(i, c) = -v / chol_(i, i);
    }
  }
  return true;
}

double ActiveSetSolver::bound(int k) const {
  const int c = constraint_of(k);
  return upper_of(k) ? -upper_[c] : lower_[c];
}

double ActiveSetSolver::slack(int k) const {
  const int c = constraint_of(k);
  const double value = c < m_ ? ax_[c] : x_[c - m_];
  return upper_of(k) ? upper_[c] - value : value - lower_[c];
}

double ActiveSetSolver::tolerance(int k) const {
  return upper_of(k) ? tol_upper_[constraint_of(k)] : tol_lower_[constraint_of(k)];
}

void ActiveSetSolver::update_row_values() {
  for (int i = 0; i < m_; ++i) {
    double v = 0.0;
    for (int j = 0; j < n_; ++j) v += a_(i, j) * x_[j];
    ax_[i] = v;
  }
}

void ActiveSetSolver::dual_direction(int k) {
  const int c = constraint_of(k);
  const double sign = upper_of(k) ? -1.0 : 1.0;
  if (c < m_) {
    for (int i = 0; i < n_; ++i) {
      double v = 0.0;
      for (int r = 0; r < n_; ++r) v += j_(r, i) * a_(c, r);
      d_[i] = sign * v;
    }
  } else {
    for (int i = 0; i < n_; ++i) d_[i] = sign * j_(c - m_, i);
  }
}

void ActiveSetSolver::add_constraint(int k) {
  // Rotate d so that only its first q+1 entries are nonzero, then it is the
  // new column of R.
  for (int i = n_ - 1; i > q_; --i) {
    double c, s, h;
    givens(d_[i - 1], d_[i], c, s, h);
    d_[i - 1] = h;
    d_[i] = 0.0;
    rotate_columns(j_, i - 1, c, s);
  }
  for (int i = 0; i <= q_; ++i) r_(i, q_) = d_[i];
  active_.push_back(k);
  is_active_[constraint_of(k)] = 1;
  ++q_;
}

void ActiveSetSolver::drop_constraint(int position) {
  // Remove the column, then restore R's triangular shape row pair by row pair.
  for (int col = position; col < q_ - 1; ++col)
    for (int i = 0; i <= col + 1; ++i) r_(i, col) = r_(i, col + 1);
  for (int i = 0; i < q_; ++i) r_(i, q_ - 1) = 0.0;
  for (int col = position; col < q_ - 1; ++col) {
    double c, s, h;
    givens(r_(col, col), r_(col + 1, col), c, s, h);
    r_(col, col) = h;
    r_(col + 1, col) = 0.0;
    for (int k = col + 1; k < q_ - 1; ++k) {
      const double a = r_(col, k), b = r_(col + 1, k);
      r_(col, k) = c * a + s * b;
      r_(col + 1, k) = -s * a + c * b;
    }
    rotate_columns(j_, col, c, s);
  }
  is_active_[constraint_of(active_[position])] = 0;
  active_.erase(active_.begin() + position);
  for (int i = position; i < q_ - 1; ++i) u_[i] = u_[i + 1];
  --q_;
}

void ActiveSetSolver::solve_from_factorisation(const Eigen::VectorXd& g) {
  // With x = J y: the active rows fix y1 = R^-T b_A, the free part minimises,
  // y2 = -J2'g, and the multipliers follow from J1'(Hx + g) = R u.
  for (int i = 0; i < n_; ++i) {
    double v = 0.0;
    for (int r = 0; r < n_; ++r) v += j_(r, i) * g[r];
    w_[i] = v;
  }
  for (int i = 0; i < q_; ++i) {
    double v = bound(active_[i]);
    for (int k = 0; k < i; ++k) v -= r_(k, i) * work_[k];
    work_[i] = v / r_(i, i);
  }
  for (int i = q_; i < n_; ++i) work_[i] = -w_[i];
  for (int r = 0; r < n_; ++r) {
    double v = 0.0;
    for (int i = 0; i < n_; ++i) v += j_(r, i) * work_[i];
    x_[r] = v;
  }
  for (int i = q_ - 1; i >= 0; --i) {
    double v = work_[i] + w_[i];
    for (int k = i + 1; k < q_; ++k) v -= r_(i, k) * u_[k];
    u_[i] = v / r_(i, i);
  }
  update_row_values();
}

Status ActiveSetSolver::solve_strict(const Eigen::VectorXd& g, const ActiveSet* warm) {
  // max_iterations caps this one solve; its count is added to the total on
  // every way out.
  struct Tally {
    int& total;
    int count = 0;
    ~Tally() { total += count; }
  } tally{iterations_};
  const auto over_cap = [&] { return ++tally.count > max_iterations_; };
  j_ = j0_;
  r_.setZero(n_, n_);
  active_.clear();
  std::fill(is_active_.begin(), is_active_.end(), 0);
  q_ = 0;

  // Start from the equalities and the warm guess, factorised directly;
  // dependent members are left for the main loop to judge.
  auto try_add = [&](int k) {
    if (q_ >= n_ || is_active_[constraint_of(k)]) return;
    dual_direction(k);
    const double full = d_.norm(), free = d_.tail(n_ - q_).norm();
    if (free > options_.dependency_tolerance * full) add_constraint(k);
  };
  for (int c = 0; c < m_ + n_; ++c)
    if (is_equality(c)) try_add(id(c, false));
  if (warm != nullptr)
    for (const ActiveConstraint& w : *warm)
      if (w.index >= 0 && w.index < m_ + n_ && kind_[w.index] == Kind::inequality &&
          std::isfinite(w.upper ? upper_[w.index] : lower_[w.index]))
        try_add(id(w.index, w.upper));
  solve_from_factorisation(g);
  for (;;) {
    int worst = -1;
    for (int i = 0; i < q_; ++i)
      if (!is_equality(constraint_of(active_[i])) && u_[i] < 0.0 &&
          (worst < 0 || u_[i] < u_[worst]))
        worst = i;
    if (worst < 0) break;
    drop_constraint(worst);
    solve_from_factorisation(g);
  }

  for (;;) {
    if (over_cap()) return Status::max_iterations;
    // The most violated constraint, relative to its tolerance.
    int p = -1;
    double worst = 1.0;
    for (int c = 0; c < m_ + n_; ++c) {
      if (kind_[c] == Kind::none || is_active_[c]) continue;
      const double value = c < m_ ? ax_[c] : x_[c - m_];
      // An infinite side gives -inf here: never a candidate.
      const double below = (lower_[c] - value) / tol_lower_[c];
      const double above = (value - upper_[c]) / tol_upper_[c];
      if (below > worst) {
        worst = below;
        p = id(c, false);
      }
      if (above > worst) {
        worst = above;
        p = id(c, true);
      }
    }
    if (p < 0) break;

    double s_p = slack(p);
    double u_plus = 0.0;
    for (;;) {
      dual_direction(p);
      const double full = d_.norm();
      const double free_norm = d_.tail(n_ - q_).norm();
      const bool dependent = q_ == n_ || free_norm <= options_.dependency_tolerance * full;
      // Dual direction r = R^-1 d1 and primal direction z = J2 d2.
      for (int i = q_ - 1; i >= 0; --i) {
        double v = d_[i];
        for (int k = i + 1; k < q_; ++k) v -= r_(i, k) * rvec_[k];
        rvec_[i] = v / r_(i, i);
      }
      double t_dual = kInf;
      int blocking = -1;
      for (int i = 0; i < q_; ++i) {
        if (is_equality(constraint_of(active_[i])) || rvec_[i] <= 0.0) continue;
        const double ratio = u_[i] / rvec_[i];
        if (ratio < t_dual) {
          t_dual = ratio;
          blocking = i;
        }
      }
      double t_primal = kInf;
      double curvature = 0.0;
      if (!dependent) {
        for (int r = 0; r < n_; ++r) {
          double v = 0.0;
          for (int i = q_; i < n_; ++i) v += j_(r, i) * d_[i];
          z_[r] = v;
        }
        curvature = free_norm * free_norm;  // z'n_p
        t_primal = -s_p / curvature;
      }
      // Never backwards: a multiplier or slack that rounding left just past
      // zero gives a negative ratio.
      const double t = std::max(0.0, std::min(t_dual, t_primal));
      if (!std::isfinite(t)) return Status::infeasible;

      for (int i = 0; i < q_; ++i) u_[i] -= t * rvec_[i];
      u_plus += t;
      if (dependent) {
        drop_constraint(blocking);
        if (over_cap()) return Status::max_iterations;
        continue;
      }
      for (int r = 0; r < n_; ++r) x_[r] += t * z_[r];
      update_row_values();
      s_p += t * curvature;
      if (t_primal <= t_dual) {
        add_constraint(p);
        u_[q_ - 1] = u_plus;
        break;
      }
      drop_constraint(blocking);
      if (over_cap()) return Status::max_iterations;
    }
  }
  solve_from_factorisation(g);
  return Status::optimal;
}

Status ActiveSetSolver::solve_semidefinite(const ActiveSet* warm) {
  // Only reached when Cholesky fails. The eigenvalue solver and every
  // vector below are members: a repeated solve of one size allocates nothing.
  eigen_.compute(h_, Eigen::EigenvaluesOnly);
  const double largest = std::max(1.0, h_.diagonal().cwiseAbs().maxCoeff());
  if (eigen_.info() != Eigen::Success || eigen_.eigenvalues().minCoeff() < -1e-10 * largest)
    return Status::non_convex;

  const double rho = options_.proximal_weight * largest;
  h_reg_ = h_;
  h_reg_.diagonal().array() += rho;
  if (!factorise(h_reg_)) return Status::failed;

  guess_.clear();
  if (warm != nullptr) guess_.insert(guess_.end(), warm->begin(), warm->end());
  x_prev_.setZero(n_);
  direction_.resize(n_);
  hd_.resize(n_);
  double last_step = kInf;
  int stalls = 0;
  // Rounds have their own counter and cap; each inner solve has max_iterations.
  for (proximal_iterations_ = 0; proximal_iterations_ < options_.max_proximal_iterations;) {
    ++proximal_iterations_;
    g_prox_ = g_ - rho * x_prev_;
    const Status status = solve_strict(g_prox_, &guess_);
    if (status != Status::optimal) return status;
    direction_ = x_ - x_prev_;
    const double step = direction_.lpNorm<Eigen::Infinity>();
    // Relative to x itself: a floor of 1 ended a problem of tiny scale at
    // its first round, far from its solution.
    const double size = std::max(x_.lpNorm<Eigen::Infinity>(), x_prev_.lpNorm<Eigen::Infinity>());
    if (step <= options_.proximal_tolerance * size) return Status::optimal;
    // Unbounded: equal steps along a direction of zero curvature that lowers
    // the objective, and that no finite constraint side blocks.
    hd_.noalias() = h_ * direction_;
    if (step >= 0.99 * last_step && hd_.lpNorm<Eigen::Infinity>() <= 1e-9 * largest * step &&
        g_.dot(direction_) < 0.0 && !blocked_along(direction_)) {
      if (++stalls >= 3) return Status::unbounded;
    } else {
      stalls = 0;
    }
    last_step = step;
    x_prev_ = x_;
    copy_active_set(guess_);
  }
  return Status::max_iterations;
}

bool ActiveSetSolver::blocked_along(const Eigen::VectorXd& direction) const {
  // Scaled rows are unit length, so a'd compares with |d| directly.
  const double tiny = 1e-12 * direction.lpNorm<Eigen::Infinity>();
  for (int c = 0; c < m_ + n_; ++c) {
    if (kind_[c] == Kind::none) continue;
    double rate;
    if (c < m_) {
      rate = 0.0;
      for (int j = 0; j < n_; ++j) rate += a_(c, j) * direction[j];
    } else {
      rate = direction[c - m_];
    }
    if ((rate > tiny && std::isfinite(upper_[c])) || (rate < -tiny && std::isfinite(lower_[c]))) return true;
  }
  return false;
}

void ActiveSetSolver::copy_active_set(ActiveSet& out) const {
  out.clear();
  for (int i = 0; i < q_; ++i) out.push_back({constraint_of(active_[i]), upper_of(active_[i])});
}

void ActiveSetSolver::write_result(const Problem& p, Status status, Result& out) const {
  out.status = status;
  out.iterations = iterations_;
  out.proximal_iterations = proximal_iterations_;
  out.relaxed.clear();
  out.message.clear();
  out.x.resize(n_);
  for (int j = 0; j < n_; ++j) out.x[j] = scale_[j] * x_[j];
  double objective = 0.0;  // by hand: Problem::objective makes a temporary
  for (int j = 0; j < n_; ++j) {
    double hx = 0.0;
    for (int i = 0; i < n_; ++i) hx += p.H(j, i) * out.x[i];
    objective += out.x[j] * (0.5 * hx + p.g[j]);
  }
  out.objective = objective;
  out.y.setZero(m_);
  out.y_bounds.setZero(n_);
  out.active.clear();
  // In scaled space H~x + g~ = sum u_k n_k; unscale into H x + g + A'y + y_b = 0.
  for (int i = 0; i < q_; ++i) {
    const int c = constraint_of(active_[i]);
    const bool upper = upper_of(active_[i]);
    double multiplier = upper ? u_[i] : -u_[i];
    bool side_upper = upper;
    if (is_equality(c)) {
      side_upper = false;
    } else if (multiplier == 0.0) {
      multiplier = 0.0;  // weakly active: keep the side it was added on
    }
    if (c < m_) out.y[c] = multiplier / row_norm_[c];
    else out.y_bounds[c - m_] = multiplier / scale_[c - m_];
    out.active.push_back({c, side_upper});
  }
}

void ActiveSetSolver::solve(const Problem& problem, Result& out, const ActiveSet* warm) {
  validate(problem);
  prepare(problem);
  iterations_ = 0;
  proximal_iterations_ = 0;
  q_ = 0;
  active_.clear();
  x_.setZero();
  if (trivially_infeasible_ != nullptr) {
    write_result(problem, Status::infeasible, out);
    out.message = trivially_infeasible_;
    return;
  }
  Status status;
  if (factorise(h_)) status = solve_strict(g_, warm);
  else status = solve_semidefinite(warm);
  write_result(problem, status, out);
  if (status == Status::optimal) check_kkt(problem, out);
}

void ActiveSetSolver::check_kkt(const Problem& problem, Result& out) {
  // Stationarity and the multipliers' signs relative to the problem's own
  // gradient (a floor of 1 would pass anything of a tiny problem);
  // feasibility as the solver's feasibility_tolerance means it.
  const KktResiduals k =
      kkt_residuals(problem, out.x, out.y, out.y_bounds, kkt_, std::numeric_limits<double>::min());
  if (k.worst() <= options_.kkt_tolerance) return;  // NaN fails too
  out.status = Status::failed;
  char text[200];
  std::snprintf(text, sizeof text,
                "KKT check failed (tolerance %.3g): stationarity %.3g, primal %.3g, dual %.3g, complementarity %.3g",
                options_.kkt_tolerance, k.stationarity, k.primal, k.dual, k.complementarity);
  out.message = text;
}

}  // namespace limbmpc::qp
