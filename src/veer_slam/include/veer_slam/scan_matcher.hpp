// Hector-style scan-to-map matching: Gauss-Newton on the bilinearly interpolated occupancy of
// a LogOddsGrid, minimising sum_i (1 - M(S_i(pose)))^2 over the scan's end points S_i.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "veer_localization/pose2d.hpp"
#include "veer_slam/log_odds_grid.hpp"

namespace veer::slam {

using veer::localization::Pose2D;

struct MatchResult {
  Pose2D pose;              ///< The laser pose found.
  Eigen::Matrix3d hessian;  ///< Gauss-Newton H = sum J^T J at `pose` (information, not scaled).
  double mean_occupancy{0.0};  ///< Mean of M over the end points at `pose`, 0..1.
  int iterations{0};
};

/// A soft pull towards a predicted pose (odometry), so that directions the scan does not
/// constrain (a corridor's length) follow the prediction: the cost gains
/// translation_weight^2 |t - t_prior|^2 + rotation_weight^2 (theta - theta_prior)^2 beside the
/// mean squared map residual.
struct MatchPrior {
  Pose2D pose;
  double translation_weight{0.0};  ///< 1/m
  double rotation_weight{0.0};     ///< 1/rad
};

/// Refines `initial` by at most `max_iterations` Gauss-Newton steps on `grid`, minimising the
/// mean of (1 - M)^2 over `points` (the scan's end points in the laser frame) plus the
/// `prior` term when given. A step that does not lower the cost is halved; matching stops
/// when none does or a step is below 1e-4 m and 1e-4 rad.
MatchResult match_scan(const LogOddsGrid& grid, const std::vector<Eigen::Vector2d>& points,
                       const Pose2D& initial, int max_iterations,
                       const MatchPrior* prior = nullptr);

}  // namespace veer::slam
