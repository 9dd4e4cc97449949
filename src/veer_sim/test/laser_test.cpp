// The laser model: exact ranges, field of view, REP 117 readings, noise and validation.
#include "veer_sim/laser.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <filesystem>

#include <gtest/gtest.h>

#include "veer_sim/world_loader.hpp"

namespace veer::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A single forward beam with no noise.
LaserConfig one_beam(double range_min = 0.1, double range_max = 30.0) {
  LaserConfig c;
  c.beams = 1;
  c.angle_min = 0.0;
  c.angle_max = 0.1;
  c.range_min = range_min;
  c.range_max = range_max;
  return c;
}

// A wall whose near face is x = 10, and a circle of radius 0.5 at (3, 6).
ObstacleIndex test_world() {
  return ObstacleIndex({make_box(10.0, -20.0, 10.1, 20.0), Circle{{3.0, 6.0}, 0.5}});
}

TEST(LaserConfig, Profiles) {
  const LaserConfig nav = LaserConfig::sick_nav245();
  EXPECT_EQ(nav.beams, 1440);
  EXPECT_DOUBLE_EQ(nav.angle_min, -M_PI);
  EXPECT_NEAR(nav.angle_increment(), 0.25 * kDeg, 1e-15);
  EXPECT_NEAR(nav.angle_max, -M_PI + 1439 * 0.25 * kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(nav.range_min, 0.5);
  EXPECT_DOUBLE_EQ(nav.range_max, 35.0);
  EXPECT_DOUBLE_EQ(nav.rate_hz, 25.0);
  EXPECT_NO_THROW(nav.validate());
  const LaserConfig barn = LaserConfig::barn();
  EXPECT_EQ(barn.beams, 720);
  EXPECT_NEAR(barn.angle_max - barn.angle_min, 270 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(barn.range_min, 0.1);
  EXPECT_DOUBLE_EQ(barn.range_max, 30.0);
  EXPECT_NO_THROW(barn.validate());
}

TEST(LaserConfig, ValidationNamesTheField) {
  auto expect_bad = [](LaserConfig c, const std::string& field) {
    try {
      c.validate();
      ADD_FAILURE() << "no error for " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  LaserConfig c = LaserConfig::barn();
  c.beams = 0;
  expect_bad(c, "beams");
  c = LaserConfig::barn();
  c.angle_max = c.angle_min;
  expect_bad(c, "angle_max");
  c = LaserConfig::barn();
  c.range_min = -0.1;
  expect_bad(c, "range_min");
  c = LaserConfig::barn();
  c.range_max = c.range_min;
  expect_bad(c, "range_max");
  c = LaserConfig::barn();
  c.rate_hz = 0.0;
  expect_bad(c, "rate_hz");
  c = LaserConfig::barn();
  c.noise_stddev = -0.01;
  expect_bad(c, "noise_stddev");
  c = LaserConfig::barn();
  c.dropout_probability = 1.5;
  expect_bad(c, "dropout_probability");
  c.dropout_probability = -0.1;
  expect_bad(c, "dropout_probability");
  EXPECT_THROW(LaserModel{c}, std::invalid_argument);
}

TEST(LaserModel, ExactRangeToWallWithMountOffset) {
  LaserConfig c = one_beam();
  c.mount = {0.2, 0.0, 0.0};
  std::mt19937_64 rng(1);
  const Scan s = LaserModel(c).scan(test_world(), {1.0, 3.0, 0.0}, rng);
  ASSERT_EQ(s.ranges.size(), 1u);
  EXPECT_NEAR(s.ranges[0], 9.0 - 0.2, 1e-5);
}

TEST(LaserModel, ExactRangeToCircleThroughMountYaw) {
  // The laser is turned a quarter left on the robot, so its forward beam points at +y.
  LaserConfig c = one_beam();
  c.mount = {0.0, 0.0, M_PI / 2};
  std::mt19937_64 rng(1);
  const Scan s = LaserModel(c).scan(test_world(), {3.0, 1.0, 0.0}, rng);
  EXPECT_NEAR(s.ranges[0], 4.5, 1e-5);
  // The same beam with the robot itself turned, and the mount offset turned with it.
  c.mount = {1.0, 0.0, 0.0};
  const Scan t = LaserModel(c).scan(test_world(), {3.0, 1.0, M_PI / 2}, rng);
  EXPECT_NEAR(t.ranges[0], 3.5, 1e-5);
}

TEST(LaserModel, FieldOfViewEdges) {
  LaserConfig c = LaserConfig::sick_nav245();
  c.noise_stddev = 0.0;
  std::mt19937_64 rng(1);
  const LaserModel laser(c);
  const Scan s = laser.scan(test_world(), {1.0, 3.0, 0.0}, rng);
  ASSERT_EQ(s.ranges.size(), 1440u);
  EXPECT_DOUBLE_EQ(s.angle_min, -M_PI);
  EXPECT_NEAR(s.angle_min + 1439 * s.angle_increment, c.angle_max, 1e-12);
  // Beam 720 points along +x at the wall; the first beam points back along -x and misses.
  EXPECT_NEAR(s.ranges[720], 9.0, 1e-5);
  EXPECT_TRUE(std::isinf(s.ranges[0]) && s.ranges[0] > 0);
  // The BARN laser looks 135 degrees each way: its edge beams are at +-135 degrees.
  LaserConfig b = LaserConfig::barn();
  b.noise_stddev = 0.0;
  const Scan bs = LaserModel(b).scan(test_world(), {1.0, 3.0, 0.0}, rng);
  ASSERT_EQ(bs.ranges.size(), 720u);
  EXPECT_NEAR(bs.angle_min, -135 * kDeg, 1e-12);
  EXPECT_NEAR(bs.angle_min + 719 * bs.angle_increment, 135 * kDeg, 1e-12);
  // With the robot facing -x, the wall at +x lies outside the 270-degree view except at
  // the edges, which still see it at 45 degrees off -x: 9 / cos(45 degrees).
  const Scan back = LaserModel(b).scan(test_world(), {1.0, 3.0, M_PI}, rng);
  EXPECT_NEAR(back.ranges[0], 9.0 / std::cos(45 * kDeg), 1e-4);
  EXPECT_NEAR(back.ranges[719], 9.0 / std::cos(45 * kDeg), 1e-4);
}

TEST(LaserModel, Rep117Readings) {
  std::mt19937_64 rng(1);
  // Beyond range_max: +inf.
  const Scan far = LaserModel(one_beam(0.1, 5.0)).scan(test_world(), {1.0, 3.0, 0.0}, rng);
  EXPECT_TRUE(std::isinf(far.ranges[0]) && far.ranges[0] > 0);
  // Nearer than range_min: -inf.
  const Scan near = LaserModel(one_beam(0.5, 5.0)).scan(test_world(), {9.8, 3.0, 0.0}, rng);
  EXPECT_TRUE(std::isinf(near.ranges[0]) && near.ranges[0] < 0);
  // Just within range_max is a reading.
  const Scan in = LaserModel(one_beam(0.1, 9.0)).scan(test_world(), {1.0, 3.0, 0.0}, rng);
  EXPECT_NEAR(in.ranges[0], 9.0, 1e-5);
  // Dropout probability 1: every beam is NaN.
  LaserConfig c = LaserConfig::sick_nav245();
  c.dropout_probability = 1.0;
  const Scan drop = LaserModel(c).scan(test_world(), {1.0, 3.0, 0.0}, rng);
  for (float r : drop.ranges) ASSERT_TRUE(std::isnan(r));
}

TEST(LaserModel, NoiseStatistics) {
  // A ring of wall around the robot so every beam hits, compared with a noise-free scan.
  ObstacleIndex box({make_box(-6, -6, 6, -5), make_box(-6, 5, 6, 6), make_box(-6, -6, -5, 6),
                     make_box(5, -6, 6, 6)});
  LaserConfig c = LaserConfig::sick_nav245();
  c.noise_stddev = 0.05;
  LaserConfig exact = c;
  exact.noise_stddev = 0.0;
  std::mt19937_64 rng(42);
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int k = 0; k < 20; ++k) {
    const Pose2D pose{0.3 * k / 20.0, -0.2, 0.1 * k};
    const Scan noisy = LaserModel(c).scan(box, pose, rng);
    const Scan truth = LaserModel(exact).scan(box, pose, rng);
    for (size_t i = 0; i < noisy.ranges.size(); ++i) {
      const double e = noisy.ranges[i] - truth.ranges[i];
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  const double mean = sum / n;
  const double stddev = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.002);
  EXPECT_NEAR(stddev, 0.05, 0.002);
}

TEST(LaserModel, SameSeedSameScan) {
  const LaserModel laser(LaserConfig::barn());
  std::mt19937_64 a(5), b(5);
  const Scan s = laser.scan(test_world(), {1.0, 3.0, 0.3}, a);
  const Scan t = laser.scan(test_world(), {1.0, 3.0, 0.3}, b);
  for (size_t i = 0; i < s.ranges.size(); ++i) {
    if (std::isnan(s.ranges[i])) EXPECT_TRUE(std::isnan(t.ranges[i]));
    else EXPECT_EQ(s.ranges[i], t.ranges[i]);
  }
}

TEST(LaserModel, ScanMatchesSingleRaysOnBarn) {
  const auto file = std::filesystem::path(VEER_SHARED_DATA_DIR) / "barn/barn_000.yaml";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no " << file;
  const ObstacleIndex index(load_world(file.string()));
  LaserConfig c = LaserConfig::sick_nav245();
  c.noise_stddev = 0.0;
  c.range_min = 0.0;
  c.mount = {0.1, -0.05, 0.2};
  const LaserModel laser(c);
  std::mt19937_64 rng(3);
  const Pose2D pose{-2.25, 8.0, 0.3};
  const Scan s = laser.scan(index, pose, rng);
  const Pose2D lp = laser.laser_pose(pose);
  for (int i = 0; i < c.beams; ++i) {
    const auto hit = index.ray_cast({lp.x, lp.y}, lp.yaw + s.angle_min + i * s.angle_increment,
                                    c.range_max);
    if (hit) {
      EXPECT_NEAR(s.ranges[i], *hit, 1e-5) << "beam " << i;
    } else {
      EXPECT_TRUE(std::isinf(s.ranges[i]) && s.ranges[i] > 0) << "beam " << i;
    }
  }
}

}  // namespace
}  // namespace veer::sim
