#include "veer_sim/geometry.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace veer::sim {
namespace {

const Polygon kSquare = make_box(0.0, 0.0, 1.0, 1.0);

TEST(Geometry, PointInCircle) {
  const Circle c{{1.0, 1.0}, 0.5};
  EXPECT_TRUE(point_in_circle({1.0, 1.0}, c));
  EXPECT_TRUE(point_in_circle({1.5, 1.0}, c));  // On the edge.
  EXPECT_FALSE(point_in_circle({1.6, 1.0}, c));
}

TEST(Geometry, PointInPolygonAnyWinding) {
  EXPECT_TRUE(point_in_polygon({0.5, 0.5}, kSquare));
  EXPECT_TRUE(point_in_polygon({1.0, 0.5}, kSquare));  // On the edge.
  EXPECT_FALSE(point_in_polygon({1.5, 0.5}, kSquare));
  EXPECT_FALSE(point_in_polygon({0.5, -0.01}, kSquare));
  const Polygon clockwise{{{0, 0}, {0, 1}, {1, 1}, {1, 0}}};
  EXPECT_TRUE(point_in_polygon({0.5, 0.5}, clockwise));
  // A concave L: the notch at the top right is outside.
  const Polygon l_shape{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}};
  EXPECT_TRUE(point_in_polygon({0.5, 1.5}, l_shape));
  EXPECT_FALSE(point_in_polygon({1.5, 1.5}, l_shape));
}

TEST(Geometry, Distances) {
  EXPECT_DOUBLE_EQ(distance({3.0, 0.0}, Circle{{0.0, 0.0}, 1.0}), 2.0);
  EXPECT_DOUBLE_EQ(distance({0.5, 0.0}, Circle{{0.0, 0.0}, 1.0}), 0.0);
  EXPECT_DOUBLE_EQ(distance({3.0, 0.5}, kSquare), 2.0);
  EXPECT_DOUBLE_EQ(distance({4.0, 5.0}, kSquare), 5.0);  // To the corner (1, 1).
  EXPECT_DOUBLE_EQ(distance({0.5, 0.5}, kSquare), 0.0);
  EXPECT_DOUBLE_EQ(distance(Eigen::Vector2d(2.0, 0.0), std::variant<Circle, Polygon>(kSquare)), 1.0);
}

TEST(Geometry, RectangleAndSegmentPolygons) {
  const Polygon r = make_rectangle({1.0, 2.0}, 2.0, 1.0, M_PI / 2.0);
  // Turned a quarter turn, the rectangle is 1 wide along x and 2 tall along y.
  EXPECT_TRUE(point_in_polygon({1.0, 2.9}, r));
  EXPECT_FALSE(point_in_polygon({1.9, 2.0}, r));
  const Polygon s = make_segment({0.0, 0.0}, {0.0, 4.0}, 0.2);
  EXPECT_TRUE(point_in_polygon({0.09, 3.9}, s));
  EXPECT_FALSE(point_in_polygon({0.11, 2.0}, s));
  EXPECT_FALSE(point_in_polygon({0.0, 4.05}, s));
}

TEST(Geometry, RayHitsAWallAtTwoMetres) {
  const Polygon wall = make_box(2.0, -1.0, 2.1, 1.0);
  const auto hit = ray_cast({0.0, 0.0}, 0.0, 10.0, wall);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(*hit, 2.0);
  EXPECT_FALSE(ray_cast({0.0, 0.0}, 0.0, 1.9, wall));  // Beyond max range.
  EXPECT_FALSE(ray_cast({0.0, 0.0}, M_PI, 10.0, wall));  // Pointing away.
  // At 45 degrees the ray would reach x = 2 at y = 2, above the wall's end at y = 1.
  EXPECT_FALSE(ray_cast({0.0, 0.0}, M_PI / 4.0, 10.0, wall));
  const auto slanted = ray_cast({0.0, 0.0}, std::atan2(1.0, 2.0), 10.0, wall);
  ASSERT_TRUE(slanted);
  EXPECT_NEAR(*slanted, std::sqrt(5.0), 1e-12);  // Through the corner (2, 1).
}

TEST(Geometry, RayHitsACircle) {
  const auto hit = ray_cast({0.0, 0.0}, 0.0, 10.0, Circle{{3.0, 0.0}, 1.0});
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(*hit, 2.0);
  const auto up = ray_cast({3.0, -5.0}, M_PI / 2.0, 10.0, Circle{{3.0, 0.0}, 1.0});
  ASSERT_TRUE(up);
  EXPECT_NEAR(*up, 4.0, 1e-12);
}

TEST(Geometry, TangentAndMissingRays) {
  // The ray along y = 0 touches the circle centred (2, 1) with radius 1 at (2, 0).
  const auto tangent = ray_cast({0.0, 0.0}, 0.0, 10.0, Circle{{2.0, 1.0}, 1.0});
  ASSERT_TRUE(tangent);
  EXPECT_DOUBLE_EQ(*tangent, 2.0);
  EXPECT_FALSE(ray_cast({0.0, 0.0}, 0.0, 10.0, Circle{{2.0, 1.001}, 1.0}));
  // A ray along a polygon's edge line meets the nearer corner.
  const auto along = ray_cast({-1.0, 0.0}, 0.0, 10.0, kSquare);
  ASSERT_TRUE(along);
  EXPECT_DOUBLE_EQ(*along, 1.0);
  EXPECT_FALSE(ray_cast({-1.0, 1.001}, 0.0, 10.0, kSquare));
}

TEST(Geometry, RayStartingInsideAShapeHitsAtZero) {
  EXPECT_EQ(ray_cast({0.5, 0.5}, 1.0, 10.0, kSquare), std::optional<double>(0.0));
  EXPECT_EQ(ray_cast({0.1, 0.0}, 2.0, 10.0, Circle{{0.0, 0.0}, 1.0}), std::optional<double>(0.0));
  const std::variant<Circle, Polygon> shape = kSquare;
  EXPECT_EQ(ray_cast({0.5, 0.5}, 0.0, 10.0, shape), std::optional<double>(0.0));
}

}  // namespace
}  // namespace veer::sim
