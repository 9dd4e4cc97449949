// The grid traversal against dense sampling of the segment, clipping and the end cell.
#include "veer_costmap/grid_ray.hpp"

#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace veer::costmap {
namespace {

using Cells = std::vector<std::pair<int, int>>;

Cells trace(double x0, double y0, double x1, double y1, int n, bool include_end,
            bool* end_on_grid = nullptr) {
  Cells out;
  const bool on = trace_segment(x0, y0, x1, y1, n, n, include_end,
                                [&](int x, int y) { out.emplace_back(x, y); });
  if (end_on_grid) *end_on_grid = on;
  return out;
}

// The cells met by 20000 points along the segment, in order, clipped to the grid.
Cells sampled(double x0, double y0, double x1, double y1, int n) {
  Cells out;
  for (int i = 0; i <= 20000; ++i) {
    const double t = i / 20000.0;
    const double x = x0 + t * (x1 - x0), y = y0 + t * (y1 - y0);
    if (x < 0 || y < 0 || x >= n || y >= n) continue;
    const std::pair<int, int> c{static_cast<int>(x), static_cast<int>(y)};
    if (out.empty() || out.back() != c) out.push_back(c);
  }
  return out;
}

TEST(TraceSegment, VisitsTheCellsTheSegmentCrossesInOrder) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coord(-5.0, 45.0);
  int compared = 0;
  for (int i = 0; i < 3000; ++i) {
    const double x0 = coord(rng), y0 = coord(rng), x1 = coord(rng), y1 = coord(rng);
    const Cells expected = sampled(x0, y0, x1, y1, 40);
    // Sampling can skip a cell that the segment only clips at a corner: skip near-corner cases.
    bool near_corner = false;
    for (int k = 0; k <= 2000 && !near_corner; ++k) {
      const double t = k / 2000.0;
      const double x = x0 + t * (x1 - x0), y = y0 + t * (y1 - y0);
      near_corner = std::abs(x - std::round(x)) < 0.02 && std::abs(y - std::round(y)) < 0.02;
    }
    if (near_corner) continue;
    ASSERT_EQ(trace(x0, y0, x1, y1, 40, true), expected) << x0 << " " << y0 << " " << x1 << " " << y1;
    ++compared;
  }
  EXPECT_GT(compared, 500);
}

TEST(TraceSegment, EndCellAndClipping) {
  bool on = false;
  EXPECT_EQ(trace(0.5, 0.5, 3.5, 0.5, 10, false, &on), (Cells{{0, 0}, {1, 0}, {2, 0}}));
  EXPECT_TRUE(on);
  EXPECT_EQ(trace(0.5, 0.5, 3.5, 0.5, 10, true), (Cells{{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
  // Leaving the grid: the last cell on it is visited even without include_end.
  EXPECT_EQ(trace(7.5, 0.5, 12.5, 0.5, 10, false, &on), (Cells{{7, 0}, {8, 0}, {9, 0}}));
  EXPECT_FALSE(on);
  // Starting off the grid: from where it enters.
  EXPECT_EQ(trace(-3.0, 2.5, 1.5, 2.5, 10, true), (Cells{{0, 2}, {1, 2}}));
  // Missing the grid altogether.
  EXPECT_TRUE(trace(-3.0, -1.0, 20.0, -0.5, 10, true).empty());
  // A zero-length segment is its cell.
  EXPECT_EQ(trace(4.2, 4.7, 4.2, 4.7, 10, true), (Cells{{4, 4}}));
  EXPECT_TRUE(trace(4.2, 4.7, 4.2, 4.7, 10, false).empty());
}

}  // namespace
}  // namespace veer::costmap
