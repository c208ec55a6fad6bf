// Paths around the platform: the straight line when it is clear, a planned
// path around an obstacle when it is not, and unreachable goals with reasons.
#include <gtest/gtest.h>

#include <cmath>

#include "experiment/protocol/path_planner.hpp"
#include "sim/clearance.hpp"

namespace limbmpc::experiment {
namespace {

limb::JointVector q(double thigh, double shank) {
  limb::JointVector v(2);
  v << thigh, shank;
  return v;
}

PathRequest request(limb::JointVector start, limb::JointVector goal) {
  PathRequest r;
  r.start = std::move(start);
  r.goal = std::move(goal);
  r.joint_limits = {{-0.785, 2.051}, {-1.824, -0.01}};
  return r;
}

// A disc of radius 0.1 in joint space, as if the platform stood there.
ClearanceAt disc(const limb::JointVector& p) {
  return {std::hypot(p[0] - 0.6, p[1] - 0.2) - 0.1, "disc"};
}

TEST(PathPlanner, GoesAroundAnObstacleTheStraightLineHits) {
  const PathRequest r = request(q(0.3, 0.0), q(0.9, 0.4));
  const PathPlan plan = plan_path(disc, r);
  ASSERT_TRUE(plan.reachable) << plan.reason;
  EXPECT_FALSE(plan.straight_clear);
  EXPECT_LT(plan.straight_clearance, 0.0);
  ASSERT_GE(plan.corners.size(), 3u);
  EXPECT_EQ(plan.corners.front(), r.start);
  EXPECT_EQ(plan.corners.back(), r.goal);
  EXPECT_GE(plan.planned_clearance, r.margin);
  double length = 0.0;
  for (std::size_t k = 0; k + 1 < plan.corners.size(); ++k) {
    EXPECT_GE(segment_clearance(disc, plan.corners[k], plan.corners[k + 1], 0.001), r.margin - 1e-9) << k;
    const limb::JointVector& c = plan.corners[k + 1];
    EXPECT_LE(c[1] - c[0], -0.01 + 1e-9) << "the knee stays within its limit";
    length += (plan.corners[k + 1] - plan.corners[k]).norm();
  }
  // Around the disc, not a long way round: the straight line is 0.72 rad.
  EXPECT_LT(length, 0.72 + 0.25);
}

TEST(PathPlanner, TakesTheStraightLineWhenItIsClearAndRefusesAGoalInsideTheObstacle) {
  const PathPlan clear = plan_path(disc, request(q(0.3, 0.0), q(0.4, 0.3)));
  EXPECT_TRUE(clear.reachable);
  EXPECT_TRUE(clear.straight_clear);
  EXPECT_EQ(clear.corners.size(), 2u);
  const PathPlan inside = plan_path(disc, request(q(0.3, 0.0), q(0.62, 0.2)));
  EXPECT_FALSE(inside.reachable);
  EXPECT_NE(inside.reason.find("into the platform"), std::string::npos) << inside.reason;
}

TEST(PathPlanner, TheWorldsLegShapesMakeLowShankGoalsUnreachable) {
  const sim::Scene scene = sim::Scene::load(LIMBMPC_SOURCE_DIR "/models/supine_human.xml");
  sim::ClearanceProbe probe(scene);
  const ClearanceFunction world = clearance_of(probe);
  // The start pose clears the platform; a low thigh with the shank pointing
  // down puts the foot into it (Fig. 4's platform row).
  EXPECT_GT(world(q(0.2, -0.1)).distance, 0.02);
  const PathPlan low = plan_path(world, request(q(0.2, -0.1), q(0.157, -0.6)));
  EXPECT_FALSE(low.reachable);
  EXPECT_LT(low.goal_clearance, -0.1);
  EXPECT_EQ(low.goal_geom, "r_foot");
  const PathPlan goal1 = plan_path(world, request(q(0.2, -0.1), q(0.628, 0.385)));
  EXPECT_TRUE(goal1.reachable);
  EXPECT_TRUE(goal1.straight_clear);
  // The probe's distance is MuJoCo's: the shank paddle side of the leg
  // rises with the thigh.
  EXPECT_GT(world(q(0.4, 0.0)).distance, world(q(0.2, 0.0)).distance);
}

}  // namespace
}  // namespace limbmpc::experiment
