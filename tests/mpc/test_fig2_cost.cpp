// The Fig. 2 QP against the paper's Eqs. 7-13 written out term by term: for
// random leg states and random steps dx, the assembled 1/2 dx'H dx + g'dx
// must equal the paper's cost J(dx) - J(0), and every row and bound must
// measure the paper's inequality on the predicted angles and forces.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <random>

#include "support/paper_leg.hpp"
#include "limb/linearisation.hpp"
#include "mpc/fig2_qp.hpp"

namespace limbmpc::mpc {
namespace {

using Real = long double;  // the reference: its rounding is far below the tolerances

// One random leg state with the matrices the QP is built from.
struct State {
  limb::JointVector q;
  QpInputs in;
  limb::Linearisation lin;
};

// Absolute angles q from relative ones: q_0 = theta_0, q_k = q_{k-1} + theta_k.
limb::JointVector from_relative(double hip, double knee) {
  limb::JointVector q(2);
  q << hip, hip + knee;
  return q;
}

class Fig2Reference : public ::testing::Test {
 protected:
  limb::LimbModel model{testing::paper_leg()};
  QpLimits limits = testing::paper_limits();
  std::mt19937 rng{20240611};

  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }

  // q anywhere in the hip and relative-knee limits (where Eq. 17 can be
  // inverted), any forces up to 150 N per component, any requested step.
  bool random_state(State& s) {
    s.q = from_relative(uniform(limits.joint[0].first, limits.joint[0].second),
                        uniform(limits.joint[1].first, limits.joint[1].second));
    s.in.q = s.q;
    s.in.force.resize(model.contact_rows());
    for (int r = 0; r < model.contact_rows(); ++r) s.in.force[r] = uniform(-150.0, 150.0);
    s.in.dq_des.resize(model.joints());
    for (int k = 0; k < model.joints(); ++k) s.in.dq_des[k] = uniform(-0.05, 0.05);
    try {
      s.lin = limb::linearise(model, s.q);
    } catch (const limb::SingularLinearisation&) {
      return false;
    }
    return true;
  }

