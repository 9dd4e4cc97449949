// Scan matching recovers known offsets on synthetic scans of a synthetic room, through the
// whole HectorSlam pipeline (coarse to fine), with and without odometry.
#include <gtest/gtest.h>

#include <cmath>

#include "test_world.hpp"
#include "veer_slam/hector_slam.hpp"
#include "veer_slam/scan_matcher.hpp"

namespace veer::slam {
namespace {

using test::Room;

TEST(ScanMatcher, RecoversAKnownOffset) {
  const Room room;
  HectorSlamConfig c;
  HectorSlam slam(c);
  const Pose2D start{0.0, 0.0, 0.0};
  slam.process(room.scan(start), start);
  // The true pose moved by (0.25, -0.15, 0.12); the guess says it did not move.
  const Pose2D truth{0.25, -0.15, 0.12};
  const auto points = slam.scan_points(room.scan(truth));
  Pose2D estimate = start;
  for (int l = c.levels - 1; l >= 0; --l) {
    estimate = match_scan(slam.levels()[l], points, estimate, 20).pose;
  }
  EXPECT_NEAR(estimate.x, truth.x, 0.02);
  EXPECT_NEAR(estimate.y, truth.y, 0.02);
  EXPECT_NEAR(estimate.theta, truth.theta, 0.01);
  // The finest level alone from the same guess falls short: coarse to fine matters.
  const Pose2D fine_only = match_scan(slam.levels()[0], points, start, 20).pose;
  EXPECT_GT(fine_only.between(truth).norm(), 0.05);
}

TEST(HectorSlam, TracksAPathWithoutOdometry) {
  const Room room;
  HectorSlam slam(HectorSlamConfig{});
  double worst = 0.0;
  for (int i = 0; i <= 40; ++i) {
    const Pose2D truth{0.05 * i, 0.02 * i, 0.01 * i};
    const SlamStep s = slam.process(room.scan(truth), std::nullopt);
    EXPECT_TRUE(s.warning.empty()) << s.warning;
    worst = std::max(worst, s.pose.between(truth).norm());
  }
  EXPECT_LT(worst, 0.04);  // 2 m of travel; untracked it would be metres
}

TEST(HectorSlam, OdometryIsTheInitialGuess) {
  const Room room;
  HectorSlam slam(HectorSlamConfig{});
  // Steps of 0.4 m and 0.2 rad: too far for matching alone, easy from noisy odometry.
  Pose2D truth{0, 0, 0};
  slam.process(room.scan(truth), truth);
  for (int i = 0; i < 8; ++i) {
    truth = truth * Pose2D{0.4, 0.0, 0.2};
    const Pose2D odom = truth * Pose2D{0.05, -0.04, 0.03};  // odometry error
    const SlamStep s = slam.process(room.scan(truth), odom);
    EXPECT_TRUE(s.odometry_used);
    EXPECT_TRUE(s.matched) << s.warning;
    EXPECT_LT(s.pose.between(truth).norm(), 0.04) << i;
    EXPECT_LT(std::abs(s.pose.between(truth).theta), 0.02) << i;
  }
}

TEST(HectorSlam, MapUpdatesOnlyPastThresholds) {
  const Room room;
  HectorSlamConfig c;
  c.map_update_distance = 0.3;
  c.map_update_angle = 0.3;
  HectorSlam slam(c);
  const Pose2D p{0, 0, 0};
  EXPECT_TRUE(slam.process(room.scan(p), p).map_updated);  // the first scan starts the map
  EXPECT_FALSE(slam.process(room.scan({0.1, 0, 0}), Pose2D{0.1, 0, 0}).map_updated);
  EXPECT_FALSE(slam.process(room.scan({0.2, 0, 0.1}), Pose2D{0.2, 0, 0.1}).map_updated);
  EXPECT_TRUE(slam.process(room.scan({0.35, 0, 0.1}), Pose2D{0.35, 0, 0.1}).map_updated);
  EXPECT_EQ(slam.map_updates(), 2u);
}

TEST(HectorSlam, TooFewBeamsAndOdometryJumpsAreNamed) {
  const Room room;
  HectorSlam slam(HectorSlamConfig{});
  slam.process(room.scan({0, 0, 0}), Pose2D{0, 0, 0});
  LaserScan2D sparse = room.scan({0.05, 0, 0});
  for (std::size_t i = 10; i < sparse.ranges.size(); ++i) sparse.ranges[i] = NAN;
  const SlamStep s = slam.process(sparse, Pose2D{0.05, 0, 0});
  EXPECT_FALSE(s.matched);
  EXPECT_FALSE(s.map_updated);
  EXPECT_NE(s.warning.find("usable beams"), std::string::npos) << s.warning;
  EXPECT_NEAR(s.pose.x, 0.05, 1e-9);  // odometry carried the pose
  // A 10 m odometry jump is ignored: the pose stays where matching puts it.
  const SlamStep j = slam.process(room.scan({0.1, 0, 0}), Pose2D{10.1, 0, 0});
  EXPECT_NE(j.warning.find("odometry jump"), std::string::npos) << j.warning;
  EXPECT_FALSE(j.odometry_used);
  EXPECT_NEAR(j.pose.x, 0.1, 0.03);
}

TEST(HectorSlam, OccupancyMapShowsTheWalls) {
  const Room room;
  HectorSlam slam(HectorSlamConfig{});
  for (int i = 0; i < 6; ++i) {
    const Pose2D p{0.1 * i, 0.0, 0.3 * i};
    slam.process(room.scan(p), p);
  }
  const auto map = slam.occupancy_map();
  int mx, my, wall = -1;
  for (double x = room.half_x - 0.05; x <= room.half_x + 0.05; x += 0.01) {
    map.world_to_cell(x, 0.3, mx, my);  // across the right wall
    if (map.inside(mx, my)) wall = std::max(wall, static_cast<int>(map.at(mx, my)));
  }
  EXPECT_GT(wall, 65);
  map.world_to_cell(1.0, 0.3, mx, my);  // inside the room
  EXPECT_LT(map.at(mx, my), 25);
  EXPECT_GE(map.at(mx, my), 0);
}

}  // namespace
}  // namespace veer::slam
