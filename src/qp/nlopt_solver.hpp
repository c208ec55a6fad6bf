// NLopt's SLSQP behind the QpSolver interface: the independent second solver
// used to cross-check the active-set method, and selectable in configs.
//
// The objective is divided by max(1, max|H|, max|g|) so that SLSQP's
// tolerances mean something for the MPC's 5e9-weighted costs (unscaled, it
// stops early on most of them). Multipliers are not reported by NLopt; they
// are estimated by least squares on the constraints found active at the
// solution, with the documented signs.
#pragma once

#include "qp/solver.hpp"

namespace limbmpc::qp {

struct NloptOptions {
  double xtol_rel = 1e-12;
  double ftol_rel = 1e-15;
  int max_evaluations = 2000;
  double feasibility_tolerance = 1e-7;  // relative; worse than this is "infeasible"
};

class NloptSolver final : public QpSolver {
 public:
  explicit NloptSolver(NloptOptions options = {}) : options_(options) {}
  void solve(const Problem& problem, Result& out, const ActiveSet* warm) override;
  const char* name() const override { return "nlopt"; }

 private:
  NloptOptions options_;
};

}  // namespace limbmpc::qp
