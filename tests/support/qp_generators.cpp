#include "support/paper_leg.hpp"
#include "support/qp_generators.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>

#include "limb/equilibrium.hpp"
#include "limb/linearisation.hpp"

namespace limbmpc::testing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
double log_uniform(std::mt19937& rng, double lo, double hi) {
  return std::exp(uniform(rng, std::log(lo), std::log(hi)));
}
Eigen::MatrixXd random_matrix(std::mt19937& rng, int r, int c) {
  Eigen::MatrixXd m(r, c);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j) m(i, j) = uniform(rng, -1, 1);
  return m;
}
Eigen::VectorXd random_vector(std::mt19937& rng, int n, double scale = 1.0) {
  return random_matrix(rng, n, 1) * scale;
}
// Symmetric positive definite with eigenvalues spread log-uniformly over `condition`.
Eigen::MatrixXd random_spd(std::mt19937& rng, int n, double condition) {
  const Eigen::MatrixXd q = random_matrix(rng, n, n).householderQr().householderQ();
  Eigen::VectorXd eig(n);
  for (int i = 0; i < n; ++i) eig[i] = n == 1 ? 1.0 : std::pow(condition, -double(i) / (n - 1));
  Eigen::MatrixXd h = q * eig.asDiagonal() * q.transpose();
  return 0.5 * (h + h.transpose());
}

}  // namespace

namespace {

limb::LimbParams leg(double stiffness, double mass_scale, double length_scale,
                     limb::GravityForm form) {
  limb::LimbParams p = testing::paper_leg();
  p.gravity_form = form;
  for (auto& link : p.links) {
    link.mass *= mass_scale;
    link.length *= length_scale;
  }
  for (auto& c : p.contacts) {
    c.stiffness = limb::Mat2::Identity() * stiffness;
    c.distance = std::min(c.distance, p.links[c.link].length);
  }
  return p;
}

}  // namespace

MpcState random_mpc_state(std::mt19937& rng, bool paper_weights) {
  MpcState s;
  s.stiffness = std::array<double, 3>{500.0, 1000.0, 2000.0}[rng() % 3];
  s.mass_scale = uniform(rng, 0.85, 1.15);
  s.length_scale = uniform(rng, 0.85, 1.15);
  const limb::LimbModel truth(leg(s.stiffness, 1.0, 1.0, limb::GravityForm::energy_gradient));
  s.q.resize(2);
  s.q[0] = uniform(rng, 0.0, 1.6);
  s.q[1] = s.q[0] + uniform(rng, -1.7, -0.02);
  // Paddles push along the inward normal (the normal-only holding force),
  // then perturb within (mostly) the friction cone.
  const limb::ContactVector normals = truth.contact_normals(s.q);
  const limb::ContactVector tangents = truth.contact_tangents(s.q);
  const limb::ContactVector hold = limb::normal_holding_force(truth, s.q);
  double lambda[2];
  for (int i = 0; i < 2; ++i) lambda[i] = -normals.segment<2>(2 * i).dot(hold.segment<2>(2 * i));
  s.force.resize(4);
  for (int i = 0; i < 2; ++i) {
    const double normal = lambda[i] + uniform(rng, -5, 5);
    const double shear = uniform(rng, -0.2, 0.2) * std::abs(normal);
    s.force.segment<2>(2 * i) = -normal * normals.segment<2>(2 * i) + shear * tangents.segment<2>(2 * i);
  }
  s.dq_des.resize(2);
  s.dq_des << uniform(rng, -0.05, 0.05), uniform(rng, -0.05, 0.05);
  if (!paper_weights) {
    s.weights.alpha = log_uniform(rng, 1.0, 5e9);
    s.weights.beta = log_uniform(rng, 1.0, 1000.0);
    s.weights.gamma = log_uniform(rng, 0.1, 10.0);
  }
  return s;
}

