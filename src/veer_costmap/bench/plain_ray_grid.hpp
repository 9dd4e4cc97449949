// The benchmark's baseline: the obstacle layer's job done on a plain 2D grid of log-odds, no
// octree. Same beam rules, same per-scan collection of cells, same hit/miss/clamping, so the
// difference in time is the octree's cost.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "veer_core/grid_geometry.hpp"
#include "veer_costmap/costmap_config.hpp"
#include "veer_costmap/laser_scan.hpp"
#include "veer_costmap/obstacle_layer.hpp"

namespace veer::costmap::bench {

class PlainRayGrid {
 public:
  PlainRayGrid(const ObstacleLayerConfig& config, const core::GridGeometry& window);

  /// As ObstacleLayer::insert_scan (no checks): appends the cells whose state changed.
  void insert_scan(const LaserScan& scan, const Eigen::Isometry3d& global_from_sensor,
                   std::vector<std::size_t>& changed);
  ObstacleLayer::Column column(std::size_t index) const {
    return static_cast<ObstacleLayer::Column>(state_[index]);
  }

 private:
  ObstacleLayerConfig config_;
  core::GridGeometry window_;
  float hit_, miss_, min_, max_, threshold_;
  std::vector<float> log_odds_;
  std::vector<uint8_t> known_;
  std::vector<uint8_t> state_;
  std::vector<uint32_t> stamp_;
  std::vector<uint8_t> verdict_;
  std::vector<std::size_t> touched_;
  uint32_t generation_{0};
  std::vector<Eigen::Vector2d> directions_;
};

}  // namespace veer::costmap::bench
