// Path checks: a new obstacle across the plan ahead of the robot, behind it, beyond the
// lookahead; the check of a path before it is returned.
#include "veer_planner/path_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_maps.hpp"
#include "veer_planner/global_planner.hpp"

namespace veer::planner {
namespace {

using testing::from_text;
using veer::core::Footprint;

const Footprint kPoint = Footprint::circle(0.0);
constexpr double kInf = std::numeric_limits<double>::infinity();

class PathBlocked : public ::testing::Test {
 protected:
  void SetUp() override {
    map_ = from_text(std::vector<std::string>(5, std::string(20, '.')));
    PlannerConfig config;
    const PlanResult r = GlobalPlanner(config).plan(map_.view(), {0.5, 2.5, 0.0}, {19.5, 2.5, 0.0});
    ASSERT_TRUE(r.ok) << r.error;
    path_ = r.poses;
    ASSERT_EQ(path_.size(), 20u);  // Straight, 1 m apart.
  }
  testing::TestMap map_;
  std::vector<Pose2D> path_;
};

TEST_F(PathBlocked, ClearPathIsNotBlocked) {
  EXPECT_FALSE(path_blocked(path_, map_.view(), kPoint, 0, kInf));
}

TEST_F(PathBlocked, NewObstacleAheadBlocksAndReplanningAvoidsIt) {
  map_.at(10, 2) = veer::core::kLethalObstacle;
  const auto view = map_.view();
  EXPECT_TRUE(path_blocked(path_, view, kPoint, 0, kInf));
  EXPECT_TRUE(path_blocked(path_, view, kPoint, 3, 8.0));
  const CostmapSpace space(view, kPoint, 0.0, true);
  EXPECT_EQ(first_blocked_pose(path_, space, 0, kInf), std::optional<std::size_t>(10));
  // Beyond the lookahead, or behind the robot: not blocked.
  EXPECT_FALSE(path_blocked(path_, view, kPoint, 3, 5.0));
  EXPECT_FALSE(path_blocked(path_, view, kPoint, 11, kInf));
  // The replanned path goes round it.
  const PlanResult again = GlobalPlanner(PlannerConfig{}).plan(view, path_[3], path_.back());
  ASSERT_TRUE(again.ok) << again.error;
  EXPECT_FALSE(path_blocked(again.poses, view, kPoint, 0, kInf));
  EXPECT_GT(again.length, 16.0);
}

TEST_F(PathBlocked, ObstacleBetweenPosesBlocks) {
  // A diagonal path's motion between two poses may cross a cell no pose lies in.
  const std::vector<Pose2D> diagonal = {{0.5, 0.5, M_PI / 4}, {1.5, 1.5, M_PI / 4}};
  EXPECT_FALSE(path_blocked(diagonal, map_.view(), kPoint, 0, kInf));
  map_.at(1, 0) = veer::core::kLethalObstacle;
  EXPECT_TRUE(path_blocked(diagonal, map_.view(), kPoint, 0, kInf));
}

TEST_F(PathBlocked, FootprintCounts) {
  map_.at(10, 3) = veer::core::kLethalObstacle;  // Beside the path, 1 m off it.
  EXPECT_FALSE(path_blocked(path_, map_.view(), kPoint, 0, kInf));
  EXPECT_TRUE(path_blocked(path_, map_.view(), Footprint::circle(1.2), 0, kInf));
}

TEST_F(PathBlocked, EdgeCases) {
  EXPECT_FALSE(path_blocked({}, map_.view(), kPoint, 0, kInf));
  EXPECT_FALSE(path_blocked(path_, map_.view(), kPoint, path_.size(), kInf));
  EXPECT_TRUE(path_blocked(path_, veer::core::CostmapView(), kPoint, 0, kInf));
}

TEST(CheckPath, NamesTheFailingPose) {
  // clang-format off
  const auto m = from_text({".....",
                            "..#..",
                            "....."});
  // clang-format on
  const auto view = m.view();
  const CostmapSpace space(view, kPoint, 0.0, true);
  const std::vector<Pose2D> through = {{0.5, 1.5, 0.0}, {1.5, 1.5, 0.0}, {2.5, 1.5, 0.0}};
  EXPECT_EQ(check_path(through, space, 1.0), "pose 2 (2.50, 1.50) is in a lethal cell");
  const std::vector<Pose2D> sparse = {{0.5, 0.5, 0.0}, {4.5, 0.5, 0.0}};
  EXPECT_NE(check_path(sparse, space, 1.0).find("from the pose before"), std::string::npos);
  EXPECT_EQ(check_path({}, space, 1.0), "the path is empty");
  EXPECT_EQ(check_path(sparse, space, 5.0), "");
}

}  // namespace
}  // namespace veer::planner
