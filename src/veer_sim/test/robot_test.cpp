#include "veer_sim/robot.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace veer::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Steps the robot for `duration` seconds with the command repeated every step, as a
// controller at 1/dt Hz would send it.
void drive(DiffDriveRobot& robot, double v, double w, double& t, double duration, double dt) {
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int i = 0; i < steps; ++i) {
    robot.set_command(v, w, t);
    robot.step(dt, t);
    t += dt;
  }
}

TEST(Robot, CommandsBeyondTheLimitsAreClipped) {
  DiffDriveRobot robot(RobotConfig::paper());
  EXPECT_TRUE(robot.set_command(5.0, 3.0, 0.0));
  EXPECT_DOUBLE_EQ(robot.command_v(), 0.6);
  EXPECT_DOUBLE_EQ(robot.command_w(), 1.0);
  EXPECT_TRUE(robot.set_command(-5.0, -3.0, 0.0));
  EXPECT_DOUBLE_EQ(robot.command_v(), -0.2);
  EXPECT_DOUBLE_EQ(robot.command_w(), -1.0);
}

TEST(Robot, ClippedCommandLimitsTheActualVelocity) {
  DiffDriveRobot robot(RobotConfig::paper());
  double t = 0.0;
  drive(robot, 2.0, 5.0, t, 4.0, 0.01);
  EXPECT_NEAR(robot.v(), 0.6, 1e-12);
  EXPECT_NEAR(robot.w(), 1.0, 1e-12);
}

TEST(Robot, PaperRobotRampsToTopSpeedInTwoSeconds) {
  DiffDriveRobot robot(RobotConfig::paper());
  double t = 0.0;
  drive(robot, 0.6, 0.0, t, 1.0, 0.01);
  EXPECT_NEAR(robot.v(), 0.3, 1e-9);
  drive(robot, 0.6, 0.0, t, 0.99, 0.01);
  EXPECT_LT(robot.v(), 0.6);
  drive(robot, 0.6, 0.0, t, 0.01, 0.01);
  EXPECT_NEAR(robot.v(), 0.6, 1e-9);
  drive(robot, 0.6, 0.0, t, 1.0, 0.01);
  EXPECT_NEAR(robot.v(), 0.6, 1e-12);
}

TEST(Robot, TurnRateRampsAtItsAccelerationLimit) {
  DiffDriveRobot robot(RobotConfig::paper());
  double t = 0.0;
  drive(robot, 0.0, -1.0, t, 0.5, 0.01);
  EXPECT_NEAR(robot.w(), -0.5, 1e-9);
}

TEST(Robot, BrakesAtTheDecelerationLimitAfterTheCommandTimeout) {
  RobotConfig config = RobotConfig::paper();
  config.max_dec_v = 0.6;  // Differs from max_acc_v so the test sees which one is used.
  DiffDriveRobot robot(config);
  robot.reset({}, 0.6, 0.0, 0.0);
  const double dt = 0.01;
  // The last command is at t = 0; the steps starting at t = 0 ... 0.5 still follow it.
  int i = 0;
  for (; i <= 50; ++i) robot.step(dt, i * dt);
  EXPECT_NEAR(robot.v(), 0.6, 1e-12);
  // From t = 0.51 it brakes at 0.6 m/s^2: 0.3 m/s after 50 steps, zero after 100 and on.
  for (; i <= 100; ++i) robot.step(dt, i * dt);
  EXPECT_NEAR(robot.v(), 0.3, 1e-9);
  for (; i <= 250; ++i) robot.step(dt, i * dt);
  EXPECT_DOUBLE_EQ(robot.v(), 0.0);
  EXPECT_DOUBLE_EQ(robot.w(), 0.0);
}

TEST(Robot, SlowingDownUsesTheDecelerationLimit) {
  RobotConfig config = RobotConfig::paper();
  config.max_dec_v = 0.6;
  DiffDriveRobot robot(config);
  robot.reset({}, 0.6, 0.0, 0.0);
  double t = 0.0;
  drive(robot, 0.0, 0.0, t, 0.5, 0.01);
  EXPECT_NEAR(robot.v(), 0.3, 1e-9);
}

TEST(Robot, FullCircleReturnsToTheStart) {
  RobotConfig config = RobotConfig::paper();
  config.max_w = 1.0;
  const Pose2D start{1.0, -2.0, 0.3};
  DiffDriveRobot robot(config, start);
  robot.reset(start, 0.5, 0.5, 0.0);
  const int steps = 4000;
  const double dt = 4.0 * kPi / steps;
  double t = 0.0;
  for (int i = 0; i < steps; ++i) {
    robot.set_command(0.5, 0.5, t);
    robot.step(dt, t);
    t += dt;
  }
  EXPECT_NEAR(robot.pose().x, start.x, 1e-6);
  EXPECT_NEAR(robot.pose().y, start.y, 1e-6);
  EXPECT_NEAR(std::remainder(robot.pose().yaw - start.yaw, 2.0 * kPi), 0.0, 1e-6);
}

