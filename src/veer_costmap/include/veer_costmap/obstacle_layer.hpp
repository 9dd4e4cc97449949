// The obstacle layer: laser scans ray-cast into an OctoMap octree at the sensor's height, and
// the octree's cells within a height band projected onto a 2D window, kept up to date from the
// cells each scan changes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Geometry>
#include <octomap/OcTree.h>

#include "veer_core/grid_geometry.hpp"
#include "veer_costmap/costmap_config.hpp"
#include "veer_costmap/laser_scan.hpp"

namespace veer::costmap {

/// What one scan did.
struct ScanInsertStats {
  int beams_used{0};           ///< Beams that marked or cleared (NaN, -inf, out of limits not).
  int cells_updated{0};        ///< Octree leaves updated (each once a scan).
  int columns_changed{0};      ///< 2D cells whose projected state changed.
};

/// How it works, per scan: each beam is walked through the window's cells in 2D at the
/// sensor's height (one octree z key), collecting each cell once with "hit" taking precedence
/// over "miss" (the octree keys are computed once per scan, as OctoMap's KeySets do, but with a
/// dense stamp grid instead of hashing); each collected leaf gets one log-odds update without
/// touching inner nodes (OctoMap's lazy evaluation), through a cache of leaf pointers; then the
/// inner nodes above the changed leaves, and only those, are updated once, level by level.
/// A 2D mirror of each projected z slice tells which columns changed state.
///
/// The octree's x and y are the global frame's shifted by the window origin at construction
/// (its "anchor"), so octree cells line up with the window's cells whatever the origin; z is
/// the global frame's. Only cells in the window are inserted; what leaves a rolling window is
/// forgotten, as costmap_2d's rolling window forgets it (its leaves are dropped from the
/// octree when they outnumber the window's, by rebuilding the tree from the window's leaves).
class ObstacleLayer {
 public:
  /// The projected state of a 2D cell: the highest of its octree cells within the height band.
  enum class Column : uint8_t { Unknown = 0, Free = 1, Occupied = 2 };

  /// `config` must be valid (ObstacleLayerConfig::validate).
  ObstacleLayer(const ObstacleLayerConfig& config, const core::GridGeometry& window);
  ~ObstacleLayer();
  ObstacleLayer(const ObstacleLayer&) = delete;
  ObstacleLayer& operator=(const ObstacleLayer&) = delete;

  const core::GridGeometry& geometry() const { return window_; }
  Column column(int mx, int my) const { return static_cast<Column>(columns_[window_.index(mx, my)]); }
  Column column(std::size_t index) const { return static_cast<Column>(columns_[index]); }

  /// Inserts `scan` taken from `global_from_sensor` (the sensor's pose in the grid's frame;
  /// its beams are projected onto the horizontal plane at the sensor's height) and appends the
  /// index of every 2D cell whose Column changed to `changed`. Finite readings in
  /// [range_min, range_max] clear free space up to min(reading, raytrace_max_range) and mark
  /// their end point when within obstacle_max_range; +inf clears up to raytrace_max_range;
  /// NaN, -inf and finite readings outside the limits are ignored. Throws
  /// std::invalid_argument with the reason, changing nothing, when check_scan fails or the
  /// sensor is out of the octree's reach.
  ScanInsertStats insert_scan(const LaserScan& scan, const Eigen::Isometry3d& global_from_sensor,
                              std::vector<std::size_t>& changed);

  /// Moves the window by (dx, dy) cells; cells that leave it are forgotten (octree and 2D),
  /// cells that enter it are unknown, the others keep their state.
  void move_origin(int dx, int dy);

  /// Forgets everything: every cell unknown.
  void clear();

  /// Forgets every cell but those whose centre lies within `radius` of `centre` (the grid's
  /// frame), which keep their octree leaves and state: what a laser cannot see again from
  /// where it is (its blind zone) need not be forgotten with the rest. Throws
  /// std::invalid_argument naming the argument when `centre` is not finite or `radius` is
  /// negative or not finite.
  void clear_except_within(const Eigen::Vector2d& centre, double radius);

  const octomap::OcTree& octree() const { return *tree_; }

 private:
  struct Slice;

  Slice& slice_for(uint16_t z_key);
  octomap::OcTreeKey key_of(std::size_t index, uint16_t z_key) const;
  const std::vector<Eigen::Vector2d>& beam_directions(const LaserScan& scan);
  void update_inner_nodes(uint16_t z_key);
  void recompute_column(std::size_t index);
  void reset_anchor();
  std::unique_ptr<octomap::OcTree> make_tree() const;
  /// Rebuilds the octree from the window's leaves, dropping those the window left behind.
  void compact();
  /// Rebuilds the octree from the window's leaves of the cells `keep` (by index) keeps;
  /// the others' leaves are dropped and their slices' state is unknown (their columns are
  /// for the caller to recompute).
  void rebuild(const std::function<bool(std::size_t)>& keep);

  ObstacleLayerConfig config_;
  core::GridGeometry window_;
  std::unique_ptr<octomap::OcTree> tree_;
  // Octree key of window cell (0, 0) along x and y.
  int key_x0_{0};
  int key_y0_{0};
  std::vector<std::unique_ptr<Slice>> slices_;  // Every z key ever inserted.
  std::vector<uint8_t> columns_;                // Column of each window cell.
  // Per-scan scratch: a stamp a cell (this scan's generation when collected), the scan's
  // verdict for the cell (hit or miss), the collected cells, and the inner-node dedup stamps.
  std::vector<uint32_t> stamp_;
  uint32_t generation_{0};
  std::vector<uint8_t> verdict_;
  std::vector<std::size_t> touched_;
  std::vector<std::size_t> slice_changed_;
  std::vector<uint32_t> inner_stamp_;
  uint32_t inner_generation_{0};
  std::vector<octomap::OcTreeKey> level_keys_;
  std::vector<octomap::OcTreeKey> next_keys_;
  // Beam directions of the last scan layout.
  std::vector<Eigen::Vector2d> directions_;
  double directions_min_{0.0};
  double directions_increment_{0.0};
};

}  // namespace veer::costmap
