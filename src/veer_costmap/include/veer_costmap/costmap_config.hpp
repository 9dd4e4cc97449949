// The configuration of a layered costmap: plain structs with defaults, one line a field. The
// component declares one parameter per field from these defaults.
#pragma once

#include <string>

#include "veer_core/footprint.hpp"

namespace veer::costmap {

/// The obstacle layer: laser scans ray-cast into an OctoMap octree and projected to 2D.
struct ObstacleLayerConfig {
  bool enabled{true};                ///< Insert scans at all.
  double hit_probability{0.7};       ///< Occupancy probability a beam's end point adds.
  double miss_probability{0.4};      ///< Occupancy probability a beam passing through adds.
  double clamping_min{0.1192};       ///< Lowest occupancy probability a cell keeps.
  double clamping_max{0.971};        ///< Highest occupancy probability a cell keeps.
  double occupancy_threshold{0.5};   ///< A cell above this probability is occupied.
  double obstacle_max_range{2.5};    ///< Metres; end points farther away are not marked.
  double raytrace_max_range{3.0};    ///< Metres; beams clear free space up to here (+inf too).
  double min_obstacle_height{0.0};   ///< Metres; lowest octree cells projected to 2D.
  double max_obstacle_height{2.0};   ///< Metres; highest octree cells projected to 2D.

  /// Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

/// The static layer: the costs of a nav_msgs/OccupancyGrid map.
struct StaticLayerConfig {
  bool enabled{true};              ///< Use /map.
  bool track_unknown_space{true};  ///< Unknown map cells (-1) stay unknown, else free.
  int lethal_threshold{100};       ///< Map values from here up (0..100) are lethal.

  void validate() const;
};

/// The inflation layer: costmap_2d's decaying costs around lethal cells.
struct InflationConfig {
  bool enabled{true};
  double inflation_radius{0.55};     ///< Metres from an obstacle that costs reach.
  double cost_scaling_factor{10.0};  ///< 1/metres; exponential decay rate of the cost.

  void validate() const;
};

struct CostmapConfig {
  bool rolling_window{false};  ///< A window centred on the robot (local) or the map (global).
  double width{5.0};           ///< Metres along x (global: used until a static map arrives).
  double height{5.0};          ///< Metres along y.
  double resolution{0.05};     ///< Metres a cell (global: the static map's wins).
  double origin_x{0.0};        ///< Global without a static map: the grid's lower-left corner.
  double origin_y{0.0};
  std::string global_frame{"map"};  ///< The frame of the grid.
  core::Footprint footprint{core::Footprint::circle(0.3)};
  ObstacleLayerConfig obstacle{};
  StaticLayerConfig static_layer{};
  InflationConfig inflation{};

  /// Throws std::invalid_argument naming the first field out of range as the component's
  /// parameter is named ("obstacle_layer.hit_probability").
  void validate() const;
};

}  // namespace veer::costmap
