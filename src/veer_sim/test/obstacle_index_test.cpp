// The obstacle index agrees with brute force over all shapes.
#include "veer_sim/obstacle_index.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "veer_sim/geometry.hpp"
#include "veer_sim/world_loader.hpp"

namespace veer::sim {
namespace {

const std::filesystem::path kBarn = std::filesystem::path(VEER_SHARED_DATA_DIR) / "barn/barn_000.yaml";

std::vector<Shape> all_shapes(const ObstacleIndex& index) {
  std::vector<Shape> shapes = index.static_shapes();
  shapes.insert(shapes.end(), index.moving_shapes().begin(), index.moving_shapes().end());
  return shapes;
}

std::optional<double> brute_ray(const std::vector<Shape>& shapes, const Eigen::Vector2d& o,
                                double angle, double max_range) {
  std::optional<double> best;
  for (const auto& s : shapes) {
    const auto t = ray_cast(o, angle, max_range, s);
    if (t && (!best || *t < *best)) best = t;
  }
  return best;
}

double brute_clearance(const std::vector<Shape>& shapes, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& s : shapes) best = std::min(best, distance(p, s));
  return best;
}

bool brute_intersects(const std::vector<Shape>& shapes, const Polygon& footprint) {
  for (const auto& s : shapes) {
    if (intersects(footprint, s)) return true;
  }
  return false;
}

World barn_or_skip() {
  return load_world(kBarn.string());
}

TEST(ObstacleIndex, RejectsBadCellSize) {
  EXPECT_THROW(ObstacleIndex(std::vector<Shape>{}, 0.0), std::invalid_argument);
}

TEST(ObstacleIndex, EmptyIndexMissesEverything) {
  ObstacleIndex index(std::vector<Shape>{});
  EXPECT_FALSE(index.ray_cast({0, 0}, 0.3, 10.0));
  EXPECT_FALSE(index.intersects(make_box(0, 0, 1, 1)));
  EXPECT_TRUE(std::isinf(index.clearance({0, 0})));
}

TEST(ObstacleIndex, RayToWallAndCircle) {
  ObstacleIndex index({make_box(10.0, 0.0, 10.1, 6.0), Circle{{3.0, 5.0}, 0.5}});
  ASSERT_TRUE(index.ray_cast({1, 3}, 0.0, 20.0));
  EXPECT_NEAR(*index.ray_cast({1, 3}, 0.0, 20.0), 9.0, 1e-12);
  EXPECT_NEAR(*index.ray_cast({3, 1}, M_PI / 2, 20.0), 3.5, 1e-12);
  EXPECT_FALSE(index.ray_cast({1, 3}, 0.0, 8.9));
  EXPECT_FALSE(index.ray_cast({1, 3}, M_PI, 20.0));
  // A ray from far outside the grid still finds the wall.
  EXPECT_NEAR(*index.ray_cast({-50, 3}, 0.0, 100.0), 60.0, 1e-9);
}

TEST(ObstacleIndex, MovingObstaclesAtTimeT) {
  World world;
  DynamicObstacle d;
  d.shape = DynamicObstacle::Shape::Circle;
  d.radius = 0.25;
  d.speed = 1.0;
  d.waypoints = {{5.0, 0.0}, {5.0, 10.0}};
  world.dynamic_obstacles.push_back(d);
  world.obstacles.push_back({Circle{{20.0, 20.0}, 0.1}, 0});
  ObstacleIndex index(world);
  index.set_moving(world, 3.0);  // The circle is at (5, 3).
  ASSERT_TRUE(index.ray_cast({0, 3}, 0.0, 10.0));
  EXPECT_NEAR(*index.ray_cast({0, 3}, 0.0, 10.0), 4.75, 1e-9);
  EXPECT_FALSE(index.ray_cast({0, 0}, 0.0, 10.0));
  EXPECT_TRUE(index.intersects(make_box(4.9, 2.9, 5.1, 3.1)));
  EXPECT_NEAR(index.clearance({5.0, 4.0}), 0.75, 1e-9);
  index.set_moving(world, 0.0);
  EXPECT_NEAR(*index.ray_cast({0, 0}, 0.0, 10.0), 4.75, 1e-9);
}

TEST(ObstacleIndex, PolygonIntersection) {
  const Polygon a = make_box(0, 0, 1, 1);
  EXPECT_TRUE(intersects(a, make_box(0.5, 0.5, 2, 2)));        // Overlapping corners.
  EXPECT_TRUE(intersects(a, make_box(0.2, 0.2, 0.4, 0.4)));    // Inside.
  EXPECT_TRUE(intersects(a, make_box(-1, -1, 2, 2)));          // Around.
  EXPECT_TRUE(intersects(a, make_box(1, 0, 2, 1)));            // Touching edges.
  EXPECT_TRUE(intersects(a, make_box(0.4, -1, 0.6, 2)));       // Crossing, no corner inside.
  EXPECT_FALSE(intersects(a, make_box(1.01, 0, 2, 1)));
  EXPECT_TRUE(intersects(a, Circle{{1.5, 0.5}, 0.5}));
  EXPECT_FALSE(intersects(a, Circle{{1.6, 0.5}, 0.5}));
}

TEST(ObstacleIndex, RaysAgreeWithBruteForceOnBarn) {
  if (!std::filesystem::exists(kBarn)) GTEST_SKIP() << "no " << kBarn;
  const World world = barn_or_skip();
  for (double cell : {0.5, 0.13, 2.0}) {
    ObstacleIndex index(world, cell);
    const auto shapes = all_shapes(index);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> x(-6.0, 2.0), y(-2.0, 17.0), a(-M_PI, M_PI);
    for (int i = 0; i < 5000; ++i) {
      const Eigen::Vector2d o(x(rng), y(rng));
      const double angle = a(rng);
      const auto expected = brute_ray(shapes, o, angle, 35.0);
      const auto got = index.ray_cast(o, angle, 35.0);
      ASSERT_EQ(expected.has_value(), got.has_value()) << "ray " << i << " cell " << cell;
      if (expected) {
        ASSERT_NEAR(*expected, *got, 1e-12) << "ray " << i << " cell " << cell;
      }
    }
  }
}

TEST(ObstacleIndex, ClearanceAndIntersectsAgreeWithBruteForceOnBarn) {
  if (!std::filesystem::exists(kBarn)) GTEST_SKIP() << "no " << kBarn;
  const World world = barn_or_skip();
  ObstacleIndex index(world);
  index.set_moving_shapes({Circle{{-2.0, 8.0}, 0.3}});
  const auto shapes = all_shapes(index);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(-12.0, 8.0), y(-6.0, 21.0), a(-M_PI, M_PI);
  int hits = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector2d p(x(rng), y(rng));
    ASSERT_NEAR(index.clearance(p), brute_clearance(shapes, p), 1e-12) << "point " << i;
    const Polygon footprint = make_rectangle(p, 0.508, 0.430, a(rng));
    const bool expected = brute_intersects(shapes, footprint);
    ASSERT_EQ(index.intersects(footprint), expected) << "footprint " << i;
    hits += expected;
  }
  EXPECT_GT(hits, 100);  // The test exercises both outcomes.
  EXPECT_LT(hits, 2900);
}