  Eigen::VectorXd random_step(double size) {
    Eigen::VectorXd dx(model.contact_rows());
    for (int r = 0; r < dx.size(); ++r) dx[r] = uniform(-size, size);
    return dx;
  }
};

// The paper's normal and tangent of link k's underside, from q alone:
// c = (cos q_k, sin q_k) distally along the link, n = c turned by -pi/2.
Real normal_x(double qk) { return std::sin(static_cast<Real>(qk)); }
Real normal_y(double qk) { return -std::cos(static_cast<Real>(qk)); }
Real tangent_x(double qk) { return std::cos(static_cast<Real>(qk)); }
Real tangent_y(double qk) { return std::sin(static_cast<Real>(qk)); }

// Predictions of the linear model (Eqs. 17, 19) for a step dx, in long double.
struct Prediction {
  Real dq[2];     // Q dx
  Real f[2][2];   // f_i + F_i dx, per contact and component
  // sum |Q_kc dx_c| and sum |F_dc dx_c|: the size that rounding in Q dx and
  // F dx is relative to (near a singular pose Q is large and Q dx cancels).
  Real dq_size[2], df_size[2][2];
};

Prediction predict(const State& s, const Eigen::VectorXd& dx) {
  Prediction p{};
  for (int k = 0; k < 2; ++k)
    for (int c = 0; c < 4; ++c) {
      p.dq[k] += static_cast<Real>(s.lin.dq_dxeq(k, c)) * dx[c];
      p.dq_size[k] += std::abs(static_cast<Real>(s.lin.dq_dxeq(k, c)) * dx[c]);
    }
  for (int i = 0; i < 2; ++i)
    for (int d = 0; d < 2; ++d) {
      p.f[i][d] = s.in.force[2 * i + d];
      for (int c = 0; c < 4; ++c) {
        p.f[i][d] += static_cast<Real>(s.lin.df_dxeq(2 * i + d, c)) * dx[c];
        p.df_size[i][d] += std::abs(static_cast<Real>(s.lin.df_dxeq(2 * i + d, c)) * dx[c]);
      }
    }
  return p;
}

// The paper's link of each contact: 0.2 m on the thigh, 0.198 m on the shank.
constexpr int kLinkOf[2] = {0, 1};

Real normal_component(const State& s, const Prediction& p, int i) {
  const double qk = s.q[kLinkOf[i]];
  return normal_x(qk) * p.f[i][0] + normal_y(qk) * p.f[i][1];
}

Real tangent_component(const State& s, const Prediction& p, int i) {
  const double qk = s.q[kLinkOf[i]];
  return tangent_x(qk) * p.f[i][0] + tangent_y(qk) * p.f[i][1];
}

// Eqs. 7-9 at dx, and beside it the same sum with every residual replaced
// by the sum of its terms' magnitudes: what the QP's rounding is relative to.
struct Cost {
  Real value = 0, size = 0;
};

Cost paper_cost(const State& s, const CostWeights& w, const Eigen::VectorXd& dx) {
  const Prediction p = predict(s, dx);
  Cost c;
  for (int k = 0; k < 2; ++k) {  // Eq. 7: alpha ||dq_des - Q dx||^2
    const Real r = s.in.dq_des[k] - p.dq[k];
    c.value += w.alpha * r * r;
    const Real size = std::abs(static_cast<Real>(s.in.dq_des[k])) + p.dq_size[k];
    c.size += w.alpha * size * size;
  }
  for (int i = 0; i < 2; ++i)  // Eq. 8: beta ||f_i + F_i dx||^2
    for (int d = 0; d < 2; ++d) {
      c.value += w.beta * p.f[i][d] * p.f[i][d];
      const Real size = std::abs(static_cast<Real>(s.in.force[2 * i + d])) + p.df_size[i][d];
      c.size += w.beta * size * size;
    }
  // Eq. 9, one pair: gamma (n_1'(f_1 + F_1 dx) - n_2'(f_2 + F_2 dx))^2.
  const Real diff = normal_component(s, p, 0) - normal_component(s, p, 1);
  c.value += w.gamma * diff * diff;
  Real size = 0;
  for (int i = 0; i < 2; ++i)
    size += std::abs(static_cast<Real>(s.in.force[2 * i])) + std::abs(static_cast<Real>(s.in.force[2 * i + 1])) +
            p.df_size[i][0] + p.df_size[i][1];
  c.size += w.gamma * size * size;
  return c;
}

Real qp_objective(const qp::Problem& qp, const Eigen::VectorXd& dx) {
  Real v = 0;
  for (int a = 0; a < dx.size(); ++a) {
    Real hx = 0;
    for (int b = 0; b < dx.size(); ++b) hx += static_cast<Real>(qp.H(a, b)) * dx[b];
    v += dx[a] * (0.5L * hx + qp.g[a]);
  }
  return v;
}

// Relative to the magnitude sums above, not to J itself: with alpha = 5e9 the
// alpha term is ~1e7 while one unit of g's beta or gamma part moves J by far
// less, and near a singular pose Q dx cancels. Rounding measured ~2e-16; a
// sign error in any term is 1e-4 or more (and each weight is also tested alone).
constexpr double kCostTolerance = 1e-12;

TEST_F(Fig2Reference, ObjectiveIsEqs7To9UpToTheirValueAtZero) {
  // The paper's weights, then each term alone so that beta's and gamma's are
  // not hidden under alpha = 5e9.
  const CostWeights weight_sets[] = {CostWeights{}, {5e9, 0, 0}, {0, 500, 0}, {0, 0, 1}};
  qp::Problem qp;
  int states = 0, skipped = 0;
  double worst[4] = {0, 0, 0, 0};
  while (states < 500) {
    State s;
    if (!random_state(s)) {
      ++skipped;
      continue;
    }
    ++states;
    for (int set = 0; set < 4; ++set) {
      const CostWeights& w = weight_sets[set];
      assemble_fig2_qp(model, s.lin, s.in, w, limits, qp);
      const Cost zero = paper_cost(s, w, Eigen::VectorXd::Zero(4));
      for (const double size : {0.01, 0.1}) {  // within the step limits, and well beyond
        const Eigen::VectorXd dx = random_step(size);
        const Cost at = paper_cost(s, w, dx);
        const Real expected = at.value - zero.value;
        const Real error = std::abs(qp_objective(qp, dx) - expected) / (at.size + zero.size);
        worst[set] = std::max(worst[set], static_cast<double>(error));
        ASSERT_LE(error, kCostTolerance)
            << "weights (" << w.alpha << ", " << w.beta << ", " << w.gamma << "), q = " << s.q.transpose()
            << ", dx = " << dx.transpose() << ": QP " << static_cast<double>(qp_objective(qp, dx))
            << ", paper " << static_cast<double>(expected);
      }
    }
  }
  EXPECT_LT(skipped, states);  // most of the range can be linearised
  const char* names[4] = {"paper_weights", "alpha_only", "beta_only", "gamma_only"};
  for (int set = 0; set < 4; ++set) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", worst[set]);
    RecordProperty(std::string("worst_relative_error_") + names[set], text);
  }
  RecordProperty("states", states);
  RecordProperty("skipped_singular", skipped);
}

