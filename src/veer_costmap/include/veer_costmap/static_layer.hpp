// The static layer: the costs of a nav_msgs/OccupancyGrid map, as costmap_2d's StaticLayer
// reads them.
#pragma once

#include <cstdint>
#include <vector>

#include "veer_core/grid_geometry.hpp"
#include "veer_costmap/costmap_config.hpp"
#include "veer_costmap/occupancy_map.hpp"

namespace veer::costmap {

class StaticLayer {
 public:
  /// `config` must be valid (StaticLayerConfig::validate).
  explicit StaticLayer(const StaticLayerConfig& config) : config_(config) {}

  /// Takes `map`. Throws std::invalid_argument with check_map's reason, keeping the previous
  /// map, when the map cannot be used.
  void set_map(OccupancyMap map);
  bool has_map() const { return has_map_; }
  /// The map's grid (meaningful once has_map()).
  const core::GridGeometry& map_geometry() const { return geometry_; }

  /// The cost of one map value: values from lethal_threshold up are lethal, negative values
  /// unknown (or free when unknown space is not tracked), the rest free.
  uint8_t cost_of(int8_t value) const;
  /// The cost of what lies outside the map, or everywhere before there is one.
  uint8_t outside_cost() const;

  /// The static costs of every cell of `window` (resized to its cell count): the map cell under
  /// each cell's centre, outside_cost() off the map.
  void fill(const core::GridGeometry& window, std::vector<uint8_t>& out) const;

 private:
  StaticLayerConfig config_;
  bool has_map_{false};
  core::GridGeometry geometry_{};
  std::vector<uint8_t> costs_;  // cost_of each map value.
};

}  // namespace veer::costmap
