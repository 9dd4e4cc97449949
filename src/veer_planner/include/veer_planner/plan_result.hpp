// What GlobalPlanner::plan returns.
#pragma once

#include <string>
#include <vector>

#include "veer_planner/pose2d.hpp"

namespace veer::planner {

/// A plan, or why there is none. When `ok`, `poses` runs from the start to the goal (the
/// moved goal when the goal tolerance applied), consecutive poses at most the costmap's
/// resolution apart, each heading along the path (the last one the goal's heading), and the
/// whole path has passed the costmap check. When not `ok`, `poses` is empty and `error` says
/// which check failed.
struct PlanResult {
  bool ok{false};
  std::string error{};
  std::vector<Pose2D> poses{};
  /// Metres along `poses`.
  double length{0.0};
  /// Wall-clock seconds plan() took, failures included.
  double planning_time{0.0};
  /// The goal the path ends at: the requested one, or the free cell it was moved to.
  Pose2D goal{};
  /// True when allow_goal_tolerance moved the goal.
  bool goal_moved{false};
};

}  // namespace veer::planner
