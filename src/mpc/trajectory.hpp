// Straight joint-space waypoints and the rule for following them (paper
// Sec. IV-B): waypoints evenly spaced with the largest joint step at most
// q_step; while T_i is active the MPC asks for dq_des = T_i - q; T_{i+1}
// becomes active once every joint is within q_thresh of T_i; the last
// waypoint (the goal) needs q_thresh_goal.
#pragma once

#include <span>
#include <vector>

#include "limb/limb_types.hpp"

namespace limbmpc::mpc {

struct TrajectoryParams {
  double q_step = 0.01;          // rad, largest step between waypoints
  double q_thresh = 0.05;        // rad, to advance past an intermediate waypoint
  double q_thresh_goal = 0.01;   // rad, to reach the goal
};

std::vector<limb::JointVector> straight_waypoints(const limb::JointVector& from, const limb::JointVector& to,
                                                  double q_step);
// Waypoints along a polyline through `corners` (the first is where the leg
// is), each segment spaced as straight_waypoints; every corner is a waypoint.
std::vector<limb::JointVector> polyline_waypoints(const std::vector<limb::JointVector>& corners, double q_step);

class WaypointFollower {
 public:
  WaypointFollower(std::vector<limb::JointVector> waypoints, const TrajectoryParams& params);

  // Advances past the active waypoint if q is within its threshold (at most
  // one waypoint per call, as the paper's loop does), and returns the
  // waypoint now active.
  const limb::JointVector& update(const limb::JointVector& q);
  bool at_goal(const limb::JointVector& q) const;  // last waypoint active and within q_thresh_goal
  int active_index() const { return active_; }
  int size() const { return static_cast<int>(waypoints_.size()); }
  const limb::JointVector& goal() const { return waypoints_.back(); }
  const limb::JointVector& active() const { return waypoints_[active_]; }
  // The waypoints after the active one (what a horizon MPC aims at next).
  std::span<const limb::JointVector> ahead() const {
    return std::span<const limb::JointVector>(waypoints_).subspan(static_cast<std::size_t>(active_) + 1);
  }

 private:
  std::vector<limb::JointVector> waypoints_;
  TrajectoryParams params_;
  int active_ = 0;
};

}  // namespace limbmpc::mpc
