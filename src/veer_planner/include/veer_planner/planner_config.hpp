// The global planner's configuration: which planner, its time budget, the cost weight, goal
// tolerance and the footprint.
#pragma once

#include <string>
#include <vector>

#include "veer_core/footprint.hpp"

namespace veer::planner {

/// The planners GlobalPlanner can run, by the name PlannerConfig::planner takes:
/// "hybrid" (default: grid A* on the costmap, then OMPL's simplifier and a smoothing pass in
/// the continuous plane), "astar" (the grid A* alone, the fallback and the baseline), and the
/// OMPL planners "rrtstar", "informed_rrtstar", "prmstar", "lazyprmstar", "bitstar",
/// "abitstar", "rrtconnect" (each followed by the same simplification and smoothing).
const std::vector<std::string>& planner_names();

/// True when `name` is one of planner_names().
bool is_known_planner(const std::string& name);

/// Plain configuration with defaults; GlobalPlanner checks it with validate() on every call.
struct PlannerConfig {
  /// One of planner_names().
  std::string planner{"hybrid"};
  /// Seconds of wall-clock time one plan() may take, > 0. Sampling planners that optimise
  /// (RRT*, BIT*, ...) use all of it; the others stop at their answer.
  double time_budget_s{1.0};
  /// Weight of the costmap cost against length: a metre through a cell of cost c (0..252)
  /// costs 1 + cost_weight * c / 252. 0 plans the shortest path. >= 0.
  double cost_weight{2.0};
  /// Cells of kNoInformation (255) may be crossed (at the cost of free space).
  bool allow_unknown{true};
  /// A goal whose cell is blocked is moved to the nearest free cell within goal_tolerance_m
  /// (as NavFn's tolerance); otherwise such a goal is an error.
  bool allow_goal_tolerance{false};
  /// Metres, >= 0; used only with allow_goal_tolerance.
  double goal_tolerance_m{0.5};
  /// The robot's footprint in base_link. The default, a disc of radius 0, is a point robot:
  /// only the cells its centre crosses count.
  veer::core::Footprint footprint{veer::core::Footprint::circle(0.0)};

  /// An empty string when the configuration is usable, else what is wrong with it.
  std::string validate() const;
};

}  // namespace veer::planner
