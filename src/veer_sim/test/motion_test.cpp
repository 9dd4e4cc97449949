#include "veer_sim/motion.hpp"

#include <gtest/gtest.h>

namespace veer::sim {
namespace {

// A 4 m path (0,0) -> (4,0) -> (4,3) at 1 m/s starting at t = 2 s; Loop adds 5 m back home.
DynamicObstacle obstacle(DynamicObstacle::Mode mode) {
  DynamicObstacle o;
  o.shape = DynamicObstacle::Shape::Circle;
  o.radius = 0.2;
  o.speed = 1.0;
  o.waypoints = {{0.0, 0.0}, {4.0, 0.0}, {4.0, 3.0}};
  o.mode = mode;
  o.start_time_s = 2.0;
  return o;
}

void expect_at(const DynamicObstacle& o, double t, double x, double y) {
  const Eigen::Vector2d p = dynamic_obstacle_center(o, t);
  EXPECT_NEAR(p.x(), x, 1e-9) << "t = " << t;
  EXPECT_NEAR(p.y(), y, 1e-9) << "t = " << t;
}

TEST(Motion, OnceWaitsThenStopsAtTheLastWaypoint) {
  const auto o = obstacle(DynamicObstacle::Mode::Once);
  expect_at(o, 0.0, 0.0, 0.0);
  expect_at(o, 2.0, 0.0, 0.0);
  expect_at(o, 3.5, 1.5, 0.0);
  expect_at(o, 7.0, 4.0, 1.0);
  expect_at(o, 9.0, 4.0, 3.0);
  expect_at(o, 100.0, 4.0, 3.0);
}

TEST(Motion, LoopGoesBackToTheFirstWaypointAndOn) {
  const auto o = obstacle(DynamicObstacle::Mode::Loop);  // Cycle 4 + 3 + 5 = 12 m.
  expect_at(o, 1.0, 0.0, 0.0);
  expect_at(o, 9.0, 4.0, 3.0);
  expect_at(o, 11.5, 2.0, 1.5);  // Half way along the closing edge.
  expect_at(o, 14.0, 0.0, 0.0);
  expect_at(o, 15.0, 1.0, 0.0);
}

TEST(Motion, PingPongGoesBackAndForth) {
  const auto o = obstacle(DynamicObstacle::Mode::PingPong);  // 7 m each way.
  expect_at(o, 8.0, 4.0, 2.0);
  expect_at(o, 9.0, 4.0, 3.0);
  expect_at(o, 10.0, 4.0, 2.0);
  expect_at(o, 13.0, 3.0, 0.0);
  expect_at(o, 16.0, 0.0, 0.0);
  expect_at(o, 17.0, 1.0, 0.0);
}

TEST(Motion, ShapeFollowsTheCentre) {
  DynamicObstacle o = obstacle(DynamicObstacle::Mode::Once);
  o.shape = DynamicObstacle::Shape::Rectangle;
  o.width = 0.5;
  o.height = 0.5;
  const auto shape = o.shape_at({1.0, 1.0});
  ASSERT_TRUE(std::holds_alternative<Polygon>(shape));
  EXPECT_NEAR(std::get<Polygon>(shape).points[0].x(), 0.75, 1e-12);
  EXPECT_NEAR(std::get<Polygon>(shape).points[2].y(), 1.25, 1e-12);
}

}  // namespace
}  // namespace veer::sim
