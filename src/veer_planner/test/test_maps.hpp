// Hand-made costmaps for the tests, drawn as text.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "veer_core/cost_values.hpp"
#include "veer_core/costmap_view.hpp"
#include "veer_core/grid_geometry.hpp"

namespace veer::planner::testing {

/// A costmap that owns its costs.
struct TestMap {
  veer::core::GridGeometry geometry{};
  std::vector<uint8_t> costs{};
  std::optional<veer::core::InflationLaw> inflation{};

  veer::core::CostmapView view() const {
    return veer::core::CostmapView(geometry, "map", costs.data(), inflation);
  }
  uint8_t& at(int mx, int my) { return costs[geometry.index(mx, my)]; }
  /// The centre of cell (mx, my).
  Eigen::Vector2d centre(int mx, int my) const { return geometry.map_to_world(mx, my); }
};

/// A map from `rows`, the top row first (highest y): '#' lethal, '?' unknown, anything else
/// free. Cells of `resolution` metres, origin (0, 0).
inline TestMap from_text(const std::vector<std::string>& rows, double resolution = 1.0) {
  TestMap m;
  m.geometry.size_y = static_cast<int>(rows.size());
  m.geometry.size_x = static_cast<int>(rows.front().size());
  m.geometry.resolution = resolution;
  m.geometry.origin = Eigen::Vector2d::Zero();
  m.costs.assign(m.geometry.cell_count(), veer::core::kFreeSpace);
  for (int r = 0; r < m.geometry.size_y; ++r) {
    const int my = m.geometry.size_y - 1 - r;
    for (int mx = 0; mx < m.geometry.size_x; ++mx) {
      const char c = rows[r][mx];
      if (c == '#') m.at(mx, my) = veer::core::kLethalObstacle;
      if (c == '?') m.at(mx, my) = veer::core::kNoInformation;
    }
  }
  return m;
}

/// Inflates `m` by `law` with exact distances between cell centres (brute force: small maps).
inline void inflate(TestMap& m, const veer::core::InflationLaw& law) {
  std::vector<Eigen::Vector2d> lethal;
  for (int my = 0; my < m.geometry.size_y; ++my) {
    for (int mx = 0; mx < m.geometry.size_x; ++mx) {
      if (m.at(mx, my) == veer::core::kLethalObstacle) lethal.push_back(m.centre(mx, my));
    }
  }
  for (int my = 0; my < m.geometry.size_y; ++my) {
    for (int mx = 0; mx < m.geometry.size_x; ++mx) {
      if (m.at(mx, my) == veer::core::kLethalObstacle) continue;
      double d = std::numeric_limits<double>::infinity();
      for (const auto& p : lethal) d = std::min(d, (p - m.centre(mx, my)).norm());
      m.at(mx, my) = std::max(m.at(mx, my), law.cost(d));
    }
  }
  m.inflation = law;
}

/// The distance from `p` to the nearest lethal cell's centre.
inline double clearance(const TestMap& m, double x, double y) {
  double d = std::numeric_limits<double>::infinity();
  for (int my = 0; my < m.geometry.size_y; ++my) {
    for (int mx = 0; mx < m.geometry.size_x; ++mx) {
      if (m.costs[m.geometry.index(mx, my)] != veer::core::kLethalObstacle) continue;
      d = std::min(d, (m.centre(mx, my) - Eigen::Vector2d(x, y)).norm());
    }
  }
  return d;
}

}  // namespace veer::planner::testing
