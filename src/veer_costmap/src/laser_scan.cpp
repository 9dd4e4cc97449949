#include "veer_costmap/laser_scan.hpp"

#include <cmath>
#include <sstream>

namespace veer::costmap {

std::string check_scan(const LaserScan& scan) {
  std::ostringstream why;
  if (!std::isfinite(scan.range_min) || !std::isfinite(scan.range_max) || scan.range_min < 0.0 ||
      scan.range_max <= scan.range_min) {
    why << "range limits [" << scan.range_min << ", " << scan.range_max
        << "] are not finite with 0 <= range_min < range_max";
    return why.str();
  }
  if (!std::isfinite(scan.angle_min) || !std::isfinite(scan.angle_max)) {
    return "angle_min or angle_max is not finite";
  }
  const std::size_t n = scan.ranges.size();
  if (n == 0) return "the scan has no ranges";
  if (n == 1 && scan.angle_max == scan.angle_min) return "";
  if (!std::isfinite(scan.angle_increment) || scan.angle_increment == 0.0) {
    why << "angle_increment " << scan.angle_increment << " is zero or not finite";
    return why.str();
  }
  const double steps = (scan.angle_max - scan.angle_min) / scan.angle_increment;
  if (!(std::abs(steps - static_cast<double>(n - 1)) < 0.5)) {
    why << "ranges has " << n << " values but angle_min " << scan.angle_min << ", angle_max "
        << scan.angle_max << " and angle_increment " << scan.angle_increment << " give "
        << std::llround(steps) + 1;
    return why.str();
  }
  return "";
}

}  // namespace veer::costmap
