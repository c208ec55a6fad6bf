// Status paths, warm starts and determinism of the active-set solver.
#include <random>

#include "qp/qp_test_support.hpp"
#include "qp/soft_constraints.hpp"
#include "support/qp_generators.hpp"

namespace limbmpc::qp {
namespace {

Problem box_problem() {
  // min 1/2||x - (2, -3)||^2 in the box [-1, 1]^2: x = (1, -1).
  Problem p;
  p.H = Eigen::Matrix2d::Identity();
  p.g = Eigen::Vector2d(-2.0, 3.0);
  p.A.resize(0, 2);
  p.l.resize(0);
  p.u.resize(0);
  p.lb = Eigen::Vector2d::Constant(-1.0);
  p.ub = Eigen::Vector2d::Constant(1.0);
  return p;
}

TEST(SolverBehaviour, BoxConstrainedMultipliersHaveTheDocumentedSigns) {
  const Problem p = box_problem();
  const Result r = ActiveSetSolver().solve(p);
  ASSERT_TRUE(satisfies_kkt(p, r));
  EXPECT_DOUBLE_EQ(r.x[0], 1.0);
  EXPECT_DOUBLE_EQ(r.x[1], -1.0);
  EXPECT_NEAR(r.y_bounds[0], 1.0, 1e-14);   // upper bound active: positive
  EXPECT_NEAR(r.y_bounds[1], -2.0, 1e-14);  // lower bound active: negative
  ASSERT_EQ(r.active.size(), 2u);
}

TEST(SolverBehaviour, CorrectWarmStartFinishesInOneIteration) {
  std::mt19937 rng(3);
  ActiveSetSolver solver;
  int checked = 0;
  for (int i = 0; i < 500; ++i) {
    const Problem p = testing::mpc_shaped_qp(rng);
    const Result cold = solver.solve(p);
    if (cold.status != Status::optimal) continue;
    const Result warm = solver.solve(p, &cold.active);
    ASSERT_EQ(warm.status, Status::optimal);
    EXPECT_EQ(warm.iterations, 1);
    EXPECT_LE((warm.x - cold.x).lpNorm<Eigen::Infinity>(), 1e-12 * std::max(1.0, cold.x.norm()));
    ++checked;
  }
  EXPECT_GT(checked, 250);
}

TEST(SolverBehaviour, WrongWarmStartsStillReachTheOptimum) {
  std::mt19937 rng(5);
  ActiveSetSolver solver;
  for (int i = 0; i < 500; ++i) {
    const Problem p = testing::random_dense_qp(rng, 4, 8, 1e4, false);
    const Result cold = solver.solve(p);
    ASSERT_TRUE(satisfies_kkt(p, cold));
    ActiveSet guess;
    for (int k = 0; k < 4; ++k) guess.push_back({static_cast<int>(rng() % 12), rng() % 2 == 0});
    guess.push_back({99, false});  // out of range: ignored
    const Result warm = solver.solve(p, &guess);
    ASSERT_TRUE(satisfies_kkt(p, warm));
    EXPECT_LE((warm.x - cold.x).lpNorm<Eigen::Infinity>(), 1e-9 * std::max(1.0, cold.x.norm()));
  }
}

TEST(SolverBehaviour, IterationCapIsReported) {
  std::mt19937 rng(23);
  ActiveSetOptions options;
  options.max_iterations = 1;
  int capped = 0;
  for (int i = 0; i < 200; ++i) {
    const Problem p = testing::random_dense_qp(rng, 5, 10, 10.0, false);
    const Result full = ActiveSetSolver().solve(p);
    const Result r = ActiveSetSolver(options).solve(p);
    if (full.iterations > 1) {
      EXPECT_EQ(r.status, Status::max_iterations);
      ++capped;
    }
  }
  EXPECT_GT(capped, 20);
}

TEST(SolverBehaviour, NonConvexHessianIsRejected) {
  Problem p = box_problem();
  p.H(1, 1) = -1.0;
  EXPECT_EQ(ActiveSetSolver().solve(p).status, Status::non_convex);
}

TEST(SolverBehaviour, UnboundedSemidefiniteProblemIsReported) {
  // min -x1 + x2^2 with x1 free above.
  Problem p;
  p.H = Eigen::Vector2d(0.0, 2.0).asDiagonal();
  p.g = Eigen::Vector2d(-1.0, 0.0);
  p.A.resize(0, 2);
  p.l.resize(0);
  p.u.resize(0);
  p.lb = Eigen::Vector2d(0.0, -1.0);
  p.ub = Eigen::Vector2d(kInf, 1.0);
  EXPECT_EQ(ActiveSetSolver().solve(p).status, Status::unbounded);
}

// A zero-curvature direction that lowers the objective but runs into a far
// bound: the proximal rounds take equal steps towards it, and three such
// steps used to be called unbounded.
TEST(SolverBehaviour, AFarBoundIsNotUnbounded) {
  // min -x1 + x2^2 with 0 <= x1 <= 1e8: x = (1e8, 0).
  Problem p;
  p.H = Eigen::Vector2d(0.0, 2.0).asDiagonal();
  p.g = Eigen::Vector2d(-1.0, 0.0);
  p.A.resize(0, 2);
  p.l.resize(0);
  p.u.resize(0);
  p.lb = Eigen::Vector2d(0.0, -1.0);
  p.ub = Eigen::Vector2d(1e8, 1.0);
  const Result r = ActiveSetSolver().solve(p);
  ASSERT_TRUE(satisfies_kkt(p, r));
  EXPECT_NEAR(r.x[0], 1e8, 1e-6);
  EXPECT_NEAR(r.x[1], 0.0, 1e-9);
  // A row blocks it just as well: x1 + x2 <= 1e7.
  p.A = Eigen::RowVector2d(1.0, 1.0);
  p.l = Eigen::VectorXd::Constant(1, -kInf);
  p.u = Eigen::VectorXd::Constant(1, 1e7);
  p.ub[0] = kInf;
  const Result row = ActiveSetSolver().solve(p);
  ASSERT_TRUE(satisfies_kkt(p, row));
  EXPECT_NEAR(row.x[0] + row.x[1], 1e7, 1e-5);
}

// The same problem scaled down: its proximal rounds take steps of 1e-15.
// "x stopped moving" was judged against max(1, |x|), so the first round
// ended it, and x = 1e-15 came back as optimal (the solution is x1 = 1).
// Whatever the status now, optimal must mean the solution.
TEST(SolverBehaviour, ATinyProblemIsNotCalledSolvedAtItsFirstProximalRound) {
  Problem p;
  p.H = Eigen::Vector2d(0.0, 2.0).asDiagonal();
  p.g = Eigen::Vector2d(-1e-21, 0.0);
  p.A.resize(0, 2);
  p.l.resize(0);
  p.u.resize(0);
  p.lb = Eigen::Vector2d(0.0, -1.0);
  p.ub = Eigen::Vector2d(1.0, 1.0);
  const Result r = ActiveSetSolver().solve(p);
  if (r.status == Status::optimal) {
    EXPECT_NEAR(r.x[0], 1.0, 1e-9) << "called optimal at x1 = " << r.x[0];
  } else {
    EXPECT_TRUE(r.status == Status::max_iterations || r.status == Status::failed) << to_string(r.status);
  }
}

// Every optimal answer passes a final KKT check; one that does not is
// failed, with the residuals in the message (a tolerance no answer meets
// shows the check runs).
TEST(SolverBehaviour, AnAnswerThatFailsTheFinalKktCheckIsNotOptimal) {
  ActiveSetOptions strict;
  strict.kkt_tolerance = -1.0;
  const Result r = ActiveSetSolver(strict).solve(box_problem());
  EXPECT_EQ(r.status, Status::failed);
  EXPECT_NE(r.message.find("KKT check failed"), std::string::npos) << r.message;
  EXPECT_TRUE(satisfies_kkt(box_problem(), ActiveSetSolver().solve(box_problem())));
}

TEST(SolverBehaviour, LinearProgramThroughTheProximalPath) {
  // min -x1 - 2 x2 s.t. x1 + x2 <= 4, x1 <= 3, x >= 0: x = (0, 4).
  Problem p;
  p.H = Eigen::Matrix2d::Zero();
  p.g = Eigen::Vector2d(-1.0, -2.0);
  p.A = Eigen::RowVector2d(1.0, 1.0);
  p.l = Eigen::VectorXd::Constant(1, -kInf);
  p.u = Eigen::VectorXd::Constant(1, 4.0);
  p.lb = Eigen::Vector2d::Zero();
  p.ub = Eigen::Vector2d(3.0, kInf);
  const Result r = ActiveSetSolver().solve(p);
  ASSERT_TRUE(satisfies_kkt(p, r));
  EXPECT_NEAR(r.x[0], 0.0, 1e-9);
  EXPECT_NEAR(r.x[1], 4.0, 1e-9);
}

// The LP above takes two proximal rounds of 3 and 1 inner iterations: a cap
// of 3 must bound each inner solve, not their sum.
TEST(SolverBehaviour, IterationCapAppliesToEachProximalRoundNotTheirSum) {
  Problem p;
  p.H = Eigen::Matrix2d::Zero();
  p.g = Eigen::Vector2d(-1.0, -2.0);
  p.A = Eigen::RowVector2d(1.0, 1.0);
  p.l = Eigen::VectorXd::Constant(1, -kInf);
  p.u = Eigen::VectorXd::Constant(1, 4.0);
  p.lb = Eigen::Vector2d::Zero();
  p.ub = Eigen::Vector2d(3.0, kInf);
  ActiveSetOptions options;
  options.max_iterations = 3;
  const Result r = ActiveSetSolver(options).solve(p);
  ASSERT_TRUE(satisfies_kkt(p, r));
  EXPECT_NEAR(r.x[1], 4.0, 1e-9);
  EXPECT_GT(r.iterations, options.max_iterations);  // the total over both rounds
  EXPECT_EQ(r.proximal_iterations, 2);
}

TEST(SolverBehaviour, ProximalRoundsAreCountedAndCappedApart) {
  std::mt19937 rng(31);
  ActiveSetSolver solver;
  for (int i = 0; i < 50; ++i) {
    const testing::KnownSolution k = testing::semidefinite_qp(rng, 4);
    const Result r = solver.solve(k.problem);
    ASSERT_TRUE(satisfies_kkt(k.problem, r));
    ASSERT_GE(r.proximal_iterations, 2);  // the last round confirms x stopped moving
    EXPECT_GE(r.iterations, r.proximal_iterations);  // at least one inner iteration per round
    // One round short of what it needs: the rounds' own cap ends it.
    ActiveSetOptions options;
    options.max_proximal_iterations = r.proximal_iterations - 1;
    const Result capped = ActiveSetSolver(options).solve(k.problem);
    EXPECT_EQ(capped.status, Status::max_iterations);
    EXPECT_EQ(capped.proximal_iterations, r.proximal_iterations - 1);
  }
  // A strictly convex problem takes no proximal round.
  const Result definite = solver.solve(box_problem());
  EXPECT_EQ(definite.proximal_iterations, 0);
  EXPECT_GT(definite.iterations, 0);
}

// One side of a row infinite, a free variable with +-inf bounds: an infinite
// side is never a candidate, and nothing in the result may become NaN.
TEST(SolverBehaviour, InfiniteSidesAndFreeVariablesLeaveNoNaN) {
  // min 1/2 (x0^2 + 2 x1^2 + 3 x2^2) - 2 x0 - x1 - x2
  // s.t. x0 + x1 <= 1 (lower side -inf), x1 + x2 >= 0.5 (upper +inf),
  //      x0 free (-inf, inf), -2 <= x1 <= inf, x2 <= 5 (lower side -inf).
  Problem p;
  p.H = Eigen::Vector3d(1.0, 2.0, 3.0).asDiagonal();
  p.g = Eigen::Vector3d(-2.0, -1.0, -1.0);
  p.A.resize(2, 3);
  p.A << 1, 1, 0, 0, 1, 1;
  p.l = Eigen::Vector2d(-kInf, 0.5);
  p.u = Eigen::Vector2d(1.0, kInf);
  p.lb = Eigen::Vector3d(-kInf, -2.0, -kInf);
  p.ub = Eigen::Vector3d(kInf, kInf, 5.0);
  auto no_nan = [](const Result& r) {
    return r.x.allFinite() && r.y.allFinite() && r.y_bounds.allFinite() && std::isfinite(r.objective);
  };
  ActiveSetSolver solver;
  const Result cold = solver.solve(p);
  ASSERT_TRUE(satisfies_kkt(p, cold));
  EXPECT_TRUE(no_nan(cold));
  // Both finite row sides bind: x1 = 1/12 from the reduced problem, and
  // Hx + g + A'y = 0 gives y = (13/12, -1/4); no bound is active.
  EXPECT_LE((cold.x - Eigen::Vector3d(11.0 / 12, 1.0 / 12, 5.0 / 12)).lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_LE((cold.y - Eigen::Vector2d(13.0 / 12, -0.25)).lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_EQ(cold.y_bounds, Eigen::Vector3d::Zero());
  const ActiveSet expected = {{0, true}, {1, false}};
  EXPECT_EQ(cold.active, expected);
  // A warm start that names every infinite side is ignored on those sides.
  const ActiveSet bad = {{0, false}, {1, true}, {2, false}, {2, true}, {4, false}, {3, true}};
  const Result warm = solver.solve(p, &bad);
  ASSERT_TRUE(satisfies_kkt(p, warm));
  EXPECT_TRUE(no_nan(warm));
  EXPECT_LE((warm.x - cold.x).lpNorm<Eigen::Infinity>(), 1e-12);
  // The same with the free variable's curvature removed (the proximal path).
  Problem q = p;
  q.H(0, 0) = 0.0;
  q.g[0] = 0.0;
  const Result prox = solver.solve(q);
  ASSERT_TRUE(satisfies_kkt(q, prox));
  EXPECT_TRUE(no_nan(prox));
  // And in soft mode, where each infinite side becomes an empty one-sided row.
  SoftOptions soft;
  soft.soft = {0, 1, 3};
  Result relaxed;
  ElasticSolver(solver).solve(p, soft, relaxed);
  ASSERT_TRUE(satisfies_kkt(p, relaxed));
  EXPECT_TRUE(no_nan(relaxed));
  EXPECT_TRUE(relaxed.relaxed.empty());
}

// l = u = +-inf is an equality no finite x meets: infeasible, not a NaN "optimum".
TEST(SolverBehaviour, EqualityAtAnInfiniteValueIsInfeasible) {
  Problem p = box_problem();
  p.A = Eigen::RowVector2d(1.0, 1.0);
  for (const double side : {kInf, -kInf}) {
    p.l = Eigen::VectorXd::Constant(1, side);
    p.u = Eigen::VectorXd::Constant(1, side);
    const Result r = ActiveSetSolver().solve(p);
    EXPECT_EQ(r.status, Status::infeasible) << side << ": " << to_string(r.status);
    EXPECT_TRUE(r.x.allFinite()) << side;
  }
  Problem b = box_problem();
  b.lb[1] = kInf;
  b.ub[1] = kInf;
  const Result r = ActiveSetSolver().solve(b);
  EXPECT_EQ(r.status, Status::infeasible) << to_string(r.status);
  EXPECT_TRUE(r.x.allFinite());
  // A zero row with l = u = inf has 0 outside [l, u] as well.
  Problem z = box_problem();
  z.A = Eigen::RowVector2d(0.0, 0.0);
  z.l = Eigen::VectorXd::Constant(1, kInf);
  z.u = Eigen::VectorXd::Constant(1, kInf);
  EXPECT_EQ(ActiveSetSolver().solve(z).status, Status::infeasible);
}

TEST(SolverBehaviour, InvalidProblemsNameTheField) {
  Problem p = box_problem();
  p.lb[0] = 2.0;  // above ub
  EXPECT_THROW(
      {
        try {
          ActiveSetSolver().solve(p);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("lb"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
  Problem q = box_problem();
  q.H(0, 1) = 1.0;  // not symmetric
  EXPECT_THROW(ActiveSetSolver().solve(q), std::invalid_argument);
  Problem r = box_problem();
  r.g[0] = std::nan("");
  EXPECT_THROW(ActiveSetSolver().solve(r), std::invalid_argument);
}

TEST(SolverBehaviour, SameProblemSameBitsAcrossSolverInstances) {
  std::mt19937 rng(29);
  ActiveSetSolver reused;
  for (int i = 0; i < 100; ++i) {
    const Problem p = testing::mpc_shaped_qp(rng);
    const Result a = reused.solve(p);
    const Result b = ActiveSetSolver().solve(p);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
  }
}

}  // namespace
}  // namespace limbmpc::qp
