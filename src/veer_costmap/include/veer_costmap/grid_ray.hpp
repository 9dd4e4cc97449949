// Walking a segment through the cells of a 2D grid (Amanatides and Woo's traversal), clipped
// to the grid.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace veer::costmap {

/// Visits, in order from the start, every cell that the segment from (x0, y0) to (x1, y1)
/// passes through, clipped to a grid of `size_x` by `size_y` cells. Coordinates are in cells:
/// cell (i, j) covers [i, i + 1) x [j, j + 1). `visit(mx, my)` is called once a cell; the
/// cell holding the end point is left out when `include_end` is false (a cell where the
/// segment leaves the grid is always visited). Returns true when the end point is on the grid.
template <class Visit>
bool trace_segment(double x0, double y0, double x1, double y1, int size_x, int size_y,
                   bool include_end, Visit&& visit) {
  const double xmax = size_x - 1e-9, ymax = size_y - 1e-9;
  const double dx = x1 - x0, dy = y1 - y0;
  double t0 = 0.0, t1 = 1.0;
  // Liang-Barsky: p * t <= q for each side.
  auto clip = [&](double p, double q) {
    if (p == 0.0) return q >= 0.0;
    const double r = q / p;
    if (p < 0.0) {
      if (r > t1) return false;
      if (r > t0) t0 = r;
    } else {
      if (r < t0) return false;
      if (r < t1) t1 = r;
    }
    return true;
  };
  if (!(clip(-dx, x0) && clip(dx, xmax - x0) && clip(-dy, y0) && clip(dy, ymax - y0))) {
    return false;
  }
  const bool end_on_grid = t1 >= 1.0;
  const double sx = x0 + t0 * dx, sy = y0 + t0 * dy;
  const double ex = x0 + t1 * dx, ey = y0 + t1 * dy;
  // Clipped points lie on the grid's edge; rounding must not put them a cell outside.
  auto cell = [](double v, int size) {
    return std::min(size - 1, std::max(0, static_cast<int>(std::floor(v))));
  };
  int cx = cell(sx, size_x), cy = cell(sy, size_y);
  const int tx = cell(ex, size_x), ty = cell(ey, size_y);
  const int step_x = dx > 0.0 ? 1 : -1, step_y = dy > 0.0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Parameters along the segment (0 at x0, 1 at x1) of the next vertical / horizontal line.
  double t_max_x = dx != 0.0 ? ((cx + (step_x > 0 ? 1 : 0)) - x0) / dx : kInf;
  double t_max_y = dy != 0.0 ? ((cy + (step_y > 0 ? 1 : 0)) - y0) / dy : kInf;
  const double t_delta_x = dx != 0.0 ? std::abs(1.0 / dx) : kInf;
  const double t_delta_y = dy != 0.0 ? std::abs(1.0 / dy) : kInf;
  const int steps = std::abs(tx - cx) + std::abs(ty - cy);
  for (int k = 0;; ++k) {
    if (k == steps) {
      if (include_end || !end_on_grid) visit(cx, cy);
      return end_on_grid;
    }
    visit(cx, cy);
    const bool x_next = cy == ty || (cx != tx && t_max_x < t_max_y);
    if (x_next) {
      cx += step_x;
      t_max_x += t_delta_x;
    } else {
      cy += step_y;
      t_max_y += t_delta_y;
    }
  }
}

}  // namespace veer::costmap
