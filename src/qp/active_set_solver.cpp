#include "qp/active_set_solver.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace limbmpc::qp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Givens rotation (c, s) with [c s; -s c] [a; b] = [h; 0].
inline void givens(double a, double b, double& c, double& s, double& h) {
  h = std::hypot(a, b);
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

}  // namespace

void ActiveSetSolver::prepare(const Problem& p) {
  n_ = p.variables();
  m_ = p.rows();
  const int constraints = m_ + n_;
  if (static_cast<int>(kind_.size()) != constraints) kind_.resize(constraints);
  if (active_.capacity() < static_cast<std::size_t>(n_)) active_.reserve(n_);

  // Jacobi scaling; a zero diagonal (semidefinite H) keeps its variable's scale.
  scale_.resize(n_);
  for (int j = 0; j < n_; ++j) scale_[j] = p.H(j, j) > 0.0 ? 1.0 / std::sqrt(p.H(j, j)) : 1.0;
  h_ = scale_.asDiagonal() * p.H * scale_.asDiagonal();
  g_ = scale_.cwiseProduct(p.g);

  a_.resize(m_, n_);
  row_norm_.resize(m_);
  lower_.resize(constraints);
  upper_.resize(constraints);
  trivially_infeasible_ = false;
  for (int i = 0; i < m_; ++i) {
    a_.row(i) = p.A.row(i).cwiseProduct(scale_.transpose());
    const double norm = a_.row(i).norm();
    row_norm_[i] = norm;
    const double lo = p.l[i], hi = p.u[i];
    if (norm == 0.0 || norm < 1e-300) {
      // An all-zero row constrains nothing, unless 0 lies outside [l, u].
      kind_[i] = Kind::none;
      const double tol = options_.feasibility_tolerance;
      if (lo > tol * std::max(1.0, std::abs(lo)) || hi < -tol * std::max(1.0, std::abs(hi)))
        trivially_infeasible_ = true;
      lower_[i] = -kInf;
      upper_[i] = kInf;
      continue;
    }
    a_.row(i) /= norm;
    lower_[i] = lo / norm;
    upper_[i] = hi / norm;
    if (lo == hi) kind_[i] = Kind::equality;
    else if (std::isinf(lo) && std::isinf(hi)) kind_[i] = Kind::none;
    else kind_[i] = Kind::inequality;
  }
  for (int j = 0; j < n_; ++j) {
    const int c = m_ + j;
    const double lo = lower_bound(p, j), hi = upper_bound(p, j);
    lower_[c] = lo / scale_[j];
    upper_[c] = hi / scale_[j];
    if (lo == hi) kind_[c] = Kind::equality;
    else if (std::isinf(lo) && std::isinf(hi)) kind_[c] = Kind::none;
    else kind_[c] = Kind::inequality;
  }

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
  chol_ = h;
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(chol_);
  if (llt.info() != Eigen::Success) return false;
  double smallest = kInf, largest = 0.0;
  for (int j = 0; j < n_; ++j) {
    smallest = std::min(smallest, chol_(j, j));
    largest = std::max(largest, chol_(j, j));
  }
  if (!(smallest > 1e-7 * largest)) return false;  // pivot^2 below 1e-14 of the largest
  // J0 = L^-T: solve L' J0 = I (upper triangular).
  j0_.setIdentity(n_, n_);
  chol_.triangularView<Eigen::Lower>().transpose().solveInPlace(j0_);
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
  return options_.feasibility_tolerance * std::max(1.0, std::abs(bound(k)));
}

void ActiveSetSolver::dual_direction(int k) {
  const int c = constraint_of(k);
  const double sign = upper_of(k) ? -1.0 : 1.0;
  if (c < m_) d_.noalias() = sign * (j_.transpose() * a_.row(c).transpose());
  else d_ = sign * j_.row(c - m_).transpose();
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
  active_.erase(active_.begin() + position);
  for (int i = position; i < q_ - 1; ++i) u_[i] = u_[i + 1];
  --q_;
}

void ActiveSetSolver::solve_from_factorisation(const Eigen::VectorXd& g) {
  // With x = J y: the active rows fix y1 = R^-T b_A, the free part minimises,
  // y2 = -J2'g, and the multipliers follow from J1'(Hx + g) = R u.
  w_.noalias() = j_.transpose() * g;
  for (int i = 0; i < q_; ++i) {
    double v = bound(active_[i]);
    for (int k = 0; k < i; ++k) v -= r_(k, i) * work_[k];
    work_[i] = v / r_(i, i);
  }
  for (int i = q_; i < n_; ++i) work_[i] = -w_[i];
  x_.noalias() = j_ * work_;
  for (int i = q_ - 1; i >= 0; --i) {
    double v = work_[i] + w_[i];
    for (int k = i + 1; k < q_; ++k) v -= r_(i, k) * u_[k];
    u_[i] = v / r_(i, i);
  }
  if (m_ > 0) ax_.noalias() = a_ * x_;
}

