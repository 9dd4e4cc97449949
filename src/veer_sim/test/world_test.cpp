#include "veer_sim/world.hpp"

#include <gtest/gtest.h>

#include "veer_sim/geometry.hpp"

namespace veer::sim {
namespace {

TEST(World, WallsLieInsideTheBounds) {
  World w;
  w.bounds = Bounds{0.0, 0.0, 10.0, 6.0};
  EXPECT_TRUE(w.wall_polygons().empty());  // walls is false.
  w.walls = true;
  const auto walls = w.wall_polygons();
  ASSERT_EQ(walls.size(), 4u);
  // Bottom, top, left, right.
  EXPECT_TRUE(point_in_polygon({5.0, 0.05}, walls[0]));
  EXPECT_FALSE(point_in_polygon({5.0, 0.15}, walls[0]));
  EXPECT_TRUE(point_in_polygon({5.0, 5.95}, walls[1]));
  EXPECT_TRUE(point_in_polygon({0.05, 3.0}, walls[2]));
  EXPECT_TRUE(point_in_polygon({9.95, 3.0}, walls[3]));
  EXPECT_FALSE(point_in_polygon({9.85, 3.0}, walls[3]));
  // A ray from the middle going +x meets the right wall's inner face.
  const auto hit = ray_cast({5.0, 3.0}, 0.0, 20.0, walls[3]);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(*hit, 4.9, 1e-12);
  for (const auto& wall : walls) {
    for (const auto& p : wall.points) {
      EXPECT_GE(p.x(), 0.0);
      EXPECT_LE(p.x(), 10.0);
      EXPECT_GE(p.y(), 0.0);
      EXPECT_LE(p.y(), 6.0);
    }
  }
}

TEST(World, NoWallsWithoutBounds) {
  World w;
  w.walls = true;
  EXPECT_TRUE(w.wall_polygons().empty());
}

}  // namespace
}  // namespace veer::sim
