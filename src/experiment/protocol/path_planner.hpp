// Paths for the leg in joint space (thigh, shank angles from horizontal)
// that stay clear of the platform, checked with the world's own leg shapes
// (sim::ClearanceProbe). The paper follows a straight joint-space line and
// names the gap itself: "Trajectory planning could potentially avoid
// collisions with the red platform and allow the controller to reach more
// goals" (Sec. V-A).
//
// plan_path first tries the straight line; if that passes closer to the
// platform than `margin`, it searches a grid of (thigh, shank) over the
// controller's joint limits for the shortest path whose every point keeps
// the margin (Dijkstra, 8-connected), shortens it by line of sight, and
// returns its corners. A goal whose own pose puts the leg into the platform
// is unreachable, as is one no path reaches.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "limb/limb_types.hpp"
#include "sim/clearance.hpp"

namespace limbmpc::experiment {

struct PathRequest {
  limb::JointVector start, goal;
  std::vector<std::pair<double, double>> joint_limits;  // per joint: the first absolute, the others relative, rad
  double margin = 0.01;       // m the leg must keep from the platform along a planned path
  double resolution = 0.02;   // rad, grid spacing
  double reach = 0.4;         // rad the search may stray beyond the start-goal box
};

struct PathPlan {
  bool reachable = false;
  std::string reason;                  // why not, when not
  double goal_clearance = 0.0;         // m at the goal pose
  std::string goal_geom;               // the leg geom nearest the platform there
  double straight_clearance = 0.0;     // m, smallest along the straight line
  bool straight_clear = false;         // the straight line keeps the margin
  std::vector<limb::JointVector> corners;  // start, ..., goal of the planned path (empty if none)
  double planned_clearance = 0.0;      // m, smallest along the planned path
};

// The limb's clearance from the platform (m) at the absolute angles q, and
// the name of the limb part nearest it; sim::ClearanceProbe is the world's.
struct ClearanceAt {
  double distance;
  std::string part;
};
using ClearanceFunction = std::function<ClearanceAt(const limb::JointVector& q)>;
ClearanceFunction clearance_of(sim::ClearanceProbe& probe);

// Smallest clearance along the straight segment a-b, sampled every `step` rad.
double segment_clearance(const ClearanceFunction& clearance, const limb::JointVector& a, const limb::JointVector& b,
                         double step);

PathPlan plan_path(const ClearanceFunction& clearance, const PathRequest& request);

}  // namespace limbmpc::experiment
