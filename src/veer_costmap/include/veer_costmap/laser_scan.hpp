// A laser scan as sensor_msgs/LaserScan carries it, without DDS, and its consistency check.
#pragma once

#include <string>
#include <vector>

namespace veer::costmap {

/// Beam i lies at angle_min + i * angle_increment in the sensor frame; REP 117 readings: +inf
/// no return within range_max, -inf nearer than range_min, NaN a failed measurement.
struct LaserScan {
  double angle_min{0.0};
  double angle_max{0.0};
  double angle_increment{0.0};
  double range_min{0.0};
  double range_max{0.0};
  std::vector<float> ranges;
};

/// Why `scan` cannot be used, or "" when it can: the count of ranges must be the one the angle
/// fields give, (angle_max - angle_min) / angle_increment + 1 to within half a step, and the
/// range limits must be finite with 0 <= range_min < range_max.
std::string check_scan(const LaserScan& scan);

}  // namespace veer::costmap
