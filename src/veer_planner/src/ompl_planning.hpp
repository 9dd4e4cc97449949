// The OMPL side of the planner (private): the costmap wrapped as OMPL's validity checker,
// motion validator and optimisation objective over R^2, planners allocated by name, and
// OMPL's path simplifier.
#pragma once

#include <Eigen/Core>
#include <chrono>
#include <string>
#include <vector>

#include "veer_planner/costmap_space.hpp"

namespace veer::planner::detail {

using Clock = std::chrono::steady_clock;

/// True when `name` is one of the OMPL planners PlannerConfig::planner takes.
bool is_ompl_planner(const std::string& name);

struct OmplOutcome {
  bool solved{false};
  /// The exact solution's states, start to goal.
  std::vector<Eigen::Vector2d> points{};
};

/// Runs OMPL planner `name` from `start` to `goal` (valid points of `space`) in the plane of
/// the costmap until it returns or `deadline` passes; only an exact solution counts.
OmplOutcome plan_with_ompl(const std::string& name, const CostmapSpace& space,
                           const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                           Clock::time_point deadline);

/// OMPL's PathSimplifier on the valid polyline `points`: vertex reduction (kept only when it
/// does not raise the cost) and cost-aware shortcutting, each pass once, stopping at
/// `deadline`. The result is valid and costs no more.
std::vector<Eigen::Vector2d> simplify_with_ompl(const std::vector<Eigen::Vector2d>& points,
                                                const CostmapSpace& space,
                                                Clock::time_point deadline);

}  // namespace veer::planner::detail
