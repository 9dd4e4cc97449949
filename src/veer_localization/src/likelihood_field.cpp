#include "veer_localization/likelihood_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace veer::localization {

namespace {

// Felzenszwalb and Huttenlocher's 1D squared distance transform: `d[q]` = min over p of
// (q - p)^2 + f[p]. "Far" is a large finite value, so the lower envelope is always defined.
void distance_transform_1d(const std::vector<double>& f, std::vector<double>& d,
                           std::vector<int>& v, std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  const double inf = std::numeric_limits<double>::infinity();
  auto intersect = [&](int q, int p) {
    return ((f[q] + static_cast<double>(q) * q) - (f[p] + static_cast<double>(p) * p)) /
           (2.0 * q - 2.0 * p);
  };
  int k = 0;
  v[0] = 0;
  z[0] = -inf;
  z[1] = inf;
  for (int q = 1; q < n; ++q) {
    double s = intersect(q, v[k]);
    while (s <= z[k]) {
      --k;
      s = intersect(q, v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = inf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = static_cast<double>(q - v[k]) * (q - v[k]) + f[v[k]];
  }
}

}  // namespace

LikelihoodField::LikelihoodField(const OccupancyMap& map, double max_distance,
                                 int occupied_threshold)
    : map_(map), max_distance_(max_distance) {
  const int w = map.width, h = map.height;
  const double far = 1e12;  // squared cells: beyond any map
  std::vector<double> grid(static_cast<std::size_t>(w) * h, far);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (map.data[i] >= occupied_threshold) grid[i] = 0.0;
  }
  const int n = std::max(w, h);
  std::vector<double> f, d, z(n + 1);
  std::vector<int> v(n);
  for (int x = 0; x < w; ++x) {  // columns
    f.resize(h);
    for (int y = 0; y < h; ++y) f[y] = grid[static_cast<std::size_t>(y) * w + x];
    d.resize(h);
    distance_transform_1d(f, d, v, z);
    for (int y = 0; y < h; ++y) grid[static_cast<std::size_t>(y) * w + x] = d[y];
  }
  for (int y = 0; y < h; ++y) {  // rows
    f.assign(grid.begin() + static_cast<std::ptrdiff_t>(y) * w,
             grid.begin() + static_cast<std::ptrdiff_t>(y + 1) * w);
    d.resize(w);
    distance_transform_1d(f, d, v, z);
    std::copy(d.begin(), d.end(), grid.begin() + static_cast<std::ptrdiff_t>(y) * w);
  }
  distance_.resize(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    distance_[i] = static_cast<float>(std::min(max_distance_, std::sqrt(grid[i]) * map.resolution));
  }
}

double LikelihoodField::distance(double x, double y) const {
  int mx, my;
  map_.world_to_cell(x, y, mx, my);
  if (!map_.inside(mx, my)) return max_distance_;
  return distance_[static_cast<std::size_t>(my) * map_.width + mx];
}

double LikelihoodField::beam_likelihood(double d, double z_hit, double z_rand, double sigma_hit,
                                        double range_max) {
  return z_hit * std::exp(-d * d / (2.0 * sigma_hit * sigma_hit)) + z_rand / range_max;
}

}  // namespace veer::localization
