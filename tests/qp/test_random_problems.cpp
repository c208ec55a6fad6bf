// Random families against the exact long-double brute-force reference.
#include <random>

#include "qp/qp_test_support.hpp"
#include "support/qp_generators.hpp"
#include "support/reference_qp.hpp"

namespace limbmpc::qp {
namespace {

using testing::brute_force_qp;
using testing::relative_x_error;

constexpr double kXTolerance = 1e-7;

struct Tally {
  int optimal = 0, infeasible = 0;
};

// Solves cold and warm (from the reference's own solution's active set of a
// cold solve), checks both against the reference.
void check_against_reference(const Problem& p, Tally& tally, const std::string& label) {
  ActiveSetSolver solver;
  const Result cold = solver.solve(p);
  const testing::ReferenceSolution ref = brute_force_qp(p);
  if (!ref.feasible) {
    EXPECT_EQ(cold.status, Status::infeasible) << label << ": the reference finds no KKT point";
    ++tally.infeasible;
    return;
  }
  ASSERT_TRUE(satisfies_kkt(p, cold)) << label;
  EXPECT_LE(relative_x_error(cold.x, ref.x), kXTolerance) << label;
  ++tally.optimal;
  // Warm from the optimal active set: same answer.
  const Result warm = solver.solve(p, &cold.active);
  ASSERT_TRUE(satisfies_kkt(p, warm)) << label << " (warm)";
  EXPECT_LE(relative_x_error(warm.x, ref.x), kXTolerance) << label << " (warm)";
}

// 10,000 Fig. 2 QPs in four shards of 2,500 so that ctest can run them in parallel.
class MpcShapedQps : public ::testing::TestWithParam<int> {};

TEST_P(MpcShapedQps, MatchTheExactReference) {
  std::mt19937 rng(20150315 + GetParam());
  Tally tally;
  for (int i = 0; i < 2500; ++i) {
    const Problem p = testing::mpc_shaped_qp(rng);
    check_against_reference(p, tally, "mpc shard " + std::to_string(GetParam()) + " #" + std::to_string(i));
    if (HasFatalFailure()) return;
  }
  // Both outcomes occur: measured forces near the friction cone's edge or the
  // joint limits make some hard problems infeasible, which is what the MPC's
  // soft mode is for.
  EXPECT_GT(tally.optimal, 1250);
  EXPECT_GT(tally.infeasible, 0);
  RecordProperty("optimal", tally.optimal);
  RecordProperty("infeasible", tally.infeasible);
}

INSTANTIATE_TEST_SUITE_P(TenThousand, MpcShapedQps, ::testing::Range(0, 4));

TEST(RandomProblems, DenseProblemsOfManySizes) {
  std::mt19937 rng(7);
  Tally tally;
  for (int i = 0; i < 2000; ++i) {
    const int n = 1 + static_cast<int>(rng() % 6), m = static_cast<int>(rng() % 10);
    const double condition = std::pow(10.0, static_cast<double>(rng() % 8));
    const Problem p = testing::random_dense_qp(rng, n, m, condition, false);
    check_against_reference(p, tally, "dense #" + std::to_string(i));
    if (HasFatalFailure()) return;
  }
  EXPECT_EQ(tally.infeasible, 0);  // feasible by construction
}

TEST(RandomProblems, EqualityConstrained) {
  std::mt19937 rng(11);
  Tally tally;
  for (int i = 0; i < 1000; ++i) {
    const int n = 2 + static_cast<int>(rng() % 5), m = 2 + static_cast<int>(rng() % 8);
    const Problem p = testing::random_dense_qp(rng, n, m, 1e3, true);
    check_against_reference(p, tally, "equality #" + std::to_string(i));
    if (HasFatalFailure()) return;
  }
  EXPECT_EQ(tally.infeasible, 0);
}

TEST(RandomProblems, DegenerateProblemsReachTheConstructedSolution) {
  std::mt19937 rng(13);
  for (const auto kind : {testing::Degeneracy::duplicate_rows, testing::Degeneracy::parallel_rows,
                          testing::Degeneracy::redundant_rows, testing::Degeneracy::crowded_vertex}) {
    for (int i = 0; i < 400; ++i) {
      const int n = 2 + static_cast<int>(rng() % 5);
      const testing::KnownSolution k = testing::degenerate_qp(rng, n, kind);
      ActiveSetSolver solver;
      const Result r = solver.solve(k.problem);
      ASSERT_TRUE(satisfies_kkt(k.problem, r)) << "kind " << int(kind) << " #" << i;
      EXPECT_LE(relative_x_error(r.x, k.x), kXTolerance) << "kind " << int(kind) << " #" << i;
      // Warm-starting from every constraint at once (more than n, dependent)
      // must also work.
      ActiveSet everything;
      for (int row = 0; row < k.problem.rows(); ++row) everything.push_back({row, false});
      const Result w = solver.solve(k.problem, &everything);
      ASSERT_TRUE(satisfies_kkt(k.problem, w));
      EXPECT_LE(relative_x_error(w.x, k.x), kXTolerance);
    }
  }
}

TEST(RandomProblems, SemidefiniteHessians) {
  std::mt19937 rng(17);
  for (int i = 0; i < 500; ++i) {
    const int n = 2 + static_cast<int>(rng() % 5);
    const testing::KnownSolution k = testing::semidefinite_qp(rng, n);
    const Result r = ActiveSetSolver().solve(k.problem);
    ASSERT_TRUE(satisfies_kkt(k.problem, r)) << "#" << i;
    EXPECT_LE(relative_x_error(r.x, k.x), kXTolerance) << "#" << i;
  }
}

TEST(RandomProblems, InfeasibleProblemsAreAllReportedInfeasible) {
  std::mt19937 rng(19);
  for (int i = 0; i < 1000; ++i) {
    const int n = 1 + static_cast<int>(rng() % 6), m = 3 + static_cast<int>(rng() % 8);
    const Problem p = testing::infeasible_qp(rng, n, m);
    const Result r = ActiveSetSolver().solve(p);
    EXPECT_EQ(r.status, Status::infeasible) << "#" << i << " got " << to_string(r.status);
    if (i < 200) {
      EXPECT_FALSE(brute_force_qp(p).feasible) << "#" << i;
    }
  }
}

}  // namespace
}  // namespace limbmpc::qp
