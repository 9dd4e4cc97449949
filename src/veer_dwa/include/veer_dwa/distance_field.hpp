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
  /// treats what its local costmap does not cover as unknown, hence free). The cell is the
  /// grid's own (GridGeometry::world_to_map), so that a point on a cell border reads the
  /// cell a brute-force search of the costmap would.
  double at(double wx, double wy) const {
    int mx, my;
    return geometry_.world_to_map(wx, wy, mx, my) ? cell(mx, my) : max_distance_;
  }
  /// The distance of cell (mx, my), which must be on the grid.
  double cell(int mx, int my) const { return distance_[static_cast<size_t>(my) * size_x_ + mx]; }
  /// The cells row by row (index my * size_x + mx), followed by one more cell holding
  /// max_distance: the value of every point off the grid, so that a lookup can select its
  /// index instead of branching.
  const double* cells() const { return distance_.data(); }

 private:
  core::GridGeometry geometry_{};
  double max_distance_{0.0};
  int size_x_{0}, size_y_{0};
  std::vector<double> distance_;
  // Scratch of the transform.
  std::vector<int64_t> column_, f_, v_, z_num_, z_den_;
  std::vector<double> sqrt_table_;
};

/// The same distance by searching every cell within max_distance: the baseline that the
/// field must equal.
double distance_brute_force(const core::CostmapView& view, double wx, double wy, double max_distance,
                            bool unknown_is_obstacle = false);

}  // namespace veer::dwa
