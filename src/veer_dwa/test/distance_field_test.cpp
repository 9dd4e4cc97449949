#include "veer_dwa/distance_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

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
