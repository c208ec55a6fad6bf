#include "experiment/protocol/path_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

#include "common/number_format.hpp"

namespace limbmpc::experiment {
namespace {

// Joint 0 is absolute (the hip's angle is the thigh's); each later joint's
// angle is relative to the link before.
bool within_limits(const PathRequest& r, const limb::JointVector& q) {
  for (Eigen::Index k = 0; k < q.size(); ++k) {
    const double joint = k == 0 ? q[0] : q[k] - q[k - 1];
    if (joint < r.joint_limits[k].first || joint > r.joint_limits[k].second) return false;
  }
  return true;
}

}  // namespace

ClearanceFunction clearance_of(sim::ClearanceProbe& probe) {
  return [&probe](const limb::JointVector& q) {
    const sim::Clearance c = probe.at(q);
    return ClearanceAt{c.distance, probe.geom_name(c.leg_geom)};
  };
}

double segment_clearance(const ClearanceFunction& clearance, const limb::JointVector& a, const limb::JointVector& b,
                         double step) {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).lpNorm<Eigen::Infinity>() / step)));
  double least = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= n; ++k) {
    const limb::JointVector q = a + (b - a) * (static_cast<double>(k) / n);
    least = std::min(least, clearance(q).distance);
  }
  return least;
}

PathPlan plan_path(const ClearanceFunction& clearance, const PathRequest& r) {
  PathPlan plan;
  const ClearanceAt at_goal = clearance(r.goal);
  plan.goal_clearance = at_goal.distance;
  plan.goal_geom = at_goal.part;
  // The straight line is good enough when it keeps the margin, or when only
  // its own ends come closer (no path can do better than its ends).
  const double ends = std::min(clearance(r.start).distance, plan.goal_clearance);
  plan.straight_clearance = segment_clearance(clearance, r.start, r.goal, 0.25 * r.resolution);
  plan.straight_clear = plan.straight_clearance >= std::min(r.margin, ends) - 1e-4;
  if (plan.goal_clearance < 0.0) {
    plan.reason = "the goal pose puts the " + plan.goal_geom + " " +
                  std::to_string(static_cast<int>(std::lround(-1000.0 * plan.goal_clearance))) +
                  " mm into the platform";
    return plan;
  }
  if (plan.straight_clear) {
    plan.reachable = true;
    plan.corners = {r.start, r.goal};
    plan.planned_clearance = plan.straight_clearance;
    return plan;
  }
  // The grid: the start-goal box grown by `reach` in every joint, the
  // first (absolute) one clipped to its limits; the other joints' limits and
  // the platform margin make cells free. Cells are numbered with the last
  // joint fastest.
  const int m = static_cast<int>(r.start.size());
  const double h = r.resolution;
  std::vector<double> lo(m);
  std::vector<int> count(m);
  long cells_total = 1;
  for (int k = 0; k < m; ++k) {
    double a = std::min(r.start[k], r.goal[k]) - r.reach, b = std::max(r.start[k], r.goal[k]) + r.reach;
    if (k == 0) {
      a = std::max(r.joint_limits[0].first, a);
      b = std::min(r.joint_limits[0].second, b);
    }
    lo[k] = a;
    count[k] = static_cast<int>(std::ceil((b - a) / h)) + 1;
    cells_total *= count[k];
  }
  // A grid too large to search (many joints at a fine resolution) is a
  // clear answer, not an hour of search.
  constexpr long kMaxCells = 4000000;
  if (cells_total > kMaxCells) {
    plan.reason = "the straight path comes within " + std::to_string(static_cast<int>(std::lround(1000.0 * r.margin))) +
                  " mm of the platform and a " + std::to_string(m) + "-joint grid at " + format_number(h) +
                  " rad is too large to search (" + std::to_string(cells_total) + " cells)";
    return plan;
  }
  const auto cell_of = [&](const limb::JointVector& q) {
    long k = 0;
    for (int j = 0; j < m; ++j) k = k * count[j] + std::lround((q[j] - lo[j]) / h);
    return k;
  };
  std::vector<int> coord(m);
  const auto decode = [&](long k) {
    for (int j = m - 1; j >= 0; --j) {
      coord[j] = static_cast<int>(k % count[j]);
      k /= count[j];
    }
  };
  const auto pose_of = [&](long k) {
    decode(k);
    limb::JointVector q(m);
    for (int j = 0; j < m; ++j) q[j] = lo[j] + coord[j] * h;
    return q;
  };
  std::vector<signed char> free(static_cast<std::size_t>(cells_total), -1);  // -1 unknown, 0 blocked, 1 free
  const auto is_free = [&](long k) {
    signed char& f = free[k];
    if (f < 0) {
      const limb::JointVector q = pose_of(k);
      f = within_limits(r, q) && clearance(q).distance >= r.margin ? 1 : 0;
    }
    return f == 1;
  };
  const long start = cell_of(r.start), goal = cell_of(r.goal);
  // The start and the goal themselves may sit closer than the margin (the
  // leg rests near the platform at the start): they are allowed endpoints.
  free[start] = 1;
  free[goal] = 1;
  // Neighbours: every offset in {-1, 0, 1}^m but zero, the first joint's
  // slowest; a step costs its length (std::hypot for two joints, as ever).
  std::vector<std::vector<int>> offsets;
  std::vector<double> lengths;
  {
    std::vector<int> d(m, -1);
    for (;;) {
      bool zero = true;
      double sq = 0.0;
      for (int j = 0; j < m; ++j) {
        zero = zero && d[j] == 0;
        sq += d[j] * d[j];
      }
      if (!zero) {
        offsets.push_back(d);
        lengths.push_back(h * (m == 2 ? std::hypot(d[0], d[1]) : std::sqrt(sq)));
      }
      int j = m - 1;
      while (j >= 0 && ++d[j] > 1) d[j--] = -1;
      if (j < 0) break;
    }
  }
  std::vector<double> cost(free.size(), std::numeric_limits<double>::infinity());
  std::vector<long> from(free.size(), -1);
  using Item = std::pair<double, long>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  cost[start] = 0.0;
  open.push({0.0, start});
  std::vector<int> here(m);
  while (!open.empty()) {
    const auto [c, k] = open.top();
    open.pop();
    if (c > cost[k]) continue;
    if (k == goal) break;
    decode(k);
    here = coord;
    for (std::size_t o = 0; o < offsets.size(); ++o) {
      long next_cell = 0;
      bool inside = true;
      for (int j = 0; j < m && inside; ++j) {
        const int a = here[j] + offsets[o][j];
        inside = a >= 0 && a < count[j];
        next_cell = next_cell * count[j] + a;
      }
      if (!inside || !is_free(next_cell)) continue;
      const double next = c + lengths[o];
      if (next < cost[next_cell]) {
        cost[next_cell] = next;
        from[next_cell] = k;
        open.push({next, next_cell});
      }
    }
  }
  if (from[goal] < 0) {
    plan.reason = "no path keeps " + std::to_string(static_cast<int>(std::lround(1000.0 * r.margin))) +
                  " mm from the platform within the joint limits";
    return plan;
  }
  std::vector<limb::JointVector> cells;
  for (long k = goal; k >= 0; k = from[k]) cells.push_back(pose_of(k));
  std::reverse(cells.begin(), cells.end());
  cells.front() = r.start;
  cells.back() = r.goal;
  // Line of sight: from each corner, go on along the cells while the
  // straight segment to the next one still keeps the margin (the goal's own
  // clearance near the goal), and put a corner where it no longer does.
  plan.corners = {r.start};
  std::size_t at = 0;
  plan.planned_clearance = std::numeric_limits<double>::infinity();
  while (at + 1 < cells.size()) {
    std::size_t best = at + 1;
    double best_clearance = segment_clearance(clearance, cells[at], cells[best], 0.25 * h);
    for (std::size_t k = at + 2; k < cells.size(); ++k) {
      const double needed = k + 1 == cells.size() ? std::min(r.margin, plan.goal_clearance) : r.margin;
      const double c = segment_clearance(clearance, cells[at], cells[k], 0.25 * h);
      if (c < needed) break;
      best = k;
      best_clearance = c;
    }
    plan.corners.push_back(cells[best]);
    plan.planned_clearance = std::min(plan.planned_clearance, best_clearance);
    at = best;
  }
  plan.reachable = true;
  return plan;
}

}  // namespace limbmpc::experiment
