// The NLopt cross-check backend and the elastic (soft) mode.
#include <random>

#include "qp/classic_problems.hpp"
#include "qp/nlopt_solver.hpp"
#include "qp/qp_test_support.hpp"
#include "qp/soft_constraints.hpp"
#include "support/qp_generators.hpp"
#include "support/reference_qp.hpp"

namespace limbmpc::qp {
namespace {

TEST(NloptBackend, AgreesWithTheActiveSetSolverOnMpcShapedQps) {
  std::mt19937 rng(31);
  ActiveSetSolver active_set;
  NloptSolver nlopt;
  int compared = 0, close = 0;
  double worst = 0.0;
  for (int i = 0; i < 300; ++i) {
    const Problem p = testing::mpc_shaped_qp(rng);
    const Result a = active_set.solve(p);
    Result b;
    nlopt.solve(p, b, nullptr);
    if (a.status == Status::infeasible) {
      // SLSQP must never call an infeasible problem optimal.
      EXPECT_NE(b.status, Status::optimal) << "#" << i;
      continue;
    }
    ASSERT_EQ(a.status, Status::optimal);
    if (b.status != Status::optimal) continue;
    ++compared;
    const double err = testing::relative_x_error(b.x, a.x);
    worst = std::max(worst, err);
    close += err <= 1e-4;
    // Whatever its accuracy, SLSQP's objective cannot beat the exact optimum.
    EXPECT_GE(b.objective, a.objective - 1e-9 * std::max(1.0, std::abs(a.objective)));
  }
  EXPECT_GT(compared, 150);
  EXPECT_GE(close, compared * 9 / 10) << "worst relative error " << worst;
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(NloptBackend, SolvesTheClassicProblems) {
  const Problem p = hs35();
  Result r;
  NloptSolver().solve(p, r, nullptr);
  ASSERT_EQ(r.status, Status::optimal) << r.message;
  EXPECT_LE((r.x - Eigen::Vector3d(4.0 / 3, 7.0 / 9, 4.0 / 9)).lpNorm<Eigen::Infinity>(), 1e-6);
  EXPECT_GT(r.y[0], 0.0);
  EXPECT_LE(kkt_residuals(p, r).stationarity, 1e-6);
}

TEST(NloptBackend, ReportsInfeasibleProblems) {
  std::mt19937 rng(37);
  for (int i = 0; i < 100; ++i) {
    const Problem p = testing::infeasible_qp(rng, 3, 6);
    Result r;
    NloptSolver().solve(p, r, nullptr);
    EXPECT_NE(r.status, Status::optimal) << "#" << i;
  }
}

TEST(Backends, FactoryNamesBothSolvers) {
  EXPECT_STREQ(make_solver(parse_backend("active_set"))->name(), "active_set");
  EXPECT_STREQ(make_solver(parse_backend("nlopt"))->name(), "nlopt");
  EXPECT_THROW(parse_backend("osqp"), std::invalid_argument);
}

TEST(SoftMode, FeasibleProblemsKeepTheirHardOptimum) {
  std::mt19937 rng(41);
  ActiveSetSolver inner;
  ElasticSolver elastic(inner);
  for (int i = 0; i < 300; ++i) {
    const Problem p = testing::random_dense_qp(rng, 4, 8, 1e3, false);
    const Result hard = ActiveSetSolver().solve(p);
    ASSERT_EQ(hard.status, Status::optimal);
    SoftOptions options;
    for (int r = 0; r < p.rows(); ++r) options.soft.push_back(r);
    Result soft;
    elastic.solve(p, options, soft);
    ASSERT_EQ(soft.status, Status::optimal);
    EXPECT_TRUE(soft.relaxed.empty()) << "#" << i << " relaxed " << soft.relaxed.size();
    EXPECT_LE(testing::relative_x_error(soft.x, hard.x), 1e-6) << "#" << i;
  }
}

TEST(SoftMode, InfeasibleProblemsGetTheLeastViolatingStepAndSayWhatRelaxed) {
  std::mt19937 rng(43);
  ActiveSetSolver inner;
  ElasticSolver elastic(inner);
  for (int i = 0; i < 300; ++i) {
    const Problem p = testing::infeasible_qp(rng, 3, 6);
    SoftOptions options;
    for (int r = 0; r < p.rows(); ++r) options.soft.push_back(r);
    Result soft;
    elastic.solve(p, options, soft);
    ASSERT_EQ(soft.status, Status::optimal) << "#" << i;
    ASSERT_FALSE(soft.relaxed.empty());
    // Each reported amount is the row's actual violation at x, and no row
    // that is not reported is violated.
    std::vector<double> reported(p.rows(), 0.0);
    for (const Relaxation& r : soft.relaxed) reported[r.index] = r.amount;
    for (int r = 0; r < p.rows(); ++r) {
      const double v = p.A.row(r).dot(soft.x);
      const double violation = std::max({0.0, p.l[r] - v, v - p.u[r]});
      EXPECT_NEAR(violation, reported[r], 1e-7 * std::max(1.0, violation)) << "#" << i << " row " << r;
    }
    // Bounds were hard.
    for (int j = 0; j < p.variables(); ++j) {
      EXPECT_GE(soft.x[j], lower_bound(p, j) - 1e-9);
      EXPECT_LE(soft.x[j], upper_bound(p, j) + 1e-9);
    }
  }
}

TEST(SoftMode, InfeasibleMpcStepsStayWithinTheStepLimits) {
  std::mt19937 rng(47);
  ActiveSetSolver inner;
  ElasticSolver elastic(inner);
  int infeasible = 0;
  for (int i = 0; i < 600 && infeasible < 100; ++i) {
    const Problem p = testing::mpc_shaped_qp(rng);
    if (ActiveSetSolver().solve(p).status != Status::infeasible) continue;
    ++infeasible;
    SoftOptions options;
    for (int r = 0; r < p.rows(); ++r) options.soft.push_back(r);  // step bounds stay hard
    Result soft;
    elastic.solve(p, options, soft);
    ASSERT_EQ(soft.status, Status::optimal);
    EXPECT_FALSE(soft.relaxed.empty());
    EXPECT_LE(soft.x.lpNorm<Eigen::Infinity>(), 0.01 + 1e-12);
  }
  EXPECT_GT(infeasible, 20);
}

// The penalty must exceed the hard problem's multipliers, and by no more
// than it needs: with the paper's weights (alpha = 5e9) 1e6 max|H| was about
// 1e16, some 1e8 times the gradients the cost can have within the step
// limits. A relaxed row's multiplier is its penalty (per unit of the
// row's norm), so the result shows which penalty was used.
TEST(SoftMode, ThePenaltyIsScaledToTheProblemNotToMaxH) {
  std::mt19937 rng(53);
  ActiveSetSolver inner;
  ElasticSolver elastic(inner);
  int infeasible = 0;
  for (int i = 0; i < 2000 && infeasible < 30; ++i) {
    const Problem p = testing::build_mpc_qp(testing::random_mpc_state(rng, true));
    if (ActiveSetSolver().solve(p).status != Status::infeasible) continue;
    ++infeasible;
    SoftOptions options;
    for (int r = 0; r < p.rows(); ++r) options.soft.push_back(r);
    Result soft;
    elastic.solve(p, options, soft);
    ASSERT_EQ(soft.status, Status::optimal) << "#" << i;
    ASSERT_FALSE(soft.relaxed.empty());
    // The largest gradient the cost can have within the step limits.
    const double step = p.ub.lpNorm<Eigen::Infinity>();
    const double gradient = p.g.lpNorm<Eigen::Infinity>() + p.H.cwiseAbs().maxCoeff() * step;
    for (const Relaxation& r : soft.relaxed) {
      const double penalty = std::abs(soft.y[r.index]) / p.A.row(r.index).norm();
      EXPECT_LE(penalty, 1e5 * gradient) << "#" << i << " row " << r.index << ": penalty " << penalty;
      EXPECT_GE(penalty, 10.0 * gradient) << "#" << i << " row " << r.index;
    }
  }
  EXPECT_GT(infeasible, 10);
}

}  // namespace
}  // namespace limbmpc::qp