Status ActiveSetSolver::solve_strict(const Eigen::VectorXd& g, const ActiveSet* warm) {
  j_ = j0_;
  r_.setZero(n_, n_);
  active_.clear();
  q_ = 0;

  // Start from the equalities and the warm guess, factorised directly;
  // dependent members are left for the main loop to judge.
  auto try_add = [&](int k) {
    if (q_ >= n_) return;
    for (int a : active_)
      if (constraint_of(a) == constraint_of(k)) return;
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
    if (++iterations_ > max_iterations_) return Status::max_iterations;
    // The most violated constraint, relative to its tolerance.
    int p = -1;
    double worst = 0.0;
    for (int c = 0; c < m_ + n_; ++c) {
      if (kind_[c] == Kind::none) continue;
      bool active = false;
      for (int i = 0; i < q_; ++i) active |= constraint_of(active_[i]) == c;
      if (active) continue;
      for (const bool upper : {false, true}) {
        const int k = id(c, upper);
        const double violation = -slack(k) / tolerance(k);
        if (violation > 1.0 && violation > worst) {
          worst = violation;
          p = k;
        }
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
        z_.noalias() = j_.rightCols(n_ - q_) * d_.tail(n_ - q_);
        curvature = free_norm * free_norm;  // z'n_p
        t_primal = -s_p / curvature;
      }
      const double t = std::min(t_dual, t_primal);
      if (!std::isfinite(t)) return Status::infeasible;

      for (int i = 0; i < q_; ++i) u_[i] -= t * rvec_[i];
      u_plus += t;
      if (dependent) {
        drop_constraint(blocking);
        if (++iterations_ > max_iterations_) return Status::max_iterations;
        continue;
      }
      x_ += t * z_;
      if (m_ > 0) ax_.noalias() = a_ * x_;
      s_p += t * curvature;
      if (t_primal <= t_dual) {
        add_constraint(p);
        u_[q_ - 1] = u_plus;
        break;
      }
      drop_constraint(blocking);
      if (++iterations_ > max_iterations_) return Status::max_iterations;
    }
  }
  solve_from_factorisation(g);
  return Status::optimal;
}

Status ActiveSetSolver::solve_semidefinite(const ActiveSet* warm) {
  // Only reached when Cholesky fails, so the eigenvalues' cost is no concern.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(h_, Eigen::EigenvaluesOnly);
  const double largest = std::max(1.0, h_.diagonal().cwiseAbs().maxCoeff());
  if (eigen.info() != Eigen::Success || eigen.eigenvalues().minCoeff() < -1e-10 * largest)
    return Status::non_convex;

  const double rho = options_.proximal_weight * largest;
  Eigen::MatrixXd regularised = h_;
  regularised.diagonal().array() += rho;
  if (!factorise(regularised)) return Status::failed;

  ActiveSet guess = warm != nullptr ? *warm : ActiveSet{};
  x_prev_.setZero(n_);
  double last_step = kInf;
  int stalls = 0;
  for (int outer = 0; outer < options_.max_proximal_iterations; ++outer) {
    g_prox_ = g_ - rho * x_prev_;
    const Status status = solve_strict(g_prox_, &guess);
    if (status != Status::optimal) return status;
    const double step = (x_ - x_prev_).lpNorm<Eigen::Infinity>();
    const double size = std::max(1.0, x_.lpNorm<Eigen::Infinity>());
    if (step <= options_.proximal_tolerance * size) return Status::optimal;
    // Unbounded: equal steps along a direction of zero curvature that lowers the objective.
    const Eigen::VectorXd direction = x_ - x_prev_;
    if (step >= 0.99 * last_step && (h_ * direction).lpNorm<Eigen::Infinity>() <= 1e-9 * largest * step &&
        g_.dot(direction) < 0.0) {
      if (++stalls >= 3) return Status::unbounded;
    } else {
      stalls = 0;
    }
    last_step = step;
    x_prev_ = x_;
    guess = current_active_set();
  }
  return Status::max_iterations;
}

ActiveSet ActiveSetSolver::current_active_set() const {
  ActiveSet s;
  for (int i = 0; i < q_; ++i) s.push_back({constraint_of(active_[i]), upper_of(active_[i])});
  return s;
}

void ActiveSetSolver::write_result(const Problem& p, Status status, Result& out) const {
  out.status = status;
  out.iterations = iterations_;
  out.relaxed.clear();
  out.message.clear();
  out.x = scale_.cwiseProduct(x_);
  out.objective = p.objective(out.x);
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
  q_ = 0;
  active_.clear();
  x_.setZero();
  if (trivially_infeasible_) {
    write_result(problem, Status::infeasible, out);
    out.message = "a zero row of A has 0 outside [l, u]";
    return;
  }
  Status status;
  if (factorise(h_)) status = solve_strict(g_, warm);
  else status = solve_semidefinite(warm);
  write_result(problem, status, out);
}

}  // namespace limbmpc::qp
