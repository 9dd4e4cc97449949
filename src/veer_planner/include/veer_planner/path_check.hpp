// Checks of a path against a costmap: before a plan is returned, and when the costmap
// changes under the current plan (replanning).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "veer_core/costmap_view.hpp"
#include "veer_core/footprint.hpp"
#include "veer_planner/costmap_space.hpp"
#include "veer_planner/pose2d.hpp"

namespace veer::planner {

/// The first index i >= `from_index` within `lookahead_m` metres along `path` after
/// poses[from_index] such that pose i is not CostmapSpace::pose_valid or the motion from pose
/// i - 1 to pose i is not CostmapSpace::motion_valid; std::nullopt when that stretch is clear
/// or `from_index` is past the end. A negative `lookahead_m` counts as 0; infinity checks to
/// the end.
std::optional<std::size_t> first_blocked_pose(const std::vector<Pose2D>& path,
                                              const CostmapSpace& space, std::size_t from_index,
                                              double lookahead_m);

/// True when the costmap blocks `path` within `lookahead_m` metres ahead of
/// path[from_index] (see first_blocked_pose), for a robot of `footprint`; the planner
/// component calls it on each costmap update to decide whether to replan. An empty
/// `costmap` blocks every path that has a pose at or after `from_index`.
bool path_blocked(const std::vector<Pose2D>& path, const veer::core::CostmapView& costmap,
                  const veer::core::Footprint& footprint, std::size_t from_index,
                  double lookahead_m, bool allow_unknown = true);

/// An empty string when `pose` is CostmapSpace::pose_valid, else why not, as a predicate:
/// "is off the costmap", "is in a lethal cell", "is in an unknown cell (allow_unknown is
/// false)" or "is in collision (the footprint overlaps an obstacle)".
std::string pose_problem(const Pose2D& pose, const CostmapSpace& space);

/// An empty string when every pose and every motion between consecutive poses of `path` is
/// valid in `space`, each motion at most `max_spacing` metres long and every coordinate
/// finite; else what failed, naming the pose ("pose 12 (3.50, 4.25) is in a lethal cell").
std::string check_path(const std::vector<Pose2D>& path, const CostmapSpace& space,
                       double max_spacing);

}  // namespace veer::planner
