// Costs to nav_msgs/OccupancyGrid values, as Nav2's costmap publisher scales them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace veer::costmap {

/// 0 (free) -> 0, 1..252 -> 1..97 linearly, 253 (inscribed) -> 99, 254 (lethal) -> 100,
/// 255 (unknown) -> -1.
int8_t to_occupancy_value(uint8_t cost);

/// Translates `count` costs into `out` (resized to `count`).
void to_occupancy_values(const uint8_t* costs, std::size_t count, std::vector<int8_t>& out);

}  // namespace veer::costmap
