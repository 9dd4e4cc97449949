#include "veer_costmap/costmap_config.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace veer::costmap {
namespace {

void require(bool ok, const std::string& field, const std::string& reason, double value) {
  if (!ok) {
    std::ostringstream s;
    s << field << ": " << reason << ", got " << value;
    throw std::invalid_argument(s.str());
  }
}

bool finite(double v) { return std::isfinite(v); }

}  // namespace

void ObstacleLayerConfig::validate() const {
  require(hit_probability > 0.5 && hit_probability <= 1.0, "obstacle_layer.hit_probability",
          "must lie in (0.5, 1]", hit_probability);
  require(miss_probability >= 0.0 && miss_probability < 0.5, "obstacle_layer.miss_probability",
          "must lie in [0, 0.5)", miss_probability);
  require(clamping_min > 0.0 && clamping_min < occupancy_threshold, "obstacle_layer.clamping_min",
          "must lie in (0, occupancy_threshold)", clamping_min);
  require(clamping_max > occupancy_threshold && clamping_max < 1.0, "obstacle_layer.clamping_max",
          "must lie in (occupancy_threshold, 1)", clamping_max);
  require(occupancy_threshold > 0.0 && occupancy_threshold < 1.0, "obstacle_layer.occupancy_threshold",
          "must lie in (0, 1)", occupancy_threshold);
  require(finite(obstacle_max_range) && obstacle_max_range >= 0.0, "obstacle_layer.obstacle_max_range",
          "must be finite and not negative", obstacle_max_range);
  require(finite(raytrace_max_range) && raytrace_max_range >= 0.0, "obstacle_layer.raytrace_max_range",
          "must be finite and not negative", raytrace_max_range);
  require(finite(min_obstacle_height), "obstacle_layer.min_obstacle_height", "must be finite",
          min_obstacle_height);
  require(finite(max_obstacle_height) && max_obstacle_height > min_obstacle_height,
          "obstacle_layer.max_obstacle_height", "must be finite and above min_obstacle_height",
          max_obstacle_height);
}

void StaticLayerConfig::validate() const {
  require(lethal_threshold >= 1 && lethal_threshold <= 100, "static_layer.lethal_threshold",
          "must lie in [1, 100]", lethal_threshold);
}

void InflationConfig::validate() const {
  require(finite(inflation_radius) && inflation_radius >= 0.0, "inflation_layer.inflation_radius",
          "must be finite and not negative", inflation_radius);
  require(finite(cost_scaling_factor) && cost_scaling_factor >= 0.0,
          "inflation_layer.cost_scaling_factor", "must be finite and not negative",
          cost_scaling_factor);
}

void CostmapConfig::validate() const {
  require(finite(resolution) && resolution > 0.0, "resolution", "must be finite and positive",
          resolution);
  require(finite(width) && width >= resolution, "width", "must be at least one cell", width);
  require(finite(height) && height >= resolution, "height", "must be at least one cell", height);
  require(width / resolution <= 20000, "width", "must be at most 20000 cells", width / resolution);
  require(height / resolution <= 20000, "height", "must be at most 20000 cells",
          height / resolution);
  require(finite(origin_x), "origin_x", "must be finite", origin_x);
  require(finite(origin_y), "origin_y", "must be finite", origin_y);
  if (global_frame.empty()) throw std::invalid_argument("global_frame: must not be empty");
  obstacle.validate();
  static_layer.validate();
  inflation.validate();
}

}  // namespace veer::costmap
