// A map as nav_msgs/OccupancyGrid carries it, without DDS, and its consistency check.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace veer::costmap {

/// Values row by row from the cell at `origin`: -1 unknown, 0 free to 100 occupied. The
/// origin's orientation is ignored, as costmap_2d's static layer ignores it.
struct OccupancyMap {
  uint32_t width{0};
  uint32_t height{0};
  double resolution{0.0};  ///< Metres a cell.
  Eigen::Vector2d origin{0.0, 0.0};
  std::vector<int8_t> data;
};

/// Why `map` cannot be used, or "" when it can: a positive finite resolution, a finite origin,
/// at least one cell, and exactly width x height values.
std::string check_map(const OccupancyMap& map);

}  // namespace veer::costmap