TEST(Robot, HalfCircleEndsOnTheFarSide) {
  DiffDriveRobot robot(RobotConfig::paper());
  robot.reset({}, 0.5, 0.5, 0.0);
  // Radius 1 m about (0, 1): after pi / 0.5 s the robot is at (0, 2) facing -x.
  robot.step(kPi / 0.5, 0.0);
  EXPECT_NEAR(robot.pose().x, 0.0, 1e-12);
  EXPECT_NEAR(robot.pose().y, 2.0, 1e-12);
  EXPECT_NEAR(std::abs(robot.pose().yaw), kPi, 1e-12);
}

TEST(Robot, StraightLineWhenNotTurning) {
  DiffDriveRobot robot(RobotConfig::paper());
  robot.reset({0.0, 0.0, kPi / 2.0}, 0.5, 0.0, 0.0);
  robot.step(0.2, 0.0);
  EXPECT_NEAR(robot.pose().x, 0.0, 1e-12);
  EXPECT_NEAR(robot.pose().y, 0.1, 1e-12);
}

TEST(Robot, NonFiniteCommandsAreIgnored) {
  DiffDriveRobot robot(RobotConfig::paper());
  ASSERT_TRUE(robot.set_command(0.4, 0.2, 0.0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(robot.set_command(nan, 0.0, 0.1));
  EXPECT_FALSE(robot.set_command(0.0, nan, 0.1));
  EXPECT_FALSE(robot.set_command(inf, 0.0, 0.1));
  EXPECT_DOUBLE_EQ(robot.command_v(), 0.4);
  EXPECT_DOUBLE_EQ(robot.command_w(), 0.2);
  EXPECT_DOUBLE_EQ(robot.last_command_time(), 0.0);
  robot.step(0.1, 0.1);
  EXPECT_TRUE(std::isfinite(robot.pose().x));
  EXPECT_TRUE(std::isfinite(robot.v()));
}

TEST(RobotConfig, FootprintAtRotatesAndTranslates) {
  const RobotConfig config = RobotConfig::paper();
  const Polygon p = config.footprint_at({2.0, 1.0, kPi / 2.0});
  ASSERT_EQ(p.points.size(), 4u);
  // The corner at (+0.25, +0.2) in base_link turns to (-0.2, +0.25) and moves by (2, 1).
  bool found = false;
  for (const auto& q : p.points) {
    if (std::abs(q.x() - 1.8) < 1e-12 && std::abs(q.y() - 1.25) < 1e-12) found = true;
    EXPECT_NEAR(std::abs(q.x() - 2.0), 0.2, 1e-12);
    EXPECT_NEAR(std::abs(q.y() - 1.0), 0.25, 1e-12);
  }
  EXPECT_TRUE(found);
}

TEST(RobotConfig, CircleFootprintIsASixteenGon) {
  RobotConfig config = RobotConfig::paper();
  config.footprint = Circle{{0.1, 0.0}, 0.3};
  config.validate();
  const Polygon p = config.footprint_at({1.0, 0.0, kPi});
  ASSERT_EQ(p.points.size(), 16u);
  for (const auto& q : p.points) EXPECT_NEAR((q - Eigen::Vector2d(0.9, 0.0)).norm(), 0.3, 1e-12);
}

TEST(RobotConfig, NamedSetsValidate) {
  EXPECT_NO_THROW(RobotConfig::paper().validate());
  EXPECT_NO_THROW(RobotConfig::barn().validate());
  EXPECT_DOUBLE_EQ(RobotConfig::barn().max_v, 2.0);
  EXPECT_DOUBLE_EQ(RobotConfig::paper().cmd_timeout_s, 0.5);
}

// Expects validate() to throw with `field` in the message.
void expect_rejects(const RobotConfig& config, const std::string& field) {
  try {
    config.validate();
    ADD_FAILURE() << "no error for " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(RobotConfig, ValidationErrorsNameTheField) {
  const RobotConfig good = RobotConfig::paper();
  RobotConfig c = good;
  c.max_v = 0.0;
  expect_rejects(c, "max_v");
  c = good;
  c.min_v = 0.1;
  expect_rejects(c, "min_v");
  c = good;
  c.max_w = -1.0;
  expect_rejects(c, "max_w");
  c = good;
  c.max_acc_v = 0.0;
  expect_rejects(c, "max_acc_v");
  c = good;
  c.max_dec_v = std::numeric_limits<double>::quiet_NaN();
  expect_rejects(c, "max_dec_v");
  c = good;
  c.max_acc_w = std::numeric_limits<double>::infinity();
  expect_rejects(c, "max_acc_w");
  c = good;
  c.cmd_timeout_s = 0.0;
  expect_rejects(c, "cmd_timeout_s");
  c = good;
  c.footprint = Polygon{{{0.0, 0.0}, {1.0, 0.0}}};
  expect_rejects(c, "footprint");
  c = good;
  c.footprint = Circle{{0.0, 0.0}, 0.0};
  expect_rejects(c, "footprint.radius");
  EXPECT_THROW(DiffDriveRobot{c}, std::invalid_argument);
}

}  // namespace
}  // namespace veer::sim
