// Checks the navigator makes on a goal and a plan against the global costmap.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "veer_core/costmap_view.hpp"

namespace veer::nav {

/// Why a goal at (x, y), in the costmap's frame, cannot be accepted, or empty when it can: it
/// lies outside the costmap, in a lethal cell, or (unless allow_unknown) in unknown space.
std::string check_goal(const veer::core::CostmapView& view, double x, double y,
                       bool allow_unknown);

/// Path length still to go: from `p` to the path's pose nearest it, then along the path to
/// its end. 0 for an empty path.
double remaining_length(const std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& p);

}  // namespace veer::nav
