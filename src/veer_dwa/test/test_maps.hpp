// Hand-made local costmaps for the controller's tests.
#pragma once

#include <cstdint>
#include <vector>

#include "veer_core/costmap_view.hpp"

namespace veer::dwa::testing {

/// A costmap of nx x ny cells of `res` metres with its origin at (ox, oy), all free.
struct TestMap {
  TestMap(int nx, int ny, double res, double ox, double oy) : costs(static_cast<size_t>(nx) * ny, 0) {
    geometry.size_x = nx;
    geometry.size_y = ny;
    geometry.resolution = res;
    geometry.origin = {ox, oy};
  }
  /// Marks every cell whose centre lies in the box as lethal.
  void box(double x0, double y0, double x1, double y1) {
    for (int my = 0; my < geometry.size_y; ++my) {
      for (int mx = 0; mx < geometry.size_x; ++mx) {
        const Eigen::Vector2d c = geometry.map_to_world(mx, my);
        if (c.x() >= x0 && c.x() <= x1 && c.y() >= y0 && c.y() <= y1) {
          costs[geometry.index(mx, my)] = core::kLethalObstacle;
        }
      }
    }
  }
  core::CostmapView view() const { return core::CostmapView(geometry, "odom", costs.data()); }

  core::GridGeometry geometry;
  std::vector<uint8_t> costs;
};

}  // namespace veer::dwa::testing
