// Goal checks against a costmap, and the remaining length along a plan.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "veer_core/cost_values.hpp"
#include "veer_navigator/goal_check.hpp"

namespace {

struct Grid {
  Grid() : costs(40 * 20, veer::core::kFreeSpace) {
    g.size_x = 40;
    g.size_y = 20;
    g.resolution = 0.1;
    g.origin = {-1.0, -1.0};
    costs[g.index(10, 10)] = veer::core::kLethalObstacle;
    costs[g.index(20, 10)] = veer::core::kNoInformation;
    costs[g.index(30, 10)] = veer::core::kInscribedInflatedObstacle;
  }
  veer::core::CostmapView view() const { return {g, "map", costs.data()}; }
  veer::core::GridGeometry g;
  std::vector<uint8_t> costs;
};

TEST(CheckGoal, AcceptsFreeSpaceAndNamesEveryReasonToRefuse) {
  Grid grid;
  const auto v = grid.view();
  EXPECT_EQ(veer::nav::check_goal(v, -0.5, -0.5, false), "");
  // Cell (10, 10) is at x 0.0..0.1, y 0.0..0.1.
  EXPECT_NE(veer::nav::check_goal(v, 0.05, 0.05, false).find("is in an obstacle"), std::string::npos);
  EXPECT_NE(veer::nav::check_goal(v, 1.05, 0.05, false).find("unknown space"), std::string::npos);
  EXPECT_EQ(veer::nav::check_goal(v, 1.05, 0.05, true), "") << "unknown allowed by parameter";
  EXPECT_EQ(veer::nav::check_goal(v, 2.05, 0.05, false), "")
      << "inscribed: the planner may move the goal within its tolerance";
  const std::string out = veer::nav::check_goal(v, 3.5, 0.0, false);
  EXPECT_NE(out.find("outside the global costmap"), std::string::npos) << out;
  EXPECT_NE(out.find("x -1 to 3"), std::string::npos) << out;
  EXPECT_NE(veer::nav::check_goal(v, -1.01, 0.0, false).find("outside"), std::string::npos);
  EXPECT_NE(veer::nav::check_goal(v, std::nan(""), 0.0, false).find("not a finite"), std::string::npos);
  EXPECT_EQ(veer::nav::check_goal(veer::core::CostmapView{}, -0.5, -0.5, false),
            "the global costmap is empty");
}

TEST(RemainingLength, FromTheNearestPoseToTheEnd) {
  const std::vector<Eigen::Vector2d> path{{0, 0}, {1, 0}, {2, 0}, {2, 1}};
  EXPECT_DOUBLE_EQ(veer::nav::remaining_length(path, {0, 0}), 3.0);
  EXPECT_DOUBLE_EQ(veer::nav::remaining_length(path, {1.0, 0.5}), 0.5 + 2.0);
  EXPECT_DOUBLE_EQ(veer::nav::remaining_length(path, {2, 1}), 0.0);
  EXPECT_DOUBLE_EQ(veer::nav::remaining_length({}, {2, 1}), 0.0);
}

}  // namespace
