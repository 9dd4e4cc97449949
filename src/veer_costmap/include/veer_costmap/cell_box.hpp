// A rectangle of cells, for the region of a grid that needs recomputing.
#pragma once

#include <algorithm>

#include "veer_core/grid_geometry.hpp"

namespace veer::costmap {

/// The cells [x0, x1) x [y0, y1); empty when x1 <= x0 or y1 <= y0.
struct CellBox {
  int x0{0}, y0{0}, x1{0}, y1{0};

  static CellBox all(const core::GridGeometry& g) { return {0, 0, g.size_x, g.size_y}; }
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  void include(int mx, int my) {
    if (empty()) {
      *this = {mx, my, mx + 1, my + 1};
      return;
    }
    x0 = std::min(x0, mx);
    y0 = std::min(y0, my);
    x1 = std::max(x1, mx + 1);
    y1 = std::max(y1, my + 1);
  }
  void include(const CellBox& o) {
    if (o.empty()) return;
    if (empty()) {
      *this = o;
      return;
    }
    x0 = std::min(x0, o.x0);
    y0 = std::min(y0, o.y0);
    x1 = std::max(x1, o.x1);
    y1 = std::max(y1, o.y1);
  }
  /// This box grown by `n` cells on every side and clipped to `g`.
  CellBox grown(int n, const core::GridGeometry& g) const {
    if (empty()) return {};
    return {std::max(0, x0 - n), std::max(0, y0 - n), std::min(g.size_x, x1 + n),
            std::min(g.size_y, y1 + n)};
  }
};

}  // namespace veer::costmap
