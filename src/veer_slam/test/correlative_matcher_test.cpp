// The branch-and-bound correlative matcher finds the pose the exhaustive search finds, with
// far fewer candidate scores; its precomputed grids bound the finest grid; a scan that does
// not fit scores below the threshold.
#include <gtest/gtest.h>

#include "test_world.hpp"
#include "veer_slam/correlative_matcher.hpp"
#include "veer_slam/local_slam.hpp"

namespace veer::slam {
namespace {

using test::Room;

// A finished submap of the room from a few scans at known poses.
std::shared_ptr<Submap> room_submap(const Room& room, const LocalSlam& helper) {
  SubmapConfig c;
  c.size = 30.0;
  auto submap = std::make_shared<Submap>(0, Pose2D{}, c);
  for (const Pose2D& p : {Pose2D{0, 0, 0}, Pose2D{1.0, 0.5, 0.4}, Pose2D{-1.5, -0.5, -0.3}}) {
    std::vector<Eigen::Vector2d> hits;
    for (const auto& q : helper.scan_points(room.scan(p))) {
      hits.emplace_back(p.x + std::cos(p.theta) * q.x() - std::sin(p.theta) * q.y(),
                        p.y + std::sin(p.theta) * q.x() + std::cos(p.theta) * q.y());
    }
    submap->insert({p.x, p.y}, hits);
  }
  submap->finish();
  return submap;
}

TEST(PrecomputationGrids, EachLevelBoundsTheFinestOverItsBlock) {
  const Room room;
  const LocalSlam helper(LocalSlamConfig{});
  const auto submap = room_submap(room, helper);
  const PrecomputationGrids grids(submap->finest(), 5);
  ASSERT_EQ(grids.depth(), 5);
  int checked = 0;
  for (int d = 1; d < grids.depth(); ++d) {
    const int w = 1 << d;
    for (int y = -w; y < grids.height(); y += 7) {
      for (int x = -w; x < grids.width(); x += 5) {
        int best = 0;
        for (int j = 0; j < w; ++j) {
          for (int i = 0; i < w; ++i) best = std::max<int>(best, grids.value(0, x + i, y + j));
        }
        ASSERT_EQ(grids.value(d, x, y), best) << "depth " << d << " at " << x << ", " << y;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000);
  EXPECT_EQ(grids.value(0, -1, 0), 0);  // off the grid
}

TEST(CorrelativeMatcher, BranchAndBoundFindsWhatBruteForceFindsWithFewerScores) {
  const Room room;
  const LocalSlam helper(LocalSlamConfig{});
  const auto submap = room_submap(room, helper);
  const CorrelativeMatcher matcher(submap->finest(), 7);
  const CorrelativeSearchWindow window{1.0, 0.3, 0.0};
  for (const Pose2D& truth : {Pose2D{0.6, -0.4, 0.15}, Pose2D{-0.5, -0.6, -0.2}, Pose2D{0.2, 0.7, 0.05}}) {
    const auto points = helper.scan_points(room.scan(truth));
    const Pose2D initial{0.3, 0.0, 0.0};  // the truth is 0.3 to 0.9 m and up to 0.2 rad away
    std::size_t bnb_evals = 0, brute_evals = 0;
    const auto bnb = matcher.match(points, initial, window, 0.3, &bnb_evals);
    const auto brute = matcher.match_brute_force(points, initial, window, 0.3, &brute_evals);
    ASSERT_TRUE(bnb.has_value());
    ASSERT_TRUE(brute.has_value());
    EXPECT_NEAR(bnb->score, brute->score, 1e-12);
    EXPECT_NEAR(bnb->pose.x, brute->pose.x, 1e-9);
    EXPECT_NEAR(bnb->pose.y, brute->pose.y, 1e-9);
    EXPECT_NEAR(bnb->pose.theta, brute->pose.theta, 1e-9);
    // Within a cell and a heading step of the truth.
    EXPECT_LT(bnb->pose.between(truth).norm(), 0.06) << truth.x << ", " << truth.y;
    EXPECT_LT(std::abs(bnb->pose.theta - truth.theta), 0.01) << truth.x << ", " << truth.y;
    EXPECT_GT(bnb->score, 0.6);
    EXPECT_EQ(bnb->evaluations, bnb_evals);
    EXPECT_LT(bnb_evals * 5, brute_evals) << bnb_evals << " vs " << brute_evals;
  }
}

TEST(CorrelativeMatcher, NothingClearsTheThresholdOutsideTheWindow) {
  const Room room;
  const LocalSlam helper(LocalSlamConfig{});
  const auto submap = room_submap(room, helper);
  const CorrelativeMatcher matcher(submap->finest(), 7);
  const Pose2D truth{0.6, -0.4, 1.2};
  const auto points = helper.scan_points(room.scan(truth));
  // The heading is 1.2 rad off and the window searches 0.2 rad: no pose fits.
  EXPECT_FALSE(matcher.match(points, {0.6, -0.4, 0.0}, {0.5, 0.2, 0.0}, 0.6).has_value());
  // The same search around the truth finds it.
  const auto m = matcher.match(points, {0.5, -0.3, 1.1}, {0.5, 0.2, 0.0}, 0.6);
  ASSERT_TRUE(m.has_value());
  EXPECT_LT(m->pose.between(truth).norm(), 0.06);
}

}  // namespace
}  // namespace veer::slam