void drift(std::mt19937& rng, MpcState& s) {
  for (int k = 0; k < 2; ++k) {
    s.q[k] += uniform(rng, -0.004, 0.004);
    s.dq_des[k] = std::clamp(s.dq_des[k] + uniform(rng, -0.004, 0.004), -0.05, 0.05);
  }
  for (int k = 0; k < s.force.size(); ++k) s.force[k] += uniform(rng, -1.0, 1.0);
}

qp::Problem build_mpc_qp(const MpcState& s) {
  const limb::LimbModel model(leg(s.stiffness, s.mass_scale, s.length_scale, limb::GravityForm::paper_eq20));
  limb::LinearisationOptions options;
  options.max_condition_number = 1e12;
  const limb::Linearisation lin = limb::linearise(model, s.q, options);
  const mpc::QpInputs in{s.q, s.force, s.dq_des};
  qp::Problem p;
  mpc::assemble_fig2_qp(model, lin, in, s.weights, testing::paper_limits(), p);
  return p;
}

qp::Problem mpc_shaped_qp(std::mt19937& rng) { return build_mpc_qp(random_mpc_state(rng, false)); }

qp::Problem random_dense_qp(std::mt19937& rng, int n, int m, double condition, bool equalities) {
  qp::Problem p;
  p.H = random_spd(rng, n, condition) * log_uniform(rng, 1e-2, 1e4);
  p.g = random_vector(rng, n, log_uniform(rng, 0.1, 100.0));
  p.A = random_matrix(rng, m, n);
  for (int i = 0; i < m; ++i) p.A.row(i) *= log_uniform(rng, 0.1, 10.0);
  const Eigen::VectorXd feasible = random_vector(rng, n);
  const Eigen::VectorXd ax = p.A * feasible;
  p.l.resize(m);
  p.u.resize(m);
  for (int i = 0; i < m; ++i) {
    const int kind = static_cast<int>(rng() % 6);
    const double below = log_uniform(rng, 1e-3, 2.0), above = log_uniform(rng, 1e-3, 2.0);
    p.l[i] = kind == 0 ? -kInf : ax[i] - below;
    p.u[i] = kind == 1 ? kInf : ax[i] + above;
    if (equalities && kind == 2 && i < n - 1) p.l[i] = p.u[i] = ax[i];
  }
  p.lb.resize(n);
  p.ub.resize(n);
  for (int j = 0; j < n; ++j) {
    const int kind = static_cast<int>(rng() % 4);
    p.lb[j] = kind == 0 ? -kInf : feasible[j] - log_uniform(rng, 1e-2, 2.0);
    p.ub[j] = kind == 1 ? kInf : feasible[j] + log_uniform(rng, 1e-2, 2.0);
  }
  return p;
}

