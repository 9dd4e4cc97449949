#include "veer_costmap/occupancy_map.hpp"

#include <cmath>
#include <sstream>

namespace veer::costmap {

namespace {
constexpr double kMinMapResolution = 1e-3;
}  // namespace

std::string check_map(const OccupancyMap& map) {
  std::ostringstream why;
  if (!std::isfinite(map.resolution) || map.resolution <= 0.0) {
    why << "resolution " << map.resolution << " is not positive";
    return why.str();
  }
  // Cells far below a millimetre make the inflation kernel (radius / resolution cells
  // squared) impossibly large: a 2 x 2 map at 1e-6 m asked for 3e11 bytes (found by fuzzing).
  if (map.resolution < kMinMapResolution) {
    why << "resolution " << map.resolution << " m is below " << kMinMapResolution << " m";
    return why.str();
  }
  if (!std::isfinite(map.origin.x()) || !std::isfinite(map.origin.y())) {
    return "the origin is not finite";
  }
  if (map.width == 0 || map.height == 0) {
    why << "the map is empty (" << map.width << " x " << map.height << " cells)";
    return why.str();
  }
  const uint64_t cells = static_cast<uint64_t>(map.width) * map.height;
  if (map.data.size() != cells) {
    why << "data has " << map.data.size() << " values but width x height is " << map.width
        << " x " << map.height << " = " << cells;
    return why.str();
  }
  return "";
}

}  // namespace veer::costmap
