// Where a 2D grid lies in its frame: size in cells, resolution and origin, with the
// conversions between world coordinates and cells.
#pragma once

#include <cmath>
#include <cstddef>

#include <Eigen/Core>

namespace veer::core {

/// A grid of `size_x` by `size_y` square cells of `resolution` metres. `origin` is the world
/// position of the outer corner of cell (0, 0), as nav_msgs/MapMetaData's origin; cell (mx, my)
/// covers [origin.x + mx * resolution, origin.x + (mx + 1) * resolution) along x, likewise y.
/// Cells are stored row by row: index = my * size_x + mx.
struct GridGeometry {
  int size_x{0};
  int size_y{0};
  double resolution{0.05};
  Eigen::Vector2d origin{0.0, 0.0};

  std::size_t cell_count() const {
    return static_cast<std::size_t>(size_x) * static_cast<std::size_t>(size_y);
  }
  bool contains(int mx, int my) const { return mx >= 0 && my >= 0 && mx < size_x && my < size_y; }
  /// The index of cell (mx, my); the cell must be in the grid.
  std::size_t index(int mx, int my) const {
    return static_cast<std::size_t>(my) * static_cast<std::size_t>(size_x) +
           static_cast<std::size_t>(mx);
  }

  /// The cell holding world point (wx, wy); false (leaving mx, my unset) when the point is off
  /// the grid or not finite.
  bool world_to_map(double wx, double wy, int& mx, int& my) const {
    const double gx = (wx - origin.x()) / resolution;
    const double gy = (wy - origin.y()) / resolution;
    if (!(gx >= 0.0 && gy >= 0.0 && gx < size_x && gy < size_y)) return false;
    mx = static_cast<int>(gx);
    my = static_cast<int>(gy);
    return true;
  }

  /// The world position of the centre of cell (mx, my); any cell, in the grid or not.
  Eigen::Vector2d map_to_world(int mx, int my) const {
    return {origin.x() + (mx + 0.5) * resolution, origin.y() + (my + 0.5) * resolution};
  }

  double size_x_metres() const { return size_x * resolution; }
  double size_y_metres() const { return size_y * resolution; }

  bool operator==(const GridGeometry& o) const {
    return size_x == o.size_x && size_y == o.size_y && resolution == o.resolution &&
           origin == o.origin;
  }
  bool operator!=(const GridGeometry& o) const { return !(*this == o); }
};

}  // namespace veer::core