KnownSolution degenerate_qp(std::mt19937& rng, int n, Degeneracy kind) {
  // x* with constraints tight at x*: g is chosen so that H x* + g = sum of
  // active normals times nonnegative multipliers (some exactly zero).
  KnownSolution out;
  qp::Problem& p = out.problem;
  p.H = random_spd(rng, n, log_uniform(rng, 1.0, 1e4));
  out.x = random_vector(rng, n);
  const int base = std::max(1, n - 1);
  Eigen::MatrixXd rows = random_matrix(rng, base, n);
  std::vector<Eigen::RowVectorXd> tight;
  for (int i = 0; i < base; ++i) tight.push_back(rows.row(i));
  switch (kind) {
    case Degeneracy::duplicate_rows:
      tight.push_back(tight[0]);
      tight.push_back(tight[0]);
      break;
    case Degeneracy::parallel_rows:
      tight.push_back(3.7 * tight[0]);
      if (base > 1) tight.push_back(0.25 * tight[1]);
      break;
    case Degeneracy::redundant_rows:  // tight combinations of tight rows
      tight.push_back(tight[0] + (base > 1 ? tight[1] : tight[0]));
      tight.push_back(0.5 * tight[0] + 2.0 * tight[base - 1]);
      break;
    case Degeneracy::crowded_vertex:  // 2n rows through one point
      for (int i = 0; i < n + 1; ++i) tight.push_back(random_matrix(rng, 1, n));
      break;
  }
  const int tight_count = static_cast<int>(tight.size());
  const int slack_count = 3;
  p.A.resize(tight_count + slack_count, n);
  p.l.resize(tight_count + slack_count);
  p.u.resize(tight_count + slack_count);
  Eigen::VectorXd gradient = -p.H * out.x;  // -(H x*) + A'lambda... built below
  for (int i = 0; i < tight_count; ++i) {
    p.A.row(i) = tight[i];
    const double v = tight[i].dot(out.x);
    // Lower side tight; multiplier positive on some rows, zero on others.
    p.l[i] = v;
    p.u[i] = (i % 3 == 2) ? kInf : v + uniform(rng, 0.5, 2.0);
    const double multiplier = (i % 2 == 0) ? uniform(rng, 0.1, 5.0) : 0.0;
    gradient += multiplier * tight[i].transpose();  // H x + g = sum lambda a_i (lower sides)
  }
  for (int i = 0; i < slack_count; ++i) {
    const int r = tight_count + i;
    p.A.row(r) = random_matrix(rng, 1, n);
    const double v = p.A.row(r).dot(out.x);
    p.l[r] = v - uniform(rng, 0.5, 2.0);
    p.u[r] = v + uniform(rng, 0.5, 2.0);
  }
  p.g = gradient;
  return out;
}

KnownSolution semidefinite_qp(std::mt19937& rng, int n) {
  KnownSolution out;
  qp::Problem& p = out.problem;
  const int rank = std::max(1, n / 2);
  const Eigen::MatrixXd factor = random_matrix(rng, rank, n);
  p.H = factor.transpose() * factor;
  p.H = 0.5 * (p.H + p.H.transpose()).eval();
  // A vertex: every variable at one of its bounds, all multipliers positive,
  // so the solution is unique although H is singular.
  out.x = random_vector(rng, n);
  p.lb.resize(n);
  p.ub.resize(n);
  Eigen::VectorXd y_bounds(n);
  for (int j = 0; j < n; ++j) {
    const bool at_upper = rng() % 2 == 0;
    const double width = uniform(rng, 0.5, 2.0);
    p.lb[j] = at_upper ? out.x[j] - width : out.x[j];
    p.ub[j] = at_upper ? out.x[j] : out.x[j] + width;
    y_bounds[j] = (at_upper ? 1.0 : -1.0) * uniform(rng, 0.1, 3.0);
  }
  p.g = -p.H * out.x - y_bounds;  // H x + g + y_b = 0
  p.A.resize(1, n);
  p.A.row(0) = random_matrix(rng, 1, n);
  const double v = p.A.row(0).dot(out.x);
  p.l.resize(1);
  p.u.resize(1);
  p.l[0] = v - 1.0;
  p.u[0] = v + 1.0;
  return out;
}

qp::Problem infeasible_qp(std::mt19937& rng, int n, int m) {
  qp::Problem p = random_dense_qp(rng, n, m, 100.0, false);
  const int k = std::min(m - 1, std::max(1, n));
  Eigen::RowVectorXd combination = Eigen::RowVectorXd::Zero(n);
  double bound_sum = 0.0;
  for (int i = 0; i < k; ++i) {
    const double lambda = uniform(rng, 0.2, 2.0);
    p.u[i] = kInf;
    if (!std::isfinite(p.l[i])) p.l[i] = uniform(rng, -1, 1);
    combination += lambda * p.A.row(i);
    bound_sum += lambda * p.l[i];
  }
  // Row k: -combination >= -bound_sum + margin, so sum lambda_i a_i'x + a_k'x = 0
  // would need to be >= margin > 0.
  p.A.row(k) = -combination;
  p.l[k] = -bound_sum + uniform(rng, 0.1, 1.0);
  p.u[k] = kInf;
  return p;
}

}  // namespace limbmpc::testing
