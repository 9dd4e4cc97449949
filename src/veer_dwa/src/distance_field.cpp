#include "veer_dwa/distance_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace veer::dwa {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool is_obstacle(uint8_t cost, bool unknown_is_obstacle) {
  return cost == core::kLethalObstacle || (unknown_is_obstacle && cost == core::kNoInformation);
}

// A squared distance that stands for "no obstacle": large enough that no real one (at most
// (2 * 10^5 cells)^2) comes near, small enough that sums stay exact-ish and finite.
constexpr double kFar = 1e20;

// One pass of the 1D squared distance transform (the lower envelope of the parabolas
// (q - p)^2 + f[p]) over f[0..n), writing d[0..n). v and z are scratch of sizes n and n + 1.
void transform_1d(const double* f, int n, double* d, int* v, double* z) {
  int k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = kInf;
  auto intersection = [f](int q, int p) {
    return ((f[q] + static_cast<double>(q) * q) - (f[p] + static_cast<double>(p) * p)) /
           (2.0 * (q - p));
  };
  for (int q = 1; q < n; ++q) {
    double s = intersection(q, v[k]);
    while (s <= z[k]) {  // z[0] is -inf, so this stops at k = 0.
      --k;
      s = intersection(q, v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const int p = v[k];
    d[q] = static_cast<double>(q - p) * (q - p) + f[p];
  }
}

}  // namespace

DistanceField::DistanceField(const core::CostmapView& view, double max_distance,
                             bool unknown_is_obstacle) {
  update(view, max_distance, unknown_is_obstacle);
}

void DistanceField::update(const core::CostmapView& view, double max_distance,
                           bool unknown_is_obstacle) {
  geometry_ = view.geometry();
  max_distance_ = max_distance;
  size_x_ = geometry_.size_x;
  size_y_ = geometry_.size_y;
  origin_x_ = geometry_.origin.x();
  origin_y_ = geometry_.origin.y();
  inv_resolution_ = 1.0 / geometry_.resolution;
  const int nx = size_x_, ny = size_y_;
  distance_.assign(static_cast<size_t>(nx) * ny, max_distance);
  if (view.empty()) return;
  // Squared distances in cells: first along each column (y), then along each row (x).
  const int n = std::max(nx, ny);
  column_.resize(n);
  f_.resize(n);
  z_.resize(n + 1);
  v_.resize(n);
  std::vector<double> sq(static_cast<size_t>(nx) * ny);
  for (int x = 0; x < nx; ++x) {
    for (int y = 0; y < ny; ++y) {
      f_[y] = is_obstacle(view.cost(x, y), unknown_is_obstacle) ? 0.0 : kFar;
    }
    transform_1d(f_.data(), ny, column_.data(), v_.data(), z_.data());
    for (int y = 0; y < ny; ++y) sq[static_cast<size_t>(y) * nx + x] = column_[y];
  }
  for (int y = 0; y < ny; ++y) {
    double* row = sq.data() + static_cast<size_t>(y) * nx;
    std::copy(row, row + nx, f_.begin());
    transform_1d(f_.data(), nx, column_.data(), v_.data(), z_.data());
    for (int x = 0; x < nx; ++x) {
      const double d2 = column_[x];
      // The same arithmetic as the brute force: the square root of a whole number of cells.
      const double d = d2 >= 0.5 * kFar ? kInf : std::sqrt(d2) * geometry_.resolution;
      distance_[static_cast<size_t>(y) * nx + x] = std::min(d, max_distance);
    }
  }
}

double distance_brute_force(const core::CostmapView& view, double wx, double wy,
                            double max_distance, bool unknown_is_obstacle) {
  int cx, cy;
  if (!view.world_to_map(wx, wy, cx, cy)) return max_distance;
  const double res = view.resolution();
  const int r = static_cast<int>(std::ceil(max_distance / res)) + 1;
  double best = kInf;
  for (int y = std::max(0, cy - r); y <= std::min(view.size_y() - 1, cy + r); ++y) {
    for (int x = std::max(0, cx - r); x <= std::min(view.size_x() - 1, cx + r); ++x) {
      if (!is_obstacle(view.cost(x, y), unknown_is_obstacle)) continue;
      const double d2 = static_cast<double>(x - cx) * (x - cx) + static_cast<double>(y - cy) * (y - cy);
      best = std::min(best, std::sqrt(d2) * res);
    }
  }
  return std::min(best, max_distance);
}

}  // namespace veer::dwa
