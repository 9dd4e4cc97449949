#include "veer_costmap/static_layer.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "veer_core/cost_values.hpp"

namespace veer::costmap {

void StaticLayer::set_map(OccupancyMap map) {
  const std::string why = check_map(map);
  if (!why.empty()) throw std::invalid_argument(why);
  geometry_.size_x = static_cast<int>(map.width);
  geometry_.size_y = static_cast<int>(map.height);
  geometry_.resolution = map.resolution;
  geometry_.origin = map.origin;
  costs_.resize(map.data.size());
  std::transform(map.data.begin(), map.data.end(), costs_.begin(),
                 [this](int8_t v) { return cost_of(v); });
  has_map_ = true;
}

uint8_t StaticLayer::cost_of(int8_t value) const {
  if (value < 0) return config_.track_unknown_space ? core::kNoInformation : core::kFreeSpace;
  if (value >= config_.lethal_threshold) return core::kLethalObstacle;
  return core::kFreeSpace;
}

uint8_t StaticLayer::outside_cost() const {
  return config_.track_unknown_space ? core::kNoInformation : core::kFreeSpace;
}

void StaticLayer::fill(const core::GridGeometry& window, std::vector<uint8_t>& out) const {
  out.assign(window.cell_count(), outside_cost());
  if (!has_map_) return;
  if (window == geometry_) {
    out = costs_;
    return;
  }
  for (int my = 0; my < window.size_y; ++my) {
    for (int mx = 0; mx < window.size_x; ++mx) {
      const Eigen::Vector2d p = window.map_to_world(mx, my);
      int sx, sy;
      if (geometry_.world_to_map(p.x(), p.y(), sx, sy)) {
        out[window.index(mx, my)] = costs_[geometry_.index(sx, sy)];
      }
    }
  }
}

}  // namespace veer::costmap
