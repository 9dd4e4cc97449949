#include "veer_dwa/distance_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "test_maps.hpp"

namespace veer::dwa {
namespace {

using testing::TestMap;

TEST(DistanceField, EqualsTheBruteForceBitForBit) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 6; ++trial) {
    TestMap map(37 + trial * 11, 29 + trial * 7, 0.05, -1.0, 0.5);
    std::bernoulli_distribution obstacle(trial == 0 ? 0.001 : 0.02 * trial);
    for (auto& c : map.costs) c = obstacle(rng) ? core::kLethalObstacle : 0;
    const double cap = 0.4 + 0.3 * trial;
    const DistanceField field(map.view(), cap);
    for (int my = 0; my < map.geometry.size_y; ++my) {
      for (int mx = 0; mx < map.geometry.size_x; ++mx) {
        const Eigen::Vector2d c = map.geometry.map_to_world(mx, my);
        ASSERT_EQ(field.at(c.x(), c.y()), distance_brute_force(map.view(), c.x(), c.y(), cap))
            << "trial " << trial << " cell " << mx << ", " << my;
      }
    }
  }
}

TEST(DistanceField, EqualsTheBruteForceOnOddShapes) {
  // One row, one column, everything an obstacle, one obstacle in a corner, caps of nothing
  // and of more than the grid (the square roots then taken cell by cell), unknown cells.
  struct Case {
    int nx, ny;
    double density, cap;
    bool unknown;
  };
  const std::vector<Case> cases{{1, 50, 0.1, 1.0, false},  {50, 1, 0.1, 1.0, false},
                                {1, 1, 1.0, 1.0, false},   {23, 17, 1.0, 0.3, false},
                                {30, 20, 0.0, 0.5, false}, {31, 29, 0.05, 0.0, false},
                                {31, 29, 0.05, 100.0, false}, {40, 33, 0.03, 0.7, true}};
  std::mt19937 rng(8);
  for (size_t t = 0; t < cases.size(); ++t) {
    const Case& k = cases[t];
    TestMap map(k.nx, k.ny, 0.05, 0.3, -0.2);
    std::bernoulli_distribution obstacle(k.density), unknown(0.02);
    for (auto& c : map.costs) {
      c = obstacle(rng) ? core::kLethalObstacle : (k.unknown && unknown(rng)) ? core::kNoInformation : 0;
    }
    if (t == 4) map.costs[map.geometry.index(29, 19)] = core::kLethalObstacle;  // a corner
    const DistanceField field(map.view(), k.cap, k.unknown);
    for (int my = 0; my < k.ny; ++my) {
      for (int mx = 0; mx < k.nx; ++mx) {
        const Eigen::Vector2d c = map.geometry.map_to_world(mx, my);
        ASSERT_EQ(field.cell(mx, my), distance_brute_force(map.view(), c.x(), c.y(), k.cap, k.unknown))
            << "case " << t << " cell " << mx << ", " << my;
      }
    }
    EXPECT_EQ(field.cells()[map.geometry.cell_count()], k.cap) << "the off-grid cell";
  }
}

TEST(DistanceField, APointOnACellBorderReadsTheCellOfTheCostmap) {
  // (x - origin) / resolution, as GridGeometry::world_to_map divides, and not a product with
  // 1 / resolution, which truncates to another cell for some borders (0.15 / 0.05 is
  // 2.9999999999999996, 0.15 * 20 is 3).
  TestMap map(60, 60, 0.05, 0.0, 0.0);
  std::mt19937 rng(2);
  std::bernoulli_distribution obstacle(0.05);
  for (auto& c : map.costs) c = obstacle(rng) ? core::kLethalObstacle : 0;
  const DistanceField field(map.view(), 1.0);
  int differ = 0;
  for (int i = -2; i <= 62; ++i) {
    for (int j = -2; j <= 62; ++j) {
      const double x = 0.05 * i, y = 0.05 * j;
      ASSERT_EQ(field.at(x, y), distance_brute_force(map.view(), x, y, 1.0)) << x << ", " << y;
      differ += static_cast<int>(x * 20.0) != static_cast<int>(x / 0.05);
    }
  }
  EXPECT_GT(differ, 0) << "no border where the two roundings differ: the test sees nothing";
}

TEST(DistanceField, ExactDistancesToOneObstacle) {
  TestMap map(40, 40, 0.1, 0.0, 0.0);
  map.costs[map.geometry.index(10, 20)] = core::kLethalObstacle;
  const DistanceField field(map.view(), 10.0);
  EXPECT_DOUBLE_EQ(field.cell(10, 20), 0.0);
  EXPECT_DOUBLE_EQ(field.cell(13, 24), 0.5);  // a 3-4-5 triangle of 0.1 m cells
  EXPECT_DOUBLE_EQ(field.cell(0, 20), 1.0);
  EXPECT_DOUBLE_EQ(field.cell(39, 39), std::sqrt(29.0 * 29 + 19 * 19) * 0.1);
  const DistanceField capped(map.view(), 0.45);
  EXPECT_DOUBLE_EQ(capped.cell(13, 24), 0.45);
  EXPECT_DOUBLE_EQ(capped.at(-5.0, 1.0), 0.45) << "off the grid";
}

TEST(DistanceField, AnEmptyMapIsFarEverywhereAndUnknownCountsOnRequest) {
  TestMap map(20, 10, 0.05, 0.0, 0.0);
  map.costs[map.geometry.index(5, 5)] = core::kNoInformation;
  const DistanceField free_field(map.view(), 2.0);
  EXPECT_DOUBLE_EQ(free_field.cell(5, 5), 2.0);
  const DistanceField unknown_field(map.view(), 2.0, /*unknown_is_obstacle=*/true);
  EXPECT_DOUBLE_EQ(unknown_field.cell(5, 5), 0.0);
  EXPECT_DOUBLE_EQ(unknown_field.cell(7, 5), 0.1);
}

}  // namespace
}  // namespace veer::dwa
