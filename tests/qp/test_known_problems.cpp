// Classic small QPs with published optima (Hock & Schittkowski; Maros & Meszaros).
#include "qp/classic_problems.hpp"
#include "qp/qp_test_support.hpp"

namespace limbmpc::qp {
namespace {

TEST(KnownProblems, HS21) {
  // min 0.01 x1^2 + x2^2 - 100  s.t. 10 x1 - x2 >= 10, 2 <= x1 <= 50, -50 <= x2 <= 50.
  Problem p;
  p.H = Eigen::Vector2d(0.02, 2.0).asDiagonal();
  p.g = Eigen::Vector2d::Zero();
  p.A = Eigen::RowVector2d(10.0, -1.0);
  p.l = Eigen::VectorXd::Constant(1, 10.0);
  p.u = Eigen::VectorXd::Constant(1, kInf);
  p.lb = Eigen::Vector2d(2.0, -50.0);
  p.ub = Eigen::Vector2d(50.0, 50.0);
  const Result r = ActiveSetSolver().solve(p);
  ASSERT_TRUE(satisfies_kkt(p, r));
  EXPECT_NEAR(r.x[0], 2.0, 1e-12);
  EXPECT_NEAR(r.x[1], 0.0, 1e-12);
  EXPECT_NEAR(r.objective - 100.0, -99.96, 1e-12);
}

TEST(KnownProblems, HS35) {
  const Problem p = hs35();
  const Result r = ActiveSetSolver().solve(p);
  ASSERT_TRUE(satisfies_kkt(p, r));
  EXPECT_NEAR(r.x[0], 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(r.x[1], 7.0 / 9.0, 1e-12);
  EXPECT_NEAR(r.x[2], 4.0 / 9.0, 1e-12);
  EXPECT_NEAR(r.objective + 9.0, 1.0 / 9.0, 1e-12);
  ASSERT_EQ(r.active.size(), 1u);
  EXPECT_EQ(r.active[0].index, 0);
  EXPECT_TRUE(r.active[0].upper);
  EXPECT_GT(r.y[0], 0.0);
}

TEST(KnownProblems, HS76) {
  // min x1^2 + 0.5x2^2 + x3^2 + 0.5x4^2 - x1x3 + x3x4 - x1 - 3x2 + x3 - x4
  // s.t. x1 + 2x2 + x3 + x4 <= 5, 3x1 + x2 + 2x3 - x4 <= 4, x2 + 4x3 >= 1.5, x >= 0.
  // Optimum x = (3/11, 23/11, 0, 6/11), f = -103/22.
  Problem p;
  p.H.resize(4, 4);
  p.H << 2, 0, -1, 0, 0, 1, 0, 0, -1, 0, 2, 1, 0, 0, 1, 1;
  p.g.resize(4);
  p.g << -1, -3, 1, -1;
  p.A.resize(3, 4);
  p.A << 1, 2, 1, 1, 3, 1, 2, -1, 0, 1, 4, 0;
  p.l = Eigen::Vector3d(-kInf, -kInf, 1.5);
  p.u = Eigen::Vector3d(5, 4, kInf);
  p.lb = Eigen::Vector4d::Zero();
  p.ub = Eigen::Vector4d::Constant(kInf);
  const Result r = ActiveSetSolver().solve(p);
  ASSERT_TRUE(satisfies_kkt(p, r));
  const Eigen::Vector4d expected(3.0 / 11, 23.0 / 11, 0.0, 6.0 / 11);
  EXPECT_LE((r.x - expected).lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_NEAR(r.objective, -103.0 / 22.0, 1e-12);
}

TEST(KnownProblems, EqualityConstrainedLeastNorm) {
  // min 1/2||x||^2 s.t. x1 + x2 + x3 = 3: x = (1, 1, 1), y = -1.
  Problem p;
  p.H = Eigen::Matrix3d::Identity();
  p.g = Eigen::Vector3d::Zero();
  p.A = Eigen::RowVector3d(1, 1, 1);
  p.l = p.u = Eigen::VectorXd::Constant(1, 3.0);
  const Result r = ActiveSetSolver().solve(p);
  ASSERT_TRUE(satisfies_kkt(p, r));
  EXPECT_LE((r.x - Eigen::Vector3d::Ones()).lpNorm<Eigen::Infinity>(), 1e-14);
  EXPECT_NEAR(r.y[0], -1.0, 1e-14);
}

}  // namespace
}  // namespace limbmpc::qp
