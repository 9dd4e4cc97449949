#include "veer_costmap/inflation_layer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace veer::costmap {
namespace {

uint8_t combine(uint8_t base, uint8_t inflated) {
  if (base == core::kNoInformation) {
    return inflated >= core::kInscribedInflatedObstacle ? inflated : core::kNoInformation;
  }
  return std::max(base, inflated);
}

}  // namespace

InflationLayer::InflationLayer(const core::InflationLaw& law, double resolution)
    : law_(law), resolution_(resolution) {
  const double radius_cells = law.inflation_radius / resolution;
  cell_radius_ = static_cast<int>(std::ceil(radius_cells - 1e-9));
  max_d2_ = static_cast<int>(std::floor(radius_cells * radius_cells + 1e-9));
  cost_by_d2_.resize(static_cast<std::size_t>(max_d2_) + 1);
  for (int d2 = 0; d2 <= max_d2_; ++d2) {
    cost_by_d2_[d2] = law.cost(std::sqrt(static_cast<double>(d2)) * resolution);
  }
}

CellBox InflationLayer::update(const core::GridGeometry& g, const std::vector<uint8_t>& base,
                               const CellBox& changed, std::vector<uint8_t>& master) {
  const CellBox out = changed.grown(cell_radius_, g);
  if (out.empty()) return out;
  const CellBox in = changed.grown(2 * cell_radius_, g);
  const int w = in.width(), h = in.height();
  // Distances beyond the radius all cost nothing: cap them just past it.
  const int cap = cell_radius_ + 1;

  // Pass 1, along each column of `in`: the distance to the nearest lethal cell in the column.
  column_distance_.resize(static_cast<std::size_t>(w) * h);
  for (int x = 0; x < w; ++x) {
    int d = cap;
    for (int y = 0; y < h; ++y) {
      d = base[g.index(in.x0 + x, in.y0 + y)] == core::kLethalObstacle ? 0 : std::min(d + 1, cap);
      column_distance_[static_cast<std::size_t>(y) * w + x] = d;
    }
    d = cap;
    for (int y = h - 1; y >= 0; --y) {
      int32_t& c = column_distance_[static_cast<std::size_t>(y) * w + x];
      d = c == 0 ? 0 : std::min(d + 1, cap);
      c = std::min(c, d);
    }
  }

  // Pass 2, along each row of `out`: the lower envelope of the parabolas (x - q)^2 + f(q).
  f_.resize(w);
  v_.resize(w);
  z_.resize(static_cast<std::size_t>(w) + 1);
  const int cap2 = cap * cap;
  for (int y = out.y0; y < out.y1; ++y) {
    const int32_t* col = &column_distance_[static_cast<std::size_t>(y - in.y0) * w];
    bool any = false;
    for (int q = 0; q < w; ++q) {
      f_[q] = col[q] * col[q];
      any = any || f_[q] < cap2;
    }
    uint8_t* row = &master[g.index(0, y)];
    const uint8_t* base_row = &base[g.index(0, y)];
    if (!any) {
      for (int x = out.x0; x < out.x1; ++x) row[x] = combine(base_row[x], core::kFreeSpace);
      continue;
    }
    int k = 0;
    v_[0] = 0;
    z_[0] = -std::numeric_limits<double>::infinity();
    z_[1] = std::numeric_limits<double>::infinity();
    for (int q = 1; q < w; ++q) {
      // z_[0] is -inf, so k never drops below 0.
      double s;
      do {
        const int p = v_[k];
        s = (static_cast<double>(f_[q] + q * q) - static_cast<double>(f_[p] + p * p)) /
            (2.0 * (q - p));
      } while (s <= z_[k] && --k >= 0);
      ++k;
      v_[k] = q;
      z_[k] = s;
      z_[k + 1] = std::numeric_limits<double>::infinity();
    }
    k = 0;
    for (int x = out.x0 - in.x0; x < out.x1 - in.x0; ++x) {
      while (z_[k + 1] < x) ++k;
      const int dx = x - v_[k];
      const int d2 = dx * dx + f_[v_[k]];
      const uint8_t cost = d2 <= max_d2_ ? cost_by_d2_[d2] : core::kFreeSpace;
      row[in.x0 + x] = combine(base_row[in.x0 + x], cost);
    }
  }
  return out;
}

}  // namespace veer::costmap
