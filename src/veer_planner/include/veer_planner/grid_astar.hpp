// A* on the costmap's 8-connected grid: the planner "astar", the first stage of "hybrid",
// and the baseline of the benchmark.
#pragma once

#include <Eigen/Core>
#include <chrono>
#include <cstddef>
#include <vector>

#include "veer_planner/costmap_space.hpp"

namespace veer::planner {

/// A cell of the grid.
struct Cell {
  int x{0};
  int y{0};
  bool operator==(const Cell& o) const { return x == o.x && y == o.y; }
};

/// What GridAStar::search found.
struct GridPath {
  bool found{false};
  /// True when the search stopped at the deadline (so `found` is false).
  bool timed_out{false};
  /// From the start cell to the goal cell, each the 8-neighbour of the one before.
  std::vector<Cell> cells{};
  /// The path's cost: metres weighted by CostmapSpace::cell_cost_factor (its length when
  /// costs do not matter).
  double cost{0.0};
  std::size_t expansions{0};
};

/// A* between cell centres over CostmapSpace::cell_passable cells. A step to one of the 8
/// neighbours costs its length times the mean cost factor of its two cells; a diagonal step
/// needs both cells beside it passable (no corner cutting), so with zero costs the path has
/// the optimal octile length of the MovingAI benchmarks. The heuristic is the octile distance
/// (admissible, as a cost factor is at least 1); ties go to the deeper node. For a footprint
/// wider than a point each step must also be CostmapSpace::motion_valid.
class GridAStar {
 public:
  /// `space` must outlive the search.
  explicit GridAStar(const CostmapSpace& space) : space_(space) {}

  /// The cheapest path from `start` to `goal`, both passable cells; searches until the path
  /// is found, the open list is empty (no path: found and timed_out both false) or
  /// `deadline` passes.
  GridPath search(Cell start, Cell goal, std::chrono::steady_clock::time_point deadline) const;

 private:
  const CostmapSpace& space_;
};

}  // namespace veer::planner
