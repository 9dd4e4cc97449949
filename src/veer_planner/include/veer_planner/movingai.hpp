// MovingAI grid benchmarks (Sturtevant): .map files as costmaps for a point robot, and their
// .scen scenarios with the optimal octile lengths.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "veer_core/costmap_view.hpp"
#include "veer_core/grid_geometry.hpp"
#include "veer_planner/pose2d.hpp"

namespace veer::planner {

/// A MovingAI map as a costmap: 1 m cells, origin (0, 0), cell (x, y) holding map character
/// x of row y ('.', 'G' and 'S' free (0), anything else kLethalObstacle (254)), no
/// inflation. The rows are not flipped: MovingAI's y runs down the rows, the costmap's my
/// along them, so the costmap is the map's mirror image, which changes no length.
struct MovingAiMap {
  veer::core::GridGeometry geometry{};
  std::vector<uint8_t> costs{};
  /// A view of `costs` in frame "map"; valid while this map lives and is not changed.
  veer::core::CostmapView view() const {
    return veer::core::CostmapView(geometry, "map", costs.data());
  }
};

/// One query of a scenario.
struct MovingAiQuery {
  int bucket{0};
  int start_x{0};
  int start_y{0};
  int goal_x{0};
  int goal_y{0};
  /// The optimal 8-connected length (diagonal sqrt 2, no corner cutting), in cells.
  double optimal_length{0.0};
  /// The start (goal) as a pose at its cell's centre in MovingAiMap's costmap, heading 0.
  Pose2D start() const { return {start_x + 0.5, start_y + 0.5, 0.0}; }
  Pose2D goal() const { return {goal_x + 0.5, goal_y + 0.5, 0.0}; }
};

/// Reads a .map file. Throws std::runtime_error naming the file and what is wrong with it.
MovingAiMap load_movingai_map(const std::string& path);

/// Reads a .scen file ("version 1", then bucket, map, width, height, start x, start y, goal
/// x, goal y, optimal length per line). Throws std::runtime_error naming the file and line.
std::vector<MovingAiQuery> load_movingai_scenario(const std::string& path);

}  // namespace veer::planner
