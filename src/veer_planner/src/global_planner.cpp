#include "veer_planner/global_planner.hpp"

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "ompl_planning.hpp"
#include "veer_planner/costmap_space.hpp"
#include "veer_planner/grid_astar.hpp"
#include "veer_planner/path_check.hpp"
#include "veer_planner/path_smoothing.hpp"

namespace veer::planner {
namespace {

using Clock = std::chrono::steady_clock;

// The share of the budget an OMPL planner may spend solving; the rest is for simplifying.
constexpr double kSolveShare = 0.9;

std::string where(const char* what, const Pose2D& p) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), "%s (%.2f, %.2f)", what, p.x, p.y);
  return buf;
}

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f s", s);
  return buf;
}

bool finite(const Pose2D& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw);
}

Cell cell_of(const veer::core::CostmapView& view, const Pose2D& p) {
  Cell c;
  view.world_to_map(p.x, p.y, c.x, c.y);
  return c;
}

// The valid pose nearest to `goal` at a cell centre within `tolerance` metres, if any.
std::optional<Pose2D> nearest_valid_goal(const CostmapSpace& space, const Pose2D& goal,
                                         double tolerance) {
  const veer::core::CostmapView& view = space.view();
  const double res = view.resolution();
  const Cell centre = cell_of(view, goal);
  const int reach = static_cast<int>(std::ceil(tolerance / res)) + 1;
  std::optional<Pose2D> best;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int my = centre.y - reach; my <= centre.y + reach; ++my) {
    for (int mx = centre.x - reach; mx <= centre.x + reach; ++mx) {
      if (!view.contains(mx, my)) continue;
      const Eigen::Vector2d c = view.map_to_world(mx, my);
      const double d2 = (c - Eigen::Vector2d(goal.x, goal.y)).squaredNorm();
      if (d2 > tolerance * tolerance || d2 >= best_d2) continue;
      const Pose2D candidate{c.x(), c.y(), goal.yaw};
      if (!space.pose_valid(candidate)) continue;
      best = candidate;
      best_d2 = d2;
    }
  }
  return best;
}

}  // namespace

GlobalPlanner::GlobalPlanner(PlannerConfig config) : config_(std::move(config)) {
  if (ompl::msg::getLogLevel() < ompl::msg::LOG_WARN) ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
}

void set_random_seed(std::uint32_t seed) { ompl::RNG::setSeed(seed); }

PlanResult GlobalPlanner::plan(const veer::core::CostmapView& costmap, const Pose2D& start,
                               const Pose2D& goal) const {
  const Clock::time_point t0 = Clock::now();
  PlanResult result;
  result.goal = goal;
  auto fail = [&](std::string error) {
    result.ok = false;
    result.error = std::move(error);
    result.poses.clear();
    result.length = 0.0;
    result.planning_time = std::chrono::duration<double>(Clock::now() - t0).count();
    return result;
  };

  if (std::string e = config_.validate(); !e.empty())
    return fail("bad planner configuration: " + e);
  if (costmap.empty()) return fail("the costmap is empty");
  if (!(std::isfinite(costmap.resolution()) && costmap.resolution() > 0.0)) {
    return fail("the costmap's resolution must be positive, got " +
                std::to_string(costmap.resolution()));
  }
  if (!finite(start)) return fail("start is not finite");
  if (!finite(goal)) return fail("goal is not finite");
  const double budget = config_.time_budget_s;
  const Clock::time_point deadline =
      t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(budget));

  const CostmapSpace space(costmap, config_.footprint, config_.cost_weight, config_.allow_unknown);
  if (std::string e = pose_problem(start, space); !e.empty())
    return fail(where("start", start) + " " + e);
  Pose2D goal_used = goal;
  if (std::string e = pose_problem(goal, space); !e.empty()) {
    int mx, my;
    if (!config_.allow_goal_tolerance || !costmap.world_to_map(goal.x, goal.y, mx, my)) {
      return fail(where("goal", goal) + " " + e);
    }
    const std::optional<Pose2D> moved = nearest_valid_goal(space, goal, config_.goal_tolerance_m);
    if (!moved) {
      char buf[64];
      std::snprintf(buf, sizeof(buf), " and no free cell is within %.2f m",
                    config_.goal_tolerance_m);
      return fail(where("goal", goal) + " " + e + buf);
    }
    goal_used = *moved;
    result.goal_moved = true;
  }
  result.goal = goal_used;

  const Eigen::Vector2d from(start.x, start.y), to(goal_used.x, goal_used.y);
  std::vector<Eigen::Vector2d> points;
  const std::string& name = config_.planner;
  if (name == "astar" || name == "hybrid") {
    const GridPath grid =
        GridAStar(space).search(cell_of(costmap, start), cell_of(costmap, goal_used), deadline);
    if (grid.timed_out) return fail("no path within " + seconds(budget) + " (grid search)");
    if (!grid.found) return fail("no path: the goal is not reachable from the start");
    points.push_back(from);
    for (const Cell& c : grid.cells) points.push_back(space.cell_centre(c.x, c.y));
    points.push_back(to);
    if (name == "hybrid") {
      points = shortcut_polyline(points, space);
      points = detail::simplify_with_ompl(points, space, deadline);
      tighten_polyline(points, space, deadline);
    }
  } else {
    const Clock::time_point solve_deadline =
        t0 + std::chrono::duration_cast<Clock::duration>(
                 std::chrono::duration<double>(budget * kSolveShare));
    detail::OmplOutcome outcome = detail::plan_with_ompl(name, space, from, to, solve_deadline);
    if (!outcome.solved) return fail("no path within " + seconds(budget) + " (" + name + ")");
    points = shortcut_polyline(outcome.points, space);
    points = detail::simplify_with_ompl(points, space, deadline);
    tighten_polyline(points, space, deadline);
  }

  result.poses = resample_polyline(points, costmap.resolution(), goal_used.yaw);
  if (std::string e = check_path(result.poses, space, costmap.resolution()); !e.empty()) {
    // A corner of the grid search that no shortcut removed may be a turn on the spot that
    // touches (the grid search does not check turns): cut such corners, then check again.
    std::vector<Eigen::Vector2d> cut = points;
    if (!repair_turns(cut, space)) return fail("the planned path failed the costmap check: " + e);
    result.poses = resample_polyline(cut, costmap.resolution(), goal_used.yaw);
    if (std::string again = check_path(result.poses, space, costmap.resolution()); !again.empty()) {
      return fail("the planned path failed the costmap check: " + again);
    }
  }
  result.ok = true;
  result.length = 0.0;
  for (std::size_t i = 1; i < result.poses.size(); ++i) {
    result.length += std::hypot(result.poses[i].x - result.poses[i - 1].x,
                                result.poses[i].y - result.poses[i - 1].y);
  }
  result.planning_time = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

}  // namespace veer::planner
