// Shortcuts, the smoothing pass and resampling.
#include "veer_planner/path_smoothing.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "test_maps.hpp"
#include "veer_planner/grid_astar.hpp"
#include "veer_planner/path_check.hpp"

namespace veer::planner {
namespace {

using Clock = std::chrono::steady_clock;
using testing::from_text;
using veer::core::Footprint;

const Footprint kPoint = Footprint::circle(0.0);
const auto kLater = Clock::now() + std::chrono::hours(1);

std::vector<Eigen::Vector2d> centres(const CostmapSpace& space, const GridPath& p) {
  std::vector<Eigen::Vector2d> out;
  for (const Cell& c : p.cells) out.push_back(space.cell_centre(c.x, c.y));
  return out;
}

bool valid(const std::vector<Eigen::Vector2d>& points, const CostmapSpace& space) {
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (!space.motion_valid(points[i - 1], points[i])) return false;
  }
  return true;
}

TEST(PathSmoothing, ShortcutInOpenSpaceIsTheStraightLine) {
  const auto m = from_text(std::vector<std::string>(10, std::string(10, '.')));
  const auto view = m.view();
  const CostmapSpace space(view, kPoint, 0.0, true);
  const auto grid = centres(space, GridAStar(space).search({0, 0}, {9, 4}, kLater));
  const auto pulled = shortcut_polyline(grid, space);
  ASSERT_EQ(pulled.size(), 2u);
  EXPECT_NEAR(polyline_length(pulled), std::hypot(9.0, 4.0), 1e-9);
}

TEST(PathSmoothing, TighteningWrapsTheCornerOfAnObstacle) {
  // From the right of a block to above it: the shortest path touches the block's free
  // corner, the point (3, 3).
  // clang-format off
  const auto m = from_text({"......",
                            "......",
                            "......",
                            "###...",
                            "###...",
                            "###..."});
  // clang-format on
  // Block: cells x 0..2, y 0..2; its free corner is the point (3, 3).
  const auto view = m.view();
  const CostmapSpace space(view, kPoint, 0.0, true);
  const Eigen::Vector2d from(3.5, 0.5), to(0.5, 4.5);
  const double optimum =
      (Eigen::Vector2d(3.0, 3.0) - from).norm() + (to - Eigen::Vector2d(3.0, 3.0)).norm();
  const auto grid = centres(space, GridAStar(space).search({3, 0}, {0, 4}, kLater));
  auto points = shortcut_polyline(grid, space);
  ASSERT_TRUE(valid(points, space));
  const double before = polyline_length(points);
  tighten_polyline(points, space, kLater);
  ASSERT_TRUE(valid(points, space));
  EXPECT_LE(polyline_length(points), before + 1e-12);
  EXPECT_NEAR(polyline_length(points), optimum, 1e-3);
}

TEST(PathSmoothing, ACornerWhoseTurnOnTheSpotTouchesIsCutIntoTwoSmallerTurns) {
  // A long thin robot (1.0 m x 0.2 m) going right, then up, at (1.5, 1.5): turning on the
  // spot there swings its rear through the cell at (1.15, 1.15), which neither leg touches.
  std::vector<std::string> rows(60, std::string(60, '.'));
  rows[59 - 23][23] = '#';
  const auto m = from_text(rows, 0.05);
  const auto view = m.view();
  const Footprint thin = Footprint::polygon({{0.5, 0.1}, {-0.5, 0.1}, {-0.5, -0.1}, {0.5, -0.1}});
  const CostmapSpace space(view, thin, 0.0, true);
  std::vector<Eigen::Vector2d> points{{0.2, 1.5}, {1.5, 1.5}, {1.5, 2.8}};
  ASSERT_TRUE(valid(points, space));
  ASSERT_FALSE(polyline_valid(points, space)) << "the corner's turn should touch the cell";
  ASSERT_TRUE(repair_turns(points, space));
  EXPECT_TRUE(polyline_valid(points, space));
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(points.front(), Eigen::Vector2d(0.2, 1.5));
  EXPECT_EQ(points.back(), Eigen::Vector2d(1.5, 2.8));
  EXPECT_NEAR(points[1].y(), 1.5, 1e-12);  // on the first leg
  EXPECT_NEAR(points[2].x(), 1.5, 1e-12);  // on the second
  // The resampled path passes the planner's final check.
  EXPECT_EQ(check_path(resample_polyline(points, 0.05, 0.0), space, 0.05), "");

  // A disc robot turns freely: nothing to cut.
  std::vector<Eigen::Vector2d> disc{{0.2, 1.5}, {1.5, 1.5}, {1.5, 2.8}};
  const Footprint disc_footprint = Footprint::circle(0.1);
  const CostmapSpace disc_space(view, disc_footprint, 0.0, true);
  EXPECT_TRUE(repair_turns(disc, disc_space));
  EXPECT_EQ(disc.size(), 3u);
}

TEST(PathSmoothing, ResampleSpacingAndHeadings) {
  const std::vector<Eigen::Vector2d> points = {{0.0, 0.0}, {2.5, 0.0}, {2.5, 2.5}, {2.5, 2.5}};
  const auto poses = resample_polyline(points, 1.0, 0.25);
  ASSERT_EQ(poses.size(), 7u);  // 3 + 3 pieces, plus the end.
  for (std::size_t i = 1; i < poses.size(); ++i) {
    EXPECT_LE(std::hypot(poses[i].x - poses[i - 1].x, poses[i].y - poses[i - 1].y), 1.0 + 1e-12);
  }
  EXPECT_DOUBLE_EQ(poses[0].yaw, 0.0);
  EXPECT_DOUBLE_EQ(poses[3].yaw, M_PI / 2);
  EXPECT_DOUBLE_EQ(poses.back().yaw, 0.25);
  EXPECT_DOUBLE_EQ(poses.back().x, 2.5);
  EXPECT_DOUBLE_EQ(poses.back().y, 2.5);
}

}  // namespace
}  // namespace veer::planner
