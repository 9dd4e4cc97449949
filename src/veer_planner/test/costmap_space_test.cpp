// The costmap as the planners see it: passable cells, exact motion checks, motion costs.
#include "veer_planner/costmap_space.hpp"

#include <gtest/gtest.h>

#include "test_maps.hpp"

namespace veer::planner {
namespace {

using testing::from_text;
using veer::core::Footprint;

const Footprint kPoint = Footprint::circle(0.0);

TEST(CostmapSpace, StraightMotionsInFreeSpace) {
  // clang-format off
  const auto m = from_text({"....",
                            "....",
                            "...."});
  // clang-format on
  const auto view = m.view();
  const CostmapSpace space(view, kPoint, 1.0, true);
  EXPECT_TRUE(space.point_robot());
  EXPECT_FALSE(space.has_soft_costs());
  EXPECT_TRUE(space.motion_valid(Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(3.5, 2.5)));
  EXPECT_DOUBLE_EQ(space.motion_cost({0.5, 0.5}, {3.5, 0.5}), 3.0);
}

TEST(CostmapSpace, NoSlippingBetweenDiagonalBlockedCells) {
  // Two blocked cells touching at a corner: the diagonal through that corner is blocked, as
  // the octile rule forbids cutting a blocked corner.
  // clang-format off
  const auto m = from_text({"..",
                            "#.",
                            ".#",
                            ".."});
  // clang-format on
  const auto view = m.view();
  const CostmapSpace space(view, kPoint, 0.0, true);
  // Cells (0, 2) and (1, 1) are blocked; they meet at the point (1, 2).
  EXPECT_FALSE(space.motion_valid(Eigen::Vector2d(0.5, 1.5), Eigen::Vector2d(1.5, 2.5)));
  // Even a diagonal past one blocked corner is blocked.
  // clang-format off
  const auto one = from_text({"..",
                              "#.",
                              ".."});
  // clang-format on
  const auto one_view = one.view();
  const CostmapSpace one_space(one_view, kPoint, 0.0, true);
  EXPECT_FALSE(one_space.motion_valid(Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(1.5, 1.5)));
  EXPECT_TRUE(one_space.motion_valid(Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(1.5, 0.5)));
}

TEST(CostmapSpace, MotionsThroughObstaclesAndOffTheMapAreInvalid) {
  // clang-format off
  const auto m = from_text({".....",
                            "..#..",
                            "....."});
  // clang-format on
  const auto view = m.view();
  const CostmapSpace space(view, kPoint, 0.0, true);
  EXPECT_FALSE(space.motion_valid(Eigen::Vector2d(0.5, 1.5), Eigen::Vector2d(4.5, 1.5)));
  EXPECT_FALSE(space.motion_valid(Eigen::Vector2d(0.5, 1.5), Eigen::Vector2d(-0.5, 1.5)));
  EXPECT_FALSE(space.point_valid({2.5, 1.5}));
  EXPECT_FALSE(space.point_valid({5.5, 1.5}));
  EXPECT_TRUE(space.motion_valid(Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(4.5, 0.5)));
}

TEST(CostmapSpace, UnknownCellsOnlyWhenAllowed) {
  const auto m = from_text({"..?.."});
  const auto view = m.view();
  const CostmapSpace allowed(view, kPoint, 0.0, true);
  const CostmapSpace forbidden(view, kPoint, 0.0, false);
  EXPECT_TRUE(allowed.motion_valid(Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(4.5, 0.5)));
  EXPECT_FALSE(forbidden.motion_valid(Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(4.5, 0.5)));
}

TEST(CostmapSpace, MotionCostIntegratesCellCosts) {
  auto m = from_text({"....."});
  m.at(2, 0) = 126;  // Half of 252.
  const auto view = m.view();
  const CostmapSpace space(view, kPoint, 2.0, true);
  EXPECT_TRUE(space.has_soft_costs());
  EXPECT_DOUBLE_EQ(space.cell_cost_factor(2, 0), 2.0);
  // 4 m, one of them in the cell of factor 2.
  EXPECT_NEAR(space.motion_cost({0.5, 0.5}, {4.5, 0.5}), 5.0, 1e-9);
  // Half a cell inside it.
  EXPECT_NEAR(space.motion_cost({0.5, 0.5}, {2.5, 0.5}), 2.5, 1e-9);
  // Backwards the same.
  EXPECT_NEAR(space.motion_cost({4.5, 0.5}, {0.5, 0.5}), 5.0, 1e-9);
  const CostmapSpace unweighted(view, kPoint, 0.0, true);
  EXPECT_FALSE(unweighted.has_soft_costs());
  EXPECT_DOUBLE_EQ(unweighted.motion_cost({0.5, 0.5}, {4.5, 0.5}), 4.0);
}

TEST(CostmapSpace, DiscFootprintKeepsItsRadiusFromObstacles) {
  // A 0.1 m grid with a wall along x = 1 m; a disc of 0.3 m may not come nearer than that.
  std::vector<std::string> rows(20, std::string(20, '.'));
  for (auto& r : rows) r[10] = '#';
  const auto m = from_text(rows, 0.1);
  const auto view = m.view();
  const Footprint disc = Footprint::circle(0.3);
  const CostmapSpace space(view, disc, 0.0, true);
  EXPECT_FALSE(space.point_robot());
  EXPECT_TRUE(space.point_valid({0.55, 1.0}));
  EXPECT_FALSE(space.point_valid({0.85, 1.0}));
  EXPECT_TRUE(space.motion_valid(Eigen::Vector2d(0.55, 0.4), Eigen::Vector2d(0.55, 1.6)));
  EXPECT_FALSE(space.motion_valid(Eigen::Vector2d(0.55, 0.4), Eigen::Vector2d(0.85, 1.6)));
}

TEST(CostmapSpace, PolygonIsCheckedWithTheHeadingItDrives) {
  // A 1.0 x 0.2 m robot in a corridor 0.5 m wide (0.1 m cells): it fits lengthwise only.
  std::vector<std::string> rows(9, std::string(30, '.'));
  for (int c = 0; c < 30; ++c) {
    rows[0][c] = '#';
    rows[2][c] = c < 25 ? '#' : '.';
    rows[8][c] = '#';
  }
  for (int r = 2; r < 9; ++r) rows[r][0] = '#';
  // Free band between rows 3..7 (y from 0.15 to 0.65); the 5 rows are the corridor.
  const auto m = from_text(rows, 0.1);
  const auto view = m.view();
  const Footprint robot =
      Footprint::polygon_from_flat({0.5, 0.1, 0.5, -0.1, -0.5, -0.1, -0.5, 0.1});
  const CostmapSpace space(view, robot, 0.0, true);
  EXPECT_TRUE(space.pose_valid({1.5, 0.35, 0.0}));
  EXPECT_FALSE(space.pose_valid({1.5, 0.35, M_PI / 2}));
  EXPECT_TRUE(space.motion_valid(Eigen::Vector2d(1.0, 0.35), Eigen::Vector2d(2.0, 0.35)));
  EXPECT_FALSE(space.motion_valid(Pose2D{1.0, 0.35, 0.0}, Pose2D{2.0, 0.35, M_PI / 2}));
}

}  // namespace
}  // namespace veer::planner
