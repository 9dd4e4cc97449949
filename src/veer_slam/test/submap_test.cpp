// Submaps: a scan goes into the active submaps in the local frame; a finished submap is
// cropped to what its scans saw, packed and frozen; local SLAM's submaps overlap by half.
#include <gtest/gtest.h>

#include "test_world.hpp"
#include "veer_slam/local_slam.hpp"
#include "veer_slam/submap.hpp"

namespace veer::slam {
namespace {

using test::Room;

std::vector<Eigen::Vector2d> hits_at(const LocalSlam& slam, const LaserScan2D& scan, const Pose2D& p) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& q : slam.scan_points(scan)) {
    out.emplace_back(p.x + std::cos(p.theta) * q.x() - std::sin(p.theta) * q.y(),
                     p.y + std::sin(p.theta) * q.x() + std::cos(p.theta) * q.y());
  }
  return out;
}

TEST(Submap, FinishCropsToTheKnownCellsAndFreezes) {
  const Room room;
  const LocalSlam helper(LocalSlamConfig{});
  SubmapConfig c;
  c.size = 40.0;
  const Pose2D anchor{0.5, -0.2, 0.3};
  Submap submap(3, anchor, c);
  EXPECT_EQ(submap.id(), 3);
  EXPECT_EQ(submap.levels().size(), 4u);
  EXPECT_EQ(submap.finest().width(), 800);
  for (const Pose2D& p : {anchor, Pose2D{1.0, 0.0, 0.2}}) {
    submap.insert({p.x, p.y}, hits_at(helper, room.scan(p), p));
  }
  EXPECT_EQ(submap.num_scans(), 2);
  const Eigen::Vector2i wall = submap.finest().cell_of({4.0 - 0.01, 0.0});
  const double before = submap.finest().probability(wall.x(), wall.y());
  EXPECT_GT(before, 0.8);
  const std::size_t bytes_before = submap.memory_bytes();
  submap.finish();
  EXPECT_TRUE(submap.finished());
  EXPECT_EQ(submap.levels().size(), 2u);  // the two finest, what closures are refined on
  // The room is 8 m x 6 m: the finest level now covers about that, not 40 m x 40 m.
  EXPECT_LT(submap.finest().width(), 8.5 / 0.05);
  EXPECT_LT(submap.finest().height(), 6.5 / 0.05);
  EXPECT_LT(submap.memory_bytes(), bytes_before / 10);
  const Eigen::Vector2i moved = submap.finest().cell_of({4.0 - 0.01, 0.0});
  // Packed to a byte a cell: the same occupancy to within 0.008.
  EXPECT_TRUE(submap.finest().packed());
  EXPECT_NEAR(submap.finest().probability(moved.x(), moved.y()), before, 0.008);
  EXPECT_THROW(submap.insert({0.0, 0.0}, {}), std::logic_error);
}

TEST(LocalSlam, SubmapsTakeTwiceScansPerSubmapAndOverlapByHalf) {
  const Room room;
  LocalSlamConfig c;
  c.scans_per_submap = 5;
  c.submap.size = 30.0;
  c.insert_distance = 0.0;  // every scan is inserted
  LocalSlam slam(c);
  slam.set_initial_pose({-1.0, 0.0, 0.0});
  std::vector<std::shared_ptr<const Submap>> finished;
  int started = 0;
  for (int i = 0; i < 26; ++i) {
    const Pose2D truth{-1.0 + 0.05 * i, 0.02 * i, 0.01 * i};
    const LocalStep s = slam.process(room.scan(truth), truth);
    ASSERT_TRUE(s.inserted);
    EXPECT_LE(s.submaps.size(), 2u);
    if (s.new_submap) ++started;
    if (s.finished_submap) finished.push_back(s.finished_submap);
    EXPECT_LT(s.pose.between(truth).norm(), 0.05);
  }
  // Scans 1-10 in submap 0, 6-15 in 1, 11-20 in 2, 16-25 in 3, 21-26 in 4 and 26 in 5.
  EXPECT_EQ(started, 6);
  ASSERT_EQ(finished.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(finished[i]->id(), i);
    EXPECT_EQ(finished[i]->num_scans(), 10);
    EXPECT_TRUE(finished[i]->finished());
  }
  ASSERT_EQ(slam.active_submaps().size(), 2u);
  EXPECT_EQ(slam.active_submaps()[0]->num_scans(), 6);
  EXPECT_EQ(slam.active_submaps()[1]->num_scans(), 1);
}

}  // namespace
}  // namespace veer::slam
