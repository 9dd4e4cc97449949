// A 2D occupancy map in the layout of nav_msgs/OccupancyGrid: row-major from the origin cell,
// values -1 (unknown) or 0..100 (occupancy in percent).
#pragma once

#include <cstdint>
#include <vector>

#include "veer_localization/pose2d.hpp"

namespace veer::localization {

struct OccupancyMap {
  double resolution{0.05};  ///< Cell edge (m).
  Pose2D origin{};          ///< Pose of the lower-left corner of cell (0, 0) in the map frame.
  int width{0};             ///< Cells along x.
  int height{0};            ///< Cells along y.
  std::vector<int8_t> data; ///< width * height values, row y = 0 first.

  bool empty() const { return width <= 0 || height <= 0; }
  bool inside(int mx, int my) const { return mx >= 0 && my >= 0 && mx < width && my < height; }
  int8_t at(int mx, int my) const { return data[static_cast<std::size_t>(my) * width + mx]; }
  /// The cell holding map-frame point (`x`, `y`); the origin's yaw is honoured.
  void world_to_cell(double x, double y, int& mx, int& my) const;
  /// The centre of cell (`mx`, `my`) in the map frame.
  void cell_to_world(int mx, int my, double& x, double& y) const;
};

}  // namespace veer::localization
