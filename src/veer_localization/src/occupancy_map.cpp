#include "veer_localization/occupancy_map.hpp"

#include <cmath>

namespace veer::localization {

void OccupancyMap::world_to_cell(double x, double y, int& mx, int& my) const {
  const double c = std::cos(origin.theta), s = std::sin(origin.theta);
  const double dx = x - origin.x, dy = y - origin.y;
  mx = static_cast<int>(std::floor((c * dx + s * dy) / resolution));
  my = static_cast<int>(std::floor((-s * dx + c * dy) / resolution));
}

void OccupancyMap::cell_to_world(int mx, int my, double& x, double& y) const {
  const double c = std::cos(origin.theta), s = std::sin(origin.theta);
  const double lx = (mx + 0.5) * resolution, ly = (my + 0.5) * resolution;
  x = origin.x + c * lx - s * ly;
  y = origin.y + s * lx + c * ly;
}

}  // namespace veer::localization
