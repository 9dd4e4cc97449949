// The global planner: a path from the robot's pose to a goal on the global costmap.
#pragma once

#include <cstdint>

#include "veer_core/costmap_view.hpp"
#include "veer_planner/plan_result.hpp"
#include "veer_planner/planner_config.hpp"
#include "veer_planner/pose2d.hpp"

namespace veer::planner {

/// Plans with the planner PlannerConfig::planner names, within its time budget:
/// - "hybrid": GridAStar on the costmap (cost-aware, exact, and a proof when there is no
///   path), shortcut_polyline, OMPL's PathSimplifier (vertex reduction, shortcutting) in the
///   continuous plane, then the smoothing pass tighten_polyline;
/// - "astar": GridAStar alone, the path through the cell centres;
/// - an OMPL planner ("rrtstar", "bitstar", ...): OMPL on the plane, the costmap wrapped as
///   its validity checker, motion validator and objective (path length plus integrated cost),
///   then the same simplification and smoothing.
/// Every path is resampled (poses at most a cell apart, headings along the path) and checked
/// against the costmap with the footprint (check_path) before it is returned: a path through
/// an obstacle is never returned. The robot is planned in R^2 with headings along the path;
/// for a polygon footprint every motion is checked with the heading it is driven at.
///
/// Not thread-safe: one plan() at a time per planner (the OMPL planners share OMPL's global
/// random seed, see set_random_seed()). Constructing one lowers OMPL's console output to
/// warnings and errors.
class GlobalPlanner {
 public:
  explicit GlobalPlanner(PlannerConfig config);
  GlobalPlanner(const GlobalPlanner&) = delete;
  GlobalPlanner& operator=(const GlobalPlanner&) = delete;

  const PlannerConfig& config() const { return config_; }

  /// A path on `costmap` from `start` to `goal` (both in costmap.frame_id()). Never throws
  /// for bad input: an invalid configuration, an empty costmap, a pose that is not finite or
  /// off the map, a start or goal in a blocked cell (the goal moved by the tolerance when
  /// allowed), no path or no path within the budget each give ok = false and an error that
  /// says which, e.g. "start (1.00, 2.00) is in a lethal cell", "no path within 0.50 s".
  PlanResult plan(const veer::core::CostmapView& costmap, const Pose2D& start,
                  const Pose2D& goal) const;

 private:
  PlannerConfig config_;
};

/// Seeds OMPL's random number generators. Call it once, before the first GlobalPlanner is
/// made, for repeatable sampling (tests, benchmarks); later calls have no effect.
void set_random_seed(std::uint32_t seed);

}  // namespace veer::planner
