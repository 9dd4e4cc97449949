// The log-odds grid: one scan's update, clamping, the interpolation the matcher follows, and
// packing to a byte a cell.
#include <gtest/gtest.h>

#include "veer_slam/log_odds_grid.hpp"

namespace veer::slam {
namespace {

TEST(LogOddsGrid, ScanUpdateClearsTheBeamAndMarksItsEnd) {
  LogOddsGrid g(0.1, 100, 100, {-5.0, -5.0});
  GridUpdateConfig c;
  c.occupied_log_odds = 0.85f;
  g.update({0.05, 0.05}, {{2.05, 0.05}}, c);
  const Eigen::Vector2i end = g.cell_of({2.05, 0.05});
  EXPECT_FLOAT_EQ(g.log_odds(end.x(), end.y()), c.occupied_log_odds);
  for (int x = g.cell_of({0.05, 0.05}).x(); x < end.x(); ++x) {
    EXPECT_FLOAT_EQ(g.log_odds(x, end.y()), c.free_log_odds) << x;
  }
  EXPECT_FLOAT_EQ(g.log_odds(end.x() + 1, end.y()), 0.0f);  // beyond the hit: unknown
  EXPECT_FALSE(g.known(end.x() + 1, end.y()));
  EXPECT_NEAR(g.probability(end.x(), end.y()), 1.0 / (1.0 + std::exp(-c.occupied_log_odds)),
              1e-6);
  // Two updates add up in log-odds; many clamp at the limit.
  g.update({0.05, 0.05}, {{2.05, 0.05}}, c);
  EXPECT_FLOAT_EQ(g.log_odds(end.x(), end.y()), 2 * c.occupied_log_odds);
  for (int i = 0; i < 50; ++i) g.update({0.05, 0.05}, {{2.05, 0.05}}, c);
  EXPECT_FLOAT_EQ(g.log_odds(end.x(), end.y()), c.max_log_odds);
  EXPECT_FLOAT_EQ(g.log_odds(end.x() - 3, end.y()), c.min_log_odds);
}

TEST(LogOddsGrid, OneUpdateAScanEvenWhenBeamsShareCells) {
  LogOddsGrid g(0.1, 100, 100, {-5.0, -5.0});
  GridUpdateConfig c;
  // Two beams ending in the same cell, one passing through the other's end: the end stays
  // occupied (not cleared by the other beam) and is raised once.
  g.update({0.05, 0.05}, {{1.05, 0.05}, {1.06, 0.06}, {2.05, 0.05}}, c);
  const Eigen::Vector2i a = g.cell_of({1.05, 0.05});
  EXPECT_FLOAT_EQ(g.log_odds(a.x(), a.y()), c.occupied_log_odds);
}

TEST(LogOddsGrid, InterpolationAndGradient) {
  LogOddsGrid g(1.0, 10, 10, {0.0, 0.0});
  GridUpdateConfig c;
  c.occupied_log_odds = 2.0f;
  // Make cell (5, 5) occupied by a beam from (5.5, 0.5) straight up.
  g.update({5.5, 0.5}, {{5.5, 5.5}}, c);
  const double p = g.probability(5, 5);
  EXPECT_NEAR(g.interpolate({5.5, 5.5}), p, 1e-9);  // at the centre: the cell's value
  // Half way to the unknown neighbour (6, 5): the mean.
  EXPECT_NEAR(g.interpolate({6.0, 5.5}), 0.5 * (p + 0.5), 1e-9);
  Eigen::Vector2d grad;
  g.interpolate({6.0, 5.5}, &grad);
  EXPECT_NEAR(grad.x(), 0.5 - p, 1e-9);  // falls off to the right
  // A numeric derivative agrees.
  const double h = 1e-4;
  Eigen::Vector2d q(5.8, 5.3);
  g.interpolate(q, &grad);
  EXPECT_NEAR(grad.y(),
              (g.interpolate(q + Eigen::Vector2d(0, h)) - g.interpolate(q - Eigen::Vector2d(0, h))) /
                  (2 * h),
              1e-6);
  EXPECT_DOUBLE_EQ(g.interpolate({-3.0, 2.0}), 0.0);  // outside
}

TEST(LogOddsGrid, PackingKeepsTheCellsToAStepInAFifthOfTheBytes) {
  LogOddsGrid g(0.1, 100, 100, {-5.0, -5.0});
  const GridUpdateConfig c;
  for (int i = 0; i < 7; ++i) g.update({0.05, 0.05}, {{2.05, 0.05 + 0.1 * i}, {-1.0, 3.0 - 0.3 * i}}, c);
  LogOddsGrid p = g;
  const std::size_t before = p.memory_bytes();
  p.pack();
  EXPECT_TRUE(p.packed());
  EXPECT_LT(p.memory_bytes(), before / 5 + 1);
  const float step = c.max_log_odds / 127.0f;
  int known = 0;
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      ASSERT_EQ(p.known(x, y), g.known(x, y)) << x << ", " << y;
      known += g.known(x, y);
      EXPECT_NEAR(p.log_odds(x, y), g.log_odds(x, y), 0.5f * step + 1e-6f) << x << ", " << y;
      EXPECT_NEAR(p.probability(x, y), g.probability(x, y), 0.008) << x << ", " << y;
    }
  }
  EXPECT_GT(known, 100);
  EXPECT_EQ(p.known_min(), g.known_min());
  EXPECT_EQ(p.known_max(), g.known_max());
  // Read as before: a crop and the cells' copies unpack.
  const LogOddsGrid crop = p.cropped(p.known_min(), p.known_max());
  EXPECT_FALSE(crop.packed());
  EXPECT_EQ(crop.log_odds(0, 0), p.log_odds(p.known_min().x(), p.known_min().y()));
  EXPECT_EQ(p.cells().size(), g.cells().size());
  EXPECT_EQ(p.touched(), g.touched());
  EXPECT_THROW(p.update({0.05, 0.05}, {{1.0, 1.0}}, c), std::logic_error);
}

}  // namespace
}  // namespace veer::slam
