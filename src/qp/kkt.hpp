// Scaled KKT residuals of a QP solution: what "optimal" means, checked.
#pragma once

#include "qp/problem.hpp"
#include "qp/result.hpp"

namespace limbmpc::qp {

struct KktResiduals {
  double stationarity = 0.0;     // ||Hx + g + A'y + y_b|| over the size of its terms
  double primal = 0.0;           // largest bound violation over the row's scale
  double dual = 0.0;             // multiplier of the wrong sign (or on an infinite bound)
  double complementarity = 0.0;  // |y_i| times the row's distance from its active side
  double worst() const;
};

KktResiduals kkt_residuals(const Problem& p, const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                           const Eigen::VectorXd& y_bounds);

// The same without allocating once `work` is sized (the active-set solver
// checks every answer it calls optimal). `floor` is the smallest scale the
// stationarity and dual residuals are measured against: 1 above (terms
// below 1 count as 1); the solver passes a tiny one, so that they are
// relative to the problem's own gradient however small it is.
struct KktWorkspace {
  Eigen::VectorXd hx, aty, grad;
};
KktResiduals kkt_residuals(const Problem& p, const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                           const Eigen::VectorXd& y_bounds, KktWorkspace& work, double floor = 1.0);
inline KktResiduals kkt_residuals(const Problem& p, const Result& r) {
  return kkt_residuals(p, r.x, r.y, r.y_bounds);
}

}  // namespace limbmpc::qp
