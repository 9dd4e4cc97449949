#include "veer_sim/odometry.hpp"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "veer_sim/robot.hpp"

namespace veer::sim {
namespace {

double stddev(const std::vector<double>& xs) {
  double mean = 0.0;
  for (double x : xs) mean += x;
  mean /= xs.size();
  double sum = 0.0;
  for (double x : xs) sum += (x - mean) * (x - mean);
  return std::sqrt(sum / (xs.size() - 1));
}

TEST(Odometry, StartsAtTheIdentity) {
  OdometryModel odom;
  EXPECT_DOUBLE_EQ(odom.pose().x, 0.0);
  EXPECT_DOUBLE_EQ(odom.pose().y, 0.0);
  EXPECT_DOUBLE_EQ(odom.pose().yaw, 0.0);
}

TEST(Odometry, ZeroNoiseEqualsTheTrueMotion) {
  DiffDriveRobot robot(RobotConfig::paper());
  OdometryModel odom;
  std::mt19937_64 rng(7);
  const double dt = 0.02;
  double t = 0.0;
  for (int i = 0; i < 500; ++i) {
    robot.set_command(0.5, std::sin(0.01 * i), t);
    robot.step(dt, t);
    odom.update(robot.v(), robot.w(), dt, rng);
    t += dt;
  }
  EXPECT_NEAR(odom.pose().x, robot.pose().x, 1e-12);
  EXPECT_NEAR(odom.pose().y, robot.pose().y, 1e-12);
  EXPECT_NEAR(odom.pose().yaw, robot.pose().yaw, 1e-12);
  EXPECT_DOUBLE_EQ(odom.v(), robot.v());
  EXPECT_DOUBLE_EQ(odom.w(), robot.w());
}

// 100 steps of 0.1 s with per-step noise of stddev sigma * |true| sum to an end spread of
// sigma * |true| * 0.1 * sqrt(100).
TEST(Odometry, TranslationSpreadMatchesTheConfiguredStddev) {
  std::vector<double> xs;
  for (int seed = 0; seed < 200; ++seed) {
    OdometryModel odom({0.1, 0.0, 0.0});
    std::mt19937_64 rng(seed);
    for (int i = 0; i < 100; ++i) odom.update(1.0, 0.0, 0.1, rng);
    xs.push_back(odom.pose().x);
    EXPECT_DOUBLE_EQ(odom.pose().yaw, 0.0);
  }
  const double expected = 0.1 * 1.0 * 0.1 * 10.0;
  EXPECT_GT(stddev(xs), 0.8 * expected);
  EXPECT_LT(stddev(xs), 1.2 * expected);
}

TEST(Odometry, RotationSpreadMatchesTheConfiguredStddev) {
  std::vector<double> yaws;
  for (int seed = 0; seed < 200; ++seed) {
    OdometryModel odom({0.0, 0.1, 0.0});
    std::mt19937_64 rng(1000 + seed);
    for (int i = 0; i < 100; ++i) odom.update(0.0, 0.5, 0.1, rng);
    // The true end yaw is 5 rad; unwrap the measured one about it.
    yaws.push_back(std::remainder(odom.pose().yaw - 5.0, 2.0 * 3.14159265358979323846));
  }
  const double expected = 0.1 * 0.5 * 0.1 * 10.0;
  EXPECT_GT(stddev(yaws), 0.8 * expected);
  EXPECT_LT(stddev(yaws), 1.2 * expected);
}

TEST(Odometry, SlipShortensTheMeasuredDistance) {
  OdometryModel odom({0.0, 0.0, 0.02});
  std::mt19937_64 rng(3);
  for (int i = 0; i < 1000; ++i) odom.update(1.0, 0.0, 0.01, rng);
  EXPECT_NEAR(odom.distance(), 10.0 * 0.98, 1e-9);
  EXPECT_NEAR(odom.pose().x, 10.0 * 0.98, 1e-9);
  EXPECT_NEAR(odom.v(), 0.98, 1e-12);
}

TEST(Odometry, ResetReturnsToTheIdentity) {
  OdometryModel odom;
  std::mt19937_64 rng(1);
  odom.update(1.0, 1.0, 1.0, rng);
  odom.reset();
  EXPECT_DOUBLE_EQ(odom.pose().x, 0.0);
  EXPECT_DOUBLE_EQ(odom.distance(), 0.0);
}

}  // namespace
}  // namespace veer::sim
