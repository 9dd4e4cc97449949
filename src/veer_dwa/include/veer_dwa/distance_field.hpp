// The distance from every cell of a costmap to the nearest obstacle cell, exact: the
// precomputed field that lets the controller check ~10^5 footprint poses a cycle.
#pragma once

#include <cstdint>
#include <vector>

#include "veer_core/costmap_view.hpp"

namespace veer::dwa {

/// Distances in metres between cell centres, from each cell to the nearest cell whose cost
/// is kLethalObstacle (and kNoInformation too when `unknown_is_obstacle`), capped at
/// `max_distance`: a cell farther than that, or any cell of a costmap without obstacles,
/// holds max_distance. Computed with the exact two-pass Euclidean distance transform of
/// Felzenszwalb and Huttenlocher: the value equals sqrt(dx^2 + dy^2) * resolution for the
/// nearest obstacle cell, bit for bit what a brute-force search gives (distance_brute_force).
class DistanceField {
 public:
  DistanceField() = default;
  DistanceField(const core::CostmapView& view, double max_distance, bool unknown_is_obstacle = false);

  /// Rebuilds for a new costmap (reusing the buffers).
  void update(const core::CostmapView& view, double max_distance, bool unknown_is_obstacle = false);

  const core::GridGeometry& geometry() const { return geometry_; }
  double max_distance() const { return max_distance_; }

  /// The distance of the cell holding (wx, wy); max_distance off the grid (the controller
  /// treats what its local costmap does not cover as unknown, hence free).
  double at(double wx, double wy) const {
    const double gx = (wx - origin_x_) * inv_resolution_;
    const double gy = (wy - origin_y_) * inv_resolution_;
    if (!(gx >= 0.0 && gy >= 0.0 && gx < size_x_ && gy < size_y_)) return max_distance_;
    return distance_[static_cast<size_t>(static_cast<int>(gy)) * size_x_ + static_cast<int>(gx)];
  }
  /// The distance of cell (mx, my), which must be on the grid.
  double cell(int mx, int my) const { return distance_[static_cast<size_t>(my) * size_x_ + mx]; }

 private:
  core::GridGeometry geometry_{};
  double max_distance_{0.0};
  double origin_x_{0.0}, origin_y_{0.0}, inv_resolution_{1.0};
  int size_x_{0}, size_y_{0};
  std::vector<double> distance_;
  // Scratch of the transform.
  std::vector<double> column_, f_, z_;
  std::vector<int> v_;
};

/// The same distance by searching every cell within max_distance: the baseline that the
/// field must equal.
double distance_brute_force(const core::CostmapView& view, double wx, double wy, double max_distance,
                            bool unknown_is_obstacle = false);

}  // namespace veer::dwa