TEST(ObstacleIndex, FootprintClearanceAgreesWithBruteForceOnBarn) {
  if (!std::filesystem::exists(kBarn)) GTEST_SKIP() << "no " << kBarn;
  const World world = barn_or_skip();
  ObstacleIndex index(world);
  index.set_moving_shapes({Circle{{-2.0, 8.0}, 0.3}});
  const auto shapes = all_shapes(index);
  std::mt19937_64 rng(12);
  // Points inside and well outside the grid.
  std::uniform_real_distribution<double> x(-20.0, 15.0), y(-15.0, 30.0), a(-M_PI, M_PI);
  int touching = 0;
  for (int i = 0; i < 2000; ++i) {
    const Polygon footprint = make_rectangle({x(rng), y(rng)}, 0.5, 0.4, a(rng));
    double expected = std::numeric_limits<double>::infinity();
    for (const auto& s : shapes) expected = std::min(expected, distance(footprint, s));
    ASSERT_NEAR(index.clearance(footprint), expected, 1e-12) << "footprint " << i;
    touching += expected == 0.0;
  }
  EXPECT_GT(touching, 20);
}

TEST(PolygonDistance, MatchesTheClosedForm) {
  const Polygon box = make_box(0.0, 0.0, 1.0, 1.0);
  // Apart along x, at a corner's diagonal, overlapping, and crossing without a corner inside.
  EXPECT_DOUBLE_EQ(distance(box, Shape{make_box(3.0, 0.2, 4.0, 0.8)}), 2.0);
  EXPECT_DOUBLE_EQ(distance(box, Shape{make_box(4.0, 5.0, 5.0, 6.0)}), 5.0);
  EXPECT_DOUBLE_EQ(distance(box, Shape{make_box(0.5, 0.5, 2.0, 2.0)}), 0.0);
  EXPECT_DOUBLE_EQ(distance(box, Shape{make_box(-1.0, 0.4, 2.0, 0.6)}), 0.0);
  EXPECT_DOUBLE_EQ(distance(box, Shape{Circle{{3.0, 0.5}, 0.5}}), 1.5);
  EXPECT_DOUBLE_EQ(distance(box, Shape{Circle{{0.5, 0.5}, 0.1}}), 0.0);
}

TEST(ObstacleIndex, ContactNamesTheShape) {
  ObstacleIndex index({Shape{make_box(0.0, 0.0, 1.0, 1.0)}, Shape{Circle{{5.0, 5.0}, 1.0}}});
  index.set_moving_shapes({Circle{{10.0, 10.0}, 0.5}});
  const auto c = index.contact(make_rectangle({5.0, 6.1}, 0.4, 0.4, 0.0));
  ASSERT_TRUE(c.has_value());
  EXPECT_FALSE(c->moving);
  EXPECT_EQ(c->index, 1);
  const auto m = index.contact(make_rectangle({10.0, 10.6}, 0.4, 0.4, 0.0));
  ASSERT_TRUE(m.has_value());
  EXPECT_TRUE(m->moving);
  EXPECT_EQ(m->index, 0);
  EXPECT_FALSE(index.contact(make_rectangle({3.0, 3.0}, 0.4, 0.4, 0.0)).has_value());
}

}  // namespace
}  // namespace veer::sim
