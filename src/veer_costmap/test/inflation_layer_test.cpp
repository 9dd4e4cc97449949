// The inflation layer: values against costmap_2d's closed form at chosen distances, exact
// distances against brute force, incremental updates against full ones, unknown cells.
#include "veer_costmap/inflation_layer.hpp"

#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "test_scans.hpp"
#include "veer_core/cost_values.hpp"

namespace veer::costmap {
namespace {

using core::kFreeSpace;
using core::kInscribedInflatedObstacle;
using core::kLethalObstacle;
using core::kNoInformation;

// costmap_2d's InflationLayer::computeCost, written out: 252 * exp(-k (d - r_inscribed)).
uint8_t closed_form(double d, double inscribed, double radius, double k) {
  if (d == 0.0) return 254;
  if (d > radius) return 0;
  if (d <= inscribed) return 253;
  return static_cast<uint8_t>(252.0 * std::exp(-k * (d - inscribed)));
}

struct Grid {
  core::GridGeometry g;
  std::vector<uint8_t> base, master;
  explicit Grid(int n, double res = 0.05) {
    g.size_x = g.size_y = n;
    g.resolution = res;
    base.assign(g.cell_count(), kFreeSpace);
    master.assign(g.cell_count(), kFreeSpace);
  }
  uint8_t& b(int x, int y) { return base[g.index(x, y)]; }
  uint8_t m(int x, int y) const { return master[g.index(x, y)]; }
};

TEST(InflationLayer, ValuesMatchTheClosedFormAtChosenDistances) {
  const core::InflationLaw law{0.2, 0.55, 10.0};
  InflationLayer layer(law, 0.05);
  EXPECT_EQ(layer.cell_radius(), 11);
  Grid grid(60);
  grid.b(30, 30) = kLethalObstacle;
  layer.update(grid.g, grid.base, CellBox::all(grid.g), grid.master);
  struct Case {
    int dx, dy;
  };
  for (const Case c : {Case{0, 0}, Case{1, 0}, Case{4, 0}, Case{2, 3}, Case{5, 0}, Case{3, 4},
                       Case{7, 0}, Case{6, 8}, Case{0, 11}, Case{8, 8}, Case{11, 1}, Case{20, 0}}) {
    const double d = std::hypot(c.dx, c.dy) * 0.05;
    EXPECT_EQ(grid.m(30 + c.dx, 30 + c.dy), closed_form(d, 0.2, 0.55, 10.0))
        << "at " << c.dx << ", " << c.dy << " (" << d << " m)";
  }
  // Spot values, worked by hand: 0.25 m -> 252 e^-0.5 = 152.8; 0.5 m -> 252 e^-3 = 12.5.
  EXPECT_EQ(grid.m(35, 30), 152);
  EXPECT_EQ(grid.m(36, 38), 12);
  EXPECT_EQ(grid.m(34, 30), kInscribedInflatedObstacle);
  EXPECT_EQ(grid.m(38, 38), kFreeSpace);  // 0.566 m > 0.55 m.
}

// Brute force: the law at the exact distance to the nearest lethal cell.
std::vector<uint8_t> brute_force(const Grid& grid, const core::InflationLaw& law) {
  std::vector<std::pair<int, int>> lethal;
  for (int y = 0; y < grid.g.size_y; ++y) {
    for (int x = 0; x < grid.g.size_x; ++x) {
      if (grid.base[grid.g.index(x, y)] == kLethalObstacle) lethal.emplace_back(x, y);
    }
  }
  std::vector<uint8_t> out(grid.g.cell_count());
  for (int y = 0; y < grid.g.size_y; ++y) {
    for (int x = 0; x < grid.g.size_x; ++x) {
      double best = INFINITY;
      for (const auto& [lx, ly] : lethal) best = std::min(best, std::hypot(x - lx, y - ly));
      const uint8_t inflated = law.cost(best * grid.g.resolution);
      const uint8_t base = grid.base[grid.g.index(x, y)];
      out[grid.g.index(x, y)] =
          base == kNoInformation
              ? (inflated >= kInscribedInflatedObstacle ? inflated : kNoInformation)
              : std::max(base, inflated);
    }
  }
  return out;
}

TEST(InflationLayer, ExactDistancesEqualBruteForce) {
  const core::InflationLaw law{0.18, 0.6, 4.0};
  InflationLayer layer(law, 0.05);
  Grid grid(90);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> cell(0, 89);
  for (int i = 0; i < 60; ++i) grid.b(cell(rng), cell(rng)) = kLethalObstacle;
  for (int i = 0; i < 200; ++i) grid.b(cell(rng), cell(rng)) = kNoInformation;
  layer.update(grid.g, grid.base, CellBox::all(grid.g), grid.master);
  EXPECT_EQ(grid.master, brute_force(grid, law));
}

TEST(InflationLayer, IncrementalUpdatesEqualFullOnes) {
  const core::InflationLaw law{0.2, 0.55, 10.0};
  InflationLayer incremental(law, 0.05), full(law, 0.05);
  Grid grid(120);
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> cell(0, 119);
  for (int i = 0; i < 80; ++i) grid.b(cell(rng), cell(rng)) = kLethalObstacle;
  incremental.update(grid.g, grid.base, CellBox::all(grid.g), grid.master);
  std::vector<uint8_t> expected(grid.g.cell_count());
  for (int step = 0; step < 200; ++step) {
    // Add or remove a lethal cell, or a small cluster of them.
    CellBox changed;
    const int n = step % 5 == 0 ? 6 : 1;
    for (int k = 0; k < n; ++k) {
      const int x = cell(rng), y = cell(rng);
      grid.b(x, y) = grid.b(x, y) == kLethalObstacle ? kFreeSpace : kLethalObstacle;
      changed.include(x, y);
    }
    const CellBox written = incremental.update(grid.g, grid.base, changed, grid.master);
    EXPECT_EQ(written.width(), std::min(grid.g.size_x, changed.x1 + 11) - std::max(0, changed.x0 - 11));
    full.update(grid.g, grid.base, CellBox::all(grid.g), expected);
    ASSERT_EQ(grid.master, expected) << "after step " << step;
  }
}

TEST(InflationLayer, UnknownCellsStayUnknownUnlessInscribed) {
  const core::InflationLaw law{0.1, 0.5, 5.0};
  InflationLayer layer(law, 0.05);
  Grid grid(40);
  for (int y = 0; y < 40; ++y) {
    for (int x = 20; x < 40; ++x) grid.b(x, y) = kNoInformation;
  }
  grid.b(19, 20) = kLethalObstacle;
  layer.update(grid.g, grid.base, CellBox::all(grid.g), grid.master);
  EXPECT_EQ(grid.m(21, 20), kInscribedInflatedObstacle);  // 0.1 m: inscribed, overrides unknown.
  EXPECT_EQ(grid.m(24, 20), kNoInformation);              // 0.25 m: decayed, stays unknown.
  EXPECT_EQ(grid.m(16, 20), law.cost(0.15));               // Known cells take the cost.
  EXPECT_EQ(grid.m(30, 30), kNoInformation);
}

TEST(InflationLayer, NoRadiusCopiesTheBase) {
  InflationLayer layer(core::InflationLaw{0.0, 0.0, 10.0}, 0.05);
  Grid grid(10);
  grid.b(5, 5) = kLethalObstacle;
  grid.b(1, 1) = kNoInformation;
  layer.update(grid.g, grid.base, CellBox::all(grid.g), grid.master);
  EXPECT_EQ(grid.master, grid.base);
}

}  // namespace
}  // namespace veer::costmap
