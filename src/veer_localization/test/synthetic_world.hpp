// A synthetic map for the tests (a 12 m x 9 m room with boxes placed so that no two poses
// look alike) and a laser that ray-marches over it.
#pragma once

#include <cmath>
#include <limits>

#include "veer_localization/amcl.hpp"
#include "veer_localization/occupancy_map.hpp"

namespace veer::localization::test {

inline OccupancyMap room_map(double resolution = 0.05) {
  OccupancyMap m;
  m.resolution = resolution;
  m.origin = {-1.0, -1.0, 0.0};
  m.width = static_cast<int>(14.0 / resolution);
  m.height = static_cast<int>(11.0 / resolution);
  m.data.assign(static_cast<std::size_t>(m.width) * m.height, -1);
  auto fill = [&](double x0, double y0, double x1, double y1, int8_t v) {
    for (int my = 0; my < m.height; ++my) {
      for (int mx = 0; mx < m.width; ++mx) {
        double x, y;
        m.cell_to_world(mx, my, x, y);
        if (x >= x0 && x <= x1 && y >= y0 && y <= y1) m.data[my * m.width + mx] = v;
      }
    }
  };
  fill(-0.1, -0.1, 12.1, 9.1, 100);  // walls
  fill(0.0, 0.0, 12.0, 9.0, 0);      // floor
  fill(2.0, 2.0, 3.0, 2.6, 100);     // boxes
  fill(8.0, 1.0, 8.4, 4.0, 100);
  fill(5.0, 6.0, 7.5, 6.3, 100);
  fill(10.0, 7.0, 11.0, 8.0, 100);
  fill(1.0, 6.5, 1.4, 8.0, 100);
  fill(5.5, 3.0, 6.0, 3.5, 100);
  return m;
}

/// A 360-beam scan from base pose `p` (laser at the base), ray-marched to the first
/// occupied cell, up to `range_max`.
inline RangeScan scan_at(const OccupancyMap& m, const Pose2D& p, int beams = 360,
                         double range_max = 12.0) {
  RangeScan s;
  s.angle_min = -M_PI;
  s.angle_increment = 2.0 * M_PI / beams;
  s.range_min = 0.05;
  s.range_max = range_max;
  const double step = m.resolution * 0.25;
  for (int i = 0; i < beams; ++i) {
    const double a = p.theta + s.angle_min + i * s.angle_increment;
    double r = s.range_max;
    for (double d = 0.0; d < s.range_max; d += step) {
      int mx, my;
      m.world_to_cell(p.x + d * std::cos(a), p.y + d * std::sin(a), mx, my);
      if (!m.inside(mx, my) || m.at(mx, my) >= 65) {
        r = d;
        break;
      }
    }
    s.ranges.push_back(static_cast<float>(r));
  }
  return s;
}

}  // namespace veer::localization::test