TEST_F(Fig2Reference, RowsAndBoundsAreEqs10To13OnThePredictions) {
  qp::Problem qp;
  int states = 0;
  while (states < 500) {
    State s;
    if (!random_state(s)) continue;
    ++states;
    const RowLayout layout = assemble_fig2_qp(model, s.lin, s.in, CostWeights{}, limits, qp);
    ASSERT_EQ(layout.rows(), 2 + 4 + 2);
    ASSERT_EQ(qp.rows(), layout.rows());
    for (int trial = 0; trial < 4; ++trial) {
      const Eigen::VectorXd dx = random_step(0.02);
      const Prediction p = predict(s, dx);
      // Each row's distance inside its lower and upper side, l <= a'dx <= u,
      // against the paper's margin, which is >= 0 exactly when it holds.
      auto check = [&](int row, Real lower_margin, Real upper_margin, const char* what) {
        Real a_dx = 0, size = 1;
        for (int c = 0; c < 4; ++c) {
          a_dx += static_cast<Real>(qp.A(row, c)) * dx[c];
          size += std::abs(static_cast<Real>(qp.A(row, c)) * dx[c]);
        }
        for (const double bound : {qp.l[row], qp.u[row]})
          if (std::isfinite(bound)) size += std::abs(bound);
        const Real tol = 1e-13L * size;
        if (std::isfinite(lower_margin)) {
          EXPECT_LE(std::abs((a_dx - qp.l[row]) - lower_margin), tol) << what << " lower, row " << row;
        } else {
          EXPECT_EQ(qp.l[row], -std::numeric_limits<double>::infinity()) << what << ", row " << row;
        }
        if (std::isfinite(upper_margin)) {
          EXPECT_LE(std::abs((qp.u[row] - a_dx) - upper_margin), tol) << what << " upper, row " << row;
        } else {
          EXPECT_EQ(qp.u[row], std::numeric_limits<double>::infinity()) << what << ", row " << row;
        }
      };
      constexpr Real inf = std::numeric_limits<Real>::infinity();
      // Eq. 10 on relative angles: hip theta_0 = q_0, knee theta_1 = q_1 - q_0.
      const Real hip = s.q[0] + p.dq[0];
      const Real knee = (s.q[1] + p.dq[1]) - (s.q[0] + p.dq[0]);
      check(layout.joint_begin, hip - limits.joint[0].first, limits.joint[0].second - hip, "Eq. 10 hip");
      check(layout.joint_begin + 1, knee - limits.joint[1].first, limits.joint[1].second - knee, "Eq. 10 knee");
      for (int i = 0; i < 2; ++i) {
        const Real normal = normal_component(s, p, i), shear = tangent_component(s, p, i);
        // Eq. 12: mu n'f <= c'f <= -mu n'f, one row per side.
        const int r = layout.friction_begin + 2 * i;
        check(r, shear - limits.mu * normal, inf, "Eq. 12 lower side");
        check(r + 1, -inf, -limits.mu * normal - shear, "Eq. 12 upper side");
        // Eq. 13: f_break <= -n'f <= f_discomfort.
        check(layout.normal_begin + i, -normal - limits.f_break, limits.f_discomfort + normal, "Eq. 13");
      }
      // Eq. 11 with s_1 = (1, 0) and s_2 = (0, 1): |s_k' dx_i| <= step per
      // paddle i, i.e. the box lb <= dx <= ub on the four coordinates.
      const Eigen::Vector2d s_hat[2] = {{1.0, 0.0}, {0.0, 1.0}};
      for (int i = 0; i < 2; ++i)
        for (int k = 0; k < 2; ++k) {
          const double along = s_hat[k].dot(dx.segment<2>(2 * i));
          const int c = 2 * i + k;
          EXPECT_EQ(along, dx[c]);
          EXPECT_EQ(qp.lb[c], -limits.step);
          EXPECT_EQ(qp.ub[c], limits.step);
          EXPECT_EQ(std::abs(along) <= limits.step, qp.lb[c] <= dx[c] && dx[c] <= qp.ub[c]);
        }
    }
  }
}

}  // namespace
}  // namespace limbmpc::mpc
