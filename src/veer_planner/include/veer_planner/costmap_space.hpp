// The costmap as the planners see it: which cells the robot's centre may enter, which
// straight motions are free, and what a motion costs (length plus integrated cell cost).
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <memory>

#include "veer_core/costmap_view.hpp"
#include "veer_core/footprint.hpp"
#include "veer_core/footprint_checker.hpp"
#include "veer_planner/pose2d.hpp"

namespace veer::planner {

/// The shared geometry of every planner here, the grid search and the OMPL adapters alike.
///
/// A cell is passable when it is not kLethalObstacle, not kNoInformation unless
/// `allow_unknown`, and (for a footprint wider than a point) the disc of the footprint's
/// inscribed radius (the whole footprint, for a disc) at its centre does not collide. A
/// straight motion is valid when every cell whose closed square it touches is passable (so a
/// motion through the corner point of two blocked cells is not, exactly as the octile rule
/// "no diagonal move past a blocked corner"), and, for a footprint wider than a point, the
/// footprint at poses at most half a cell apart along it, heading along the motion, does not
/// collide. A point within 1e-6 of a cell's side (in cells) touches the cell for the
/// motions a planner makes (motion_valid of two points), within 1e-9 for the checks of a given
/// path (motion_valid of two poses): every piece of a planned motion passes the check.
///
/// `view` and `footprint` must outlive the space. Every method is const and safe to call from
/// several threads (the passability cache is atomic). Not copyable.
class CostmapSpace {
 public:
  CostmapSpace(const veer::core::CostmapView& view, const veer::core::Footprint& footprint,
               double cost_weight, bool allow_unknown);
  /// A temporary footprint would not outlive the space (it keeps a pointer to it).
  CostmapSpace(const veer::core::CostmapView& view, veer::core::Footprint&& footprint,
               double cost_weight, bool allow_unknown) = delete;
  CostmapSpace(const CostmapSpace&) = delete;
  CostmapSpace& operator=(const CostmapSpace&) = delete;

  const veer::core::CostmapView& view() const { return view_; }
  double resolution() const { return view_.resolution(); }
  /// True when the footprint is a disc of radius 0.
  bool point_robot() const { return point_robot_; }
  /// True when some cell costs between 1 and 252 and cost_weight > 0: costs matter.
  bool has_soft_costs() const { return soft_costs_; }
  double cost_weight() const { return cost_weight_; }
  bool allow_unknown() const { return allow_unknown_; }

  /// Whether the robot's centre may be in cell (mx, my); false off the map.
  bool cell_passable(int mx, int my) const;
  /// The cost of a metre in cell (mx, my): 1 + cost_weight * min(cost, 252) / 252, with
  /// kNoInformation counted as free space; 1 + cost_weight off the map.
  double cell_cost_factor(int mx, int my) const;
  /// The lowest possible cost of a metre: 1.
  static constexpr double kMinCostFactor = 1.0;

  /// True when `p` is on the map in a passable cell.
  bool point_valid(const Eigen::Vector2d& p) const;
  /// point_valid() and the full footprint at the pose does not collide.
  bool pose_valid(const Pose2D& pose) const;
  /// The straight motion from `a` to `b`, heading along it (see the class comment).
  bool motion_valid(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  /// The motion of a differential-drive robot between path poses: straight from `a` to `b`
  /// heading a.yaw, then turning on the spot at `b` to b.yaw (turn_valid).
  bool motion_valid(const Pose2D& a, const Pose2D& b) const;
  /// The footprint turning on the spot at `at` from `yaw_from` to `yaw_to` (the shorter way),
  /// checked at least every 0.1 rad; always true for a disc, which turning does not change.
  bool turn_valid(const Eigen::Vector2d& at, double yaw_from, double yaw_to) const;
  /// True when the footprint is a polygon, whose checks depend on the heading.
  bool heading_matters() const { return !footprint_->is_circle(); }
  /// The cost of the straight motion from `a` to `b`: the integral of cell_cost_factor()
  /// along it, in metres (its length when has_soft_costs() is false).
  double motion_cost(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

  /// The centre of cell (mx, my).
  Eigen::Vector2d cell_centre(int mx, int my) const { return view_.map_to_world(mx, my); }

 private:
  bool compute_passable(int mx, int my) const;
  bool cells_passable_along(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double eps) const;

  const veer::core::CostmapView view_;
  const veer::core::Footprint position_footprint_;  // The disc checked in every cell.
  const veer::core::Footprint* footprint_;
  veer::core::FootprintChecker position_checker_;
  veer::core::FootprintChecker footprint_checker_;
  double cost_weight_{0.0};
  bool allow_unknown_{true};
  bool point_robot_{true};
  bool soft_costs_{false};
  // Per cell: 0 not yet known, 1 passable, 2 blocked.
  std::unique_ptr<std::atomic<uint8_t>[]> passable_;
};

}  // namespace veer::planner
