// Shared helpers for the limb tests: random chains and configurations,
// central differences and relative errors.
#pragma once

#include <random>

#include "limb/limb_model.hpp"

namespace limbmpc::limb::testing {

// Largest absolute difference relative to the larger matrix's largest entry.
template <class A, class B>
double relative_error(const A& a, const B& b) {
  const double scale = std::max(a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff());
  return (a - b).cwiseAbs().maxCoeff() / std::max(scale, 1e-300);
}

// A leg configuration within the paper's limits: hip -0.785..2.051 rad,
// knee (shank minus thigh) -1.824..-0.01 rad.
inline JointVector random_leg_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> thigh(-0.6, 1.8), knee(-1.7, -0.05);
  JointVector q(2);
  q[0] = thigh(rng);
  q[1] = q[0] + knee(rng);
  return q;
}

// A random m-link chain with one or two contacts per link.
inline LimbParams random_chain(std::mt19937& rng, int m, GravityForm form) {
  std::uniform_real_distribution<double> length(0.2, 0.6), mass(1.0, 15.0), radius(0.0, 0.08),
      frac(0.3, 0.7), stiff(300.0, 3000.0), unit(0.0, 1.0);
  LimbParams p;
  p.gravity = 9.81;
  p.gravity_form = form;
  for (int k = 0; k < m; ++k)
    p.links.push_back({"link" + std::to_string(k), length(rng), mass(rng), frac(rng), radius(rng)});
  for (int k = 0; k < m && static_cast<int>(p.contacts.size()) < kMaxContacts; ++k) {
    const int per_link = (k % 2 == 0) ? 1 : 2;
    for (int c = 0; c < per_link && static_cast<int>(p.contacts.size()) < kMaxContacts; ++c) {
      ContactParams contact;
      contact.link = k;
      contact.distance = (0.2 + 0.6 * unit(rng)) * p.links[k].length;
      const double a = stiff(rng), b = stiff(rng), off = 0.2 * std::min(a, b) * (unit(rng) - 0.5);
      contact.stiffness << a, off, off, b;
      p.contacts.push_back(contact);
    }
  }
  return p;
}

inline JointVector random_pose(std::mt19937& rng, int m) {
  std::uniform_real_distribution<double> angle(-1.2, 1.2);
  JointVector q(m);
  for (int k = 0; k < m; ++k) q[k] = angle(rng);
  return q;
}

// Central difference of a vector function f(q) -> rows, column by column.
template <class F>
Eigen::MatrixXd central_difference(F f, const JointVector& q, double h = 1e-6) {
  const Eigen::VectorXd f0 = f(q);
  Eigen::MatrixXd out(f0.size(), q.size());
  for (int j = 0; j < q.size(); ++j) {
    JointVector qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    out.col(j) = (Eigen::VectorXd(f(qp)) - Eigen::VectorXd(f(qm))) / (2.0 * h);
  }
  return out;
}

}  // namespace limbmpc::limb::testing
