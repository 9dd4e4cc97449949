// The layered costmap: a static layer and an obstacle layer combined into a base grid, and
// the inflation layer over it, updated in two passes over the region that changed, as
// costmap_2d's LayeredCostmap (updateBounds, then updateCosts). Global over the map, or a
// rolling window centred on the robot.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "veer_core/costmap_view.hpp"
#include "veer_core/grid_geometry.hpp"
#include "veer_costmap/cell_box.hpp"
#include "veer_costmap/costmap_config.hpp"
#include "veer_costmap/costmap_snapshot.hpp"
#include "veer_costmap/inflation_layer.hpp"
#include "veer_costmap/laser_scan.hpp"
#include "veer_costmap/obstacle_layer.hpp"
#include "veer_costmap/occupancy_map.hpp"
#include "veer_costmap/static_layer.hpp"

namespace veer::costmap {

/// Not thread-safe: one thread (the component's executor) calls it; others read snapshots.
/// Changes (scans, maps, moves, clearing) are recorded as they come and applied by update().
class LayeredCostmap {
 public:
  /// Throws std::invalid_argument naming the field when `config` is invalid.
  explicit LayeredCostmap(CostmapConfig config);
  LayeredCostmap(const LayeredCostmap&) = delete;
  LayeredCostmap& operator=(const LayeredCostmap&) = delete;

  const CostmapConfig& config() const { return config_; }
  const core::GridGeometry& geometry() const { return geometry_; }
  /// The law the costs follow (the footprint's inscribed radius and the inflation settings),
  /// or none when inflation is disabled.
  std::optional<core::InflationLaw> inflation_law() const;

  /// Takes a static map (ignored when the static layer is disabled). The global costmap takes
  /// the map's size, resolution and origin, forgetting its obstacles if they change; a
  /// rolling window samples the map under its cells. Throws std::invalid_argument with the
  /// reason, keeping the last good map, when check_map fails.
  void set_static_map(OccupancyMap map);

  /// Rolling window: centres the window on (x, y) in the global frame, to the nearest cell;
  /// marks that stay in view are kept. Returns whether the window moved. Global: no-op.
  bool update_origin(double x, double y);

  /// Inserts a scan into the obstacle layer (see ObstacleLayer::insert_scan; ignored when
  /// the layer is disabled). Throws std::invalid_argument with the reason, changing nothing,
  /// for a scan that cannot be used.
  ScanInsertStats insert_scan(const LaserScan& scan, const Eigen::Isometry3d& global_from_sensor);

  /// Forgets every obstacle (the octree and its projection); the static map stays.
  void clear_obstacles();
  /// Forgets every obstacle but the cells whose centre lies within `radius` of `centre`
  /// (ObstacleLayer::clear_except_within); the static map stays. Throws as it does.
  void clear_obstacles_except_within(const Eigen::Vector2d& centre, double radius);

  /// Applies what changed since the last call: the base grid where layers changed, then the
  /// inflation around it. Returns whether any cell was recomputed.
  bool update();

  /// The costs (row by row), valid until the next non-const call.
  const std::vector<uint8_t>& costs() const { return master_; }
  /// A view of costs(), valid until the next non-const call.
  core::CostmapView view() const;
  /// A copy of the current costs that never changes.
  std::shared_ptr<const CostmapSnapshot> snapshot() const;
  /// The count of update() calls that recomputed something.
  uint64_t version() const { return version_; }

  const ObstacleLayer& obstacle_layer() const { return *obstacle_; }
  const StaticLayer& static_layer() const { return static_; }
  const InflationLayer& inflation_layer() const { return inflation_; }

 private:
  void resize(const core::GridGeometry& geometry);
  /// The static layer under every cell: free when the layer is disabled.
  void fill_static();
  uint8_t base_cost(std::size_t index) const;
  void inflate(const CellBox& changed);

  CostmapConfig config_;
  core::GridGeometry geometry_;
  StaticLayer static_;
  InflationLayer inflation_;
  std::unique_ptr<ObstacleLayer> obstacle_;
  std::vector<uint8_t> static_costs_;  // The static layer under each cell.
  std::vector<uint8_t> base_;          // Static and obstacles combined.
  std::vector<uint8_t> master_;        // Base inflated.
  std::vector<std::size_t> changed_columns_;
  CellBox dirty_{};
  bool all_dirty_{true};
  // Rolling window: the origin in cells from the first origin.
  Eigen::Vector2d anchor_{0.0, 0.0};
  int origin_cells_x_{0};
  int origin_cells_y_{0};
  uint64_t version_{0};
};

}  // namespace veer::costmap
