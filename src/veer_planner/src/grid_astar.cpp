#include "veer_planner/grid_astar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "veer_core/cost_values.hpp"

namespace veer::planner {
namespace {

struct OpenEntry {
  double f;
  double g;
  int32_t index;
};

// A max-heap comparator that puts the lowest f (then the highest g) on top.
struct WorseEntry {
  bool operator()(const OpenEntry& a, const OpenEntry& b) const {
    if (a.f != b.f) return a.f > b.f;
    return a.g < b.g;
  }
};

constexpr double kSqrt2 = 1.4142135623730951;

}  // namespace

GridPath GridAStar::search(Cell start, Cell goal,
                           std::chrono::steady_clock::time_point deadline) const {
  GridPath result;
  const veer::core::CostmapView& view = space_.view();
  if (!space_.cell_passable(start.x, start.y) || !space_.cell_passable(goal.x, goal.y)) {
    return result;
  }
  const int nx = view.size_x(), ny = view.size_y();
  const std::size_t n = view.geometry().cell_count();
  const double res = space_.resolution();
  const bool soft = space_.has_soft_costs();
  // Beyond a point, passable cell centres do not make a valid step: check each step as the
  // continuous planners do (for a polygon, heading along the step).
  const bool check_steps = !space_.point_robot();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> g(n, kInf);
  std::vector<int32_t> parent(n, -1);
  std::vector<uint8_t> closed(n, 0);
  // For a point robot passability is the cell's own cost: read it directly.
  const uint8_t* costs = view.data();
  const bool direct = space_.point_robot();
  const bool unknown_ok = space_.allow_unknown();
  auto passable_cell = [&](int x, int y) {
    if (!direct) return space_.cell_passable(x, y);
    const uint8_t c = costs[static_cast<std::size_t>(y) * nx + x];
    return c != veer::core::kLethalObstacle && (unknown_ok || c != veer::core::kNoInformation);
  };
  std::vector<OpenEntry> open;
  open.reserve(1024);

  auto heuristic = [&](int x, int y) {
    const int dx = std::abs(x - goal.x), dy = std::abs(y - goal.y);
    return res * ((std::max(dx, dy) - std::min(dx, dy)) + kSqrt2 * std::min(dx, dy));
  };
  auto index_of = [nx](int x, int y) { return static_cast<int32_t>(y) * nx + x; };
  const int32_t start_index = index_of(start.x, start.y);
  const int32_t goal_index = index_of(goal.x, goal.y);
  g[start_index] = 0.0;
  open.push_back({heuristic(start.x, start.y), 0.0, start_index});

  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  const WorseEntry worse;
  bool reached = false;
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), worse);
    const OpenEntry top = open.back();
    open.pop_back();
    if (closed[top.index]) continue;
    closed[top.index] = 1;
    ++result.expansions;
    if (top.index == goal_index) {
      reached = true;
      break;
    }
    if ((result.expansions & 0xfff) == 0 && std::chrono::steady_clock::now() > deadline) {
      result.timed_out = true;
      return result;
    }
    const int x = top.index % nx, y = top.index / nx;
    const double factor_here = soft ? space_.cell_cost_factor(x, y) : 1.0;
    bool passable[4];
    for (int k = 0; k < 4; ++k) {
      const int ax = x + kDx[k], ay = y + kDy[k];
      passable[k] = ax >= 0 && ay >= 0 && ax < nx && ay < ny && passable_cell(ax, ay);
    }
    for (int k = 0; k < 8; ++k) {
      const int ax = x + kDx[k], ay = y + kDy[k];
      if (k < 4) {
        if (!passable[k]) continue;
      } else {
        // Both orthogonal cells beside a diagonal step must be passable.
        const bool side_x = passable[kDx[k] > 0 ? 0 : 1];
        const bool side_y = passable[kDy[k] > 0 ? 2 : 3];
        if (!side_x || !side_y || !passable_cell(ax, ay)) continue;
      }
      const int32_t next = index_of(ax, ay);
      if (closed[next]) continue;
      if (check_steps &&
          !space_.motion_valid(space_.cell_centre(x, y), space_.cell_centre(ax, ay))) {
        continue;
      }
      double step = (k < 4 ? 1.0 : kSqrt2) * res;
      if (soft) step *= 0.5 * (factor_here + space_.cell_cost_factor(ax, ay));
      const double candidate = top.g + step;
      if (candidate < g[next]) {
        g[next] = candidate;
        parent[next] = top.index;
        open.push_back({candidate + heuristic(ax, ay), candidate, next});
        std::push_heap(open.begin(), open.end(), worse);
      }
    }
  }
  if (!reached) return result;
  result.found = true;
  result.cost = g[goal_index];
  for (int32_t i = goal_index; i != -1; i = parent[i]) result.cells.push_back({i % nx, i / nx});
  std::reverse(result.cells.begin(), result.cells.end());
  return result;
}

}  // namespace veer::planner
