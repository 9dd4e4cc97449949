// Turning a grid path into a short, smooth path in the plane: shortcuts, corner tightening,
// and resampling into poses with headings.
#pragma once

#include <Eigen/Core>
#include <chrono>
#include <vector>

#include "veer_planner/costmap_space.hpp"
#include "veer_planner/pose2d.hpp"

namespace veer::planner {

/// Metres along the polyline `points`.
double polyline_length(const std::vector<Eigen::Vector2d>& points);

/// CostmapSpace::motion_cost summed along the polyline `points`.
double polyline_cost(const std::vector<Eigen::Vector2d>& points, const CostmapSpace& space);

/// True when every motion of the polyline `points` is CostmapSpace::motion_valid and, for a
/// polygon footprint, every turn on the spot at its interior points is turn_valid.
bool polyline_valid(const std::vector<Eigen::Vector2d>& points, const CostmapSpace& space);

/// Greedy string pulling: from each kept point, the farthest later point that a valid
/// straight motion reaches at no more cost than the stretch of `points` it replaces (found by
/// doubling, then bisection). `points` must be a valid polyline; so is the result, which
/// keeps the first and the last point and costs no more.
std::vector<Eigen::Vector2d> shortcut_polyline(const std::vector<Eigen::Vector2d>& points,
                                               const CostmapSpace& space);

/// The smoothing pass: sweeps over the interior points, sliding each towards the chord of its
/// neighbours and along either of its two segments as far as the motions stay valid and the
/// cost drops, and dropping points that the chord makes unnecessary; at most `max_sweeps`
/// sweeps, stopping early when a sweep gains less than a thousandth of a cell or `deadline`
/// passes. A valid polyline stays valid and never costs more.
void tighten_polyline(std::vector<Eigen::Vector2d>& points, const CostmapSpace& space,
                      std::chrono::steady_clock::time_point deadline, int max_sweeps = 30);

/// For a polygon footprint: every interior point whose turn on the spot is not turn_valid is
/// cut into two points on its segments, d before and d after it (d from one cell up to eight
/// cells or half the shorter segment), so that the turn becomes two smaller ones; the first d
/// whose chord and two turns are valid is taken. The motions along the old segments stay
/// (the new points are on them) and no other turn changes. Returns false when some corner
/// could not be cut (`points` then holds the corners cut so far); true, with `points`
/// unchanged, for a disc footprint.
bool repair_turns(std::vector<Eigen::Vector2d>& points, const CostmapSpace& space);

/// Poses along the polyline `points` (at least one point), consecutive poses at most
/// `max_spacing` metres apart (> 0), each heading along its segment; the last pose heads
/// `goal_yaw`. Points that repeat the one before are dropped.
std::vector<Pose2D> resample_polyline(const std::vector<Eigen::Vector2d>& points,
                                      double max_spacing, double goal_yaw);

}  // namespace veer::planner
