// Helpers of the costmap tests: hand-made scans and windows.
#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include "veer_core/grid_geometry.hpp"
#include "veer_costmap/laser_scan.hpp"

namespace veer::costmap::testing {

constexpr float kInf = std::numeric_limits<float>::infinity();

/// A scan of `ranges` from `angle_min` in steps of `increment`, limits [0.1, 30] m.
inline LaserScan make_scan(std::vector<float> ranges, double angle_min = 0.0,
                           double increment = 0.01) {
  LaserScan s;
  s.angle_min = angle_min;
  s.angle_increment = increment;
  s.angle_max = angle_min + increment * (ranges.empty() ? 0.0 : ranges.size() - 1.0);
  s.range_min = 0.1;
  s.range_max = 30.0;
  s.ranges = std::move(ranges);
  return s;
}

/// One beam along `angle`.
inline LaserScan beam(float range, double angle = 0.0) {
  LaserScan s = make_scan({range}, angle, 0.01);
  s.angle_max = angle;
  return s;
}

/// The sensor at (x, y, z) looking along `yaw`.
inline Eigen::Isometry3d sensor_at(double x, double y, double z = 0.1, double yaw = 0.0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

/// A square window of `size` metres centred on the origin at `resolution`.
inline core::GridGeometry window(double size = 4.0, double resolution = 0.05) {
  core::GridGeometry g;
  g.resolution = resolution;
  g.size_x = g.size_y = static_cast<int>(std::lround(size / resolution));
  g.origin = {-0.5 * size, -0.5 * size};
  return g;
}

}  // namespace veer::costmap::testing
