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

// One pass of the 1D squared distance transform (the lower envelope of the parabolas
// (q - p)^2 + f[p]) over f[0..n), writing d[0..n), exact where it is below `limit` (and
// `limit` or more where the true value is): the parabolas with f[p] >= limit are left out, as
// they are nowhere below it. v, z_num and z_den are scratch of size n.
// All in integers, so exact: the parabolas' intersections are the fractions
// z = z_num / z_den (z_den > 0), compared by cross-multiplying. With f at most 3 n^2 (see
// update()) every product stays below 6 n^3, inside int64 for grids up to 10^6 cells a side.
void transform_1d(const int64_t* f, int n, int64_t limit, int64_t* d, int64_t* v, int64_t* z_num,
                  int64_t* z_den) {
  int64_t first = 0;
  while (first < n && f[first] >= limit) ++first;
  if (first == n) {
    std::fill(d, d + n, limit);
    return;
  }
  int k = 0;  // the envelope is v[0..k]; parabola v[j] is lowest from z[j] on (z[0] = -inf)
  v[0] = first;
  for (int64_t q = first + 1; q < n; ++q) {
    if (f[q] >= limit) continue;
    int64_t num, den;
    while (true) {
      const int64_t p = v[k];
      // Where parabola q overtakes parabola p: s = num / den.
      num = (f[q] + q * q) - (f[p] + p * p);
      den = 2 * (q - p);
      if (k == 0 || num * z_den[k] > z_num[k] * den) break;  // s > z[k]: p keeps a stretch
      --k;
    }
    ++k;
    v[k] = q;
    z_num[k] = num;
    z_den[k] = den;
  }
  const int last = k;
  k = 0;
  for (int64_t q = 0; q < n; ++q) {
    while (k < last && z_num[k + 1] < q * z_den[k + 1]) ++k;  // z[k + 1] < q
    const int64_t p = v[k];
    d[q] = (q - p) * (q - p) + f[p];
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
  const int nx = size_x_, ny = size_y_;
  const size_t cells = static_cast<size_t>(nx) * ny;
  // One cell more: what a lookup off the grid reads.
  distance_.assign(cells + 1, max_distance);
  if (view.empty() || cells == 0) return;
  // Squared distances in cells: first along each column (y), then along each row (x).
  // Along a column the input is 0 (obstacle) or nothing, so the first pass is just the
  // distance to the nearest obstacle cell of the column, by a sweep down and one up over the
  // rows (row by row, in memory order). `none` is farther than any cell of the column.
  const int64_t none = ny;
  column_.resize(cells);
  int64_t* g = column_.data();
  bool any = false;
  const uint8_t* costs = view.data();
  for (int y = 0; y < ny; ++y) {
    int64_t* row = g + static_cast<size_t>(y) * nx;
    const uint8_t* cost = costs + static_cast<size_t>(y) * nx;
    for (int x = 0; x < nx; ++x) {
      const bool obstacle = is_obstacle(cost[x], unknown_is_obstacle);
      any |= obstacle;
      row[x] = obstacle ? 0 : (y > 0 ? std::min(row[x - nx] + 1, none) : none);
    }
  }
  if (!any) return;  // max_distance everywhere
  for (int y = ny - 2; y >= 0; --y) {
    int64_t* row = g + static_cast<size_t>(y) * nx;
    const int64_t* below = row + nx;
    for (int x = 0; x < nx; ++x) row[x] = std::min(row[x], below[x] + 1);
  }
  // A column without obstacles weighs `far`: more than any true squared distance in the grid
  // (below nx^2 + ny^2), so a cell's envelope always picks a true obstacle (the grid has one).
  const int64_t far = static_cast<int64_t>(nx) * nx + static_cast<int64_t>(ny) * ny + 1;
  f_.resize(nx);
  v_.resize(nx);
  z_num_.resize(nx);
  z_den_.resize(nx);
  std::vector<int64_t>& d2 = column_;  // each row's result replaces its input, row by row
  const double res = geometry_.resolution;
  // The distance of a whole number n of squared cells is sqrt(n) * res, capped: a table of it
  // for every n below the cap (all of them beyond it are max_distance, as the square root
  // grows with n), the very arithmetic of the brute force, with a square root per entry
  // instead of one per cell. The table stops at the field's size: with a cap that reaches
  // farther, the square root of what lies beyond is taken cell by cell.
  sqrt_table_.clear();
  for (int64_t n = 0; n <= static_cast<int64_t>(cells); ++n) {
    const double d = std::sqrt(static_cast<double>(n)) * res;
    if (!(d < max_distance)) break;
    sqrt_table_.push_back(d);
  }
  const int64_t capped_from = static_cast<int64_t>(sqrt_table_.size());  // n from here: capped
  const bool tabled = capped_from <= static_cast<int64_t>(cells);
  for (int y = 0; y < ny; ++y) {
    int64_t* row = d2.data() + static_cast<size_t>(y) * nx;
    for (int x = 0; x < nx; ++x) f_[x] = row[x] < none ? row[x] * row[x] : far;
    // (Parabolas from capped_from up give capped distances only: left out when tabled.)
    transform_1d(f_.data(), nx, tabled ? capped_from : far + 1, row, v_.data(), z_num_.data(),
                 z_den_.data());
    double* out = distance_.data() + static_cast<size_t>(y) * nx;
    for (int x = 0; x < nx; ++x) {
      const int64_t n = row[x];
      out[x] = n < capped_from ? sqrt_table_[n]
               : tabled        ? max_distance
                               : std::min(std::sqrt(static_cast<double>(n)) * res, max_distance);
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
