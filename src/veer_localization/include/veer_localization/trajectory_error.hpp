// Trajectory error against a reference: absolute trajectory error after the best rigid
// alignment (Umeyama) and relative pose error over fixed travelled distance and turned angle.
#pragma once

#include <cstddef>
#include <vector>

#include "veer_localization/pose2d.hpp"

namespace veer::localization {

struct TrajectoryError {
  double ate_rmse_m{0.0};     ///< RMS position error after the best rigid alignment.
  double ate_max_m{0.0};      ///< Largest position error after that alignment.
  double rpe_trans_m{0.0};    ///< RMS translation error of relative motions over `rpe_distance_m`.
  double rpe_rot_rad{0.0};    ///< RMS rotation error of relative motions over `rpe_angle_rad`.
  std::size_t rpe_trans_pairs{0};
  std::size_t rpe_rot_pairs{0};
  Pose2D reference_from_estimate{};  ///< The alignment found.
};

/// Compares `estimate` with `reference` pose by pose (same length, at least 2). RPE pairs
/// (i, j): j is the first pose after i where the reference has travelled `rpe_distance_m`
/// (translation pairs) or turned `rpe_angle_rad` in total (rotation pairs); the error is the
/// difference of the two relative motions, E = (ref_i^-1 ref_j)^-1 (est_i^-1 est_j).
TrajectoryError trajectory_error(const std::vector<Pose2D>& estimate,
                                 const std::vector<Pose2D>& reference,
                                 double rpe_distance_m = 1.0,
                                 double rpe_angle_rad = 10.0 * 3.14159265358979323846 / 180.0);

/// The RMS position error of `estimate` against `reference` pose by pose without alignment
/// (both in one frame); 0 for empty trajectories. Precondition: the same length.
double unaligned_rmse(const std::vector<Pose2D>& estimate, const std::vector<Pose2D>& reference);

}  // namespace veer::localization
