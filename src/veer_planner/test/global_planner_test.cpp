// The global planner on hand-made maps: corridor, U-shaped trap, a door just wider than the
// footprint, blocked start or goal, no path, bad input, keeping off walls.
#include "veer_planner/global_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_maps.hpp"
#include "veer_planner/costmap_space.hpp"
#include "veer_planner/path_check.hpp"

namespace veer::planner {
namespace {

using testing::from_text;
using testing::TestMap;
using veer::core::Footprint;

// Every property a successful plan must have, whatever the planner.
void expect_good_plan(const PlanResult& r, const veer::core::CostmapView& view,
                      const PlannerConfig& config, const Pose2D& start, const Pose2D& goal) {
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.error.empty());
  ASSERT_GE(r.poses.size(), 2u);
  EXPECT_NEAR(r.poses.front().x, start.x, 1e-9);
  EXPECT_NEAR(r.poses.front().y, start.y, 1e-9);
  EXPECT_NEAR(r.poses.back().x, goal.x, 1e-9);
  EXPECT_NEAR(r.poses.back().y, goal.y, 1e-9);
  EXPECT_DOUBLE_EQ(r.poses.back().yaw, goal.yaw);
  double length = 0.0;
  for (std::size_t i = 1; i < r.poses.size(); ++i) {
    const double dx = r.poses[i].x - r.poses[i - 1].x, dy = r.poses[i].y - r.poses[i - 1].y;
    const double step = std::hypot(dx, dy);
    EXPECT_LE(step, view.resolution() * (1.0 + 1e-9));
    if (i + 1 < r.poses.size() && step > 1e-9) {
      EXPECT_NEAR(std::remainder(r.poses[i - 1].yaw - std::atan2(dy, dx), 2 * M_PI), 0.0, 1e-9)
          << "pose " << i - 1 << " does not head along the path";
    }
    length += step;
  }
  EXPECT_NEAR(r.length, length, 1e-9);
  const CostmapSpace space(view, config.footprint, 0.0, config.allow_unknown);
  EXPECT_EQ(check_path(r.poses, space, view.resolution()), "");
  EXPECT_GE(r.planning_time, 0.0);
}

// A corridor 1 cell wide, closed at both ends, 1 m cells.
// clang-format off
const TestMap kCorridor = from_text({"############",
                                     "#..........#",
                                     "############"});
// clang-format on

// A U-shaped trap opening to the left, with the goal behind it: a greedy planner walks in.
// clang-format off
const TestMap kTrap = from_text({"..............",
                                 "..............",
                                 "....#######...",
                                 "..........#...",
                                 "..........#...",
                                 "..........#...",
                                 "....#######...",
                                 "..............",
                                 ".............."});
// clang-format on

TEST(GlobalPlanner, CorridorWithEachGridPlanner) {
  const auto view = kCorridor.view();
  for (const char* name : {"hybrid", "astar"}) {
    PlannerConfig config;
    config.planner = name;
    const Pose2D start{1.5, 1.5, 0.0}, goal{10.5, 1.5, M_PI};
    const PlanResult r = GlobalPlanner(config).plan(view, start, goal);
    SCOPED_TRACE(name);
    expect_good_plan(r, view, config, start, goal);
    EXPECT_NEAR(r.length, 9.0, 1e-9);
  }
}

TEST(GlobalPlanner, LeavesTheUTrap) {
  const auto view = kTrap.view();
  PlannerConfig config;
  const Pose2D start{6.5, 4.5, 0.0}, goal{12.5, 4.5, 0.0};
  const PlanResult r = GlobalPlanner(config).plan(view, start, goal);
  expect_good_plan(r, view, config, start, goal);
  // Out of the trap's mouth and round an arm: past the arm's corners (4, 6), (4, 7) and
  // (11, 7), or their mirror images, 13.84 m.
  EXPECT_GT(r.length, 13.8);
  EXPECT_LT(r.length, 14.5);
  // The A* path, through cell centres, is no shorter than the hybrid one.
  config.planner = "astar";
  const PlanResult grid = GlobalPlanner(config).plan(view, start, goal);
  expect_good_plan(grid, view, config, start, goal);
  EXPECT_LE(r.length, grid.length + 1e-9);
}

// A wall across a 0.05 m grid with a door `door_cells` wide.
TestMap door_map(int door_cells) {
  std::vector<std::string> rows(40, std::string(60, '.'));
  const int first = 20 - door_cells / 2;
  for (int r = 0; r < 40; ++r) {
    if (r < first || r >= first + door_cells) rows[r][30] = '#';
  }
  return from_text(rows, 0.05);
}

TEST(GlobalPlanner, ThroughADoorJustWiderThanTheFootprint) {
  // A disc of 0.21 m: the door of 9 cells (0.45 m between the wall cells' edges, 0.5 m
  // between their centres) lets it through; one of 7 cells does not.
  PlannerConfig config;
  config.footprint = Footprint::circle(0.21);
  const Pose2D start{0.5, 1.0, 0.0}, goal{2.5, 1.0, 0.0};
  const TestMap open_door = door_map(9);
  const auto open_view = open_door.view();
  const PlanResult r = GlobalPlanner(config).plan(open_view, start, goal);
  expect_good_plan(r, open_view, config, start, goal);
  for (const Pose2D& p : r.poses) {
    EXPECT_GT(testing::clearance(open_door, p.x, p.y), 0.21);
  }
  const TestMap narrow_door = door_map(7);
  const auto narrow_view = narrow_door.view();
  const PlanResult blocked = GlobalPlanner(config).plan(narrow_view, start, goal);
  EXPECT_FALSE(blocked.ok);
  EXPECT_TRUE(blocked.poses.empty());
  EXPECT_NE(blocked.error.find("no path"), std::string::npos) << blocked.error;
}

TEST(GlobalPlanner, BlockedStartOrGoalIsReported) {
  const auto view = kTrap.view();
  const GlobalPlanner planner{PlannerConfig{}};
  const PlanResult bad_start = planner.plan(view, {4.5, 6.5, 0.0}, {0.5, 0.5, 0.0});
  EXPECT_FALSE(bad_start.ok);
  EXPECT_EQ(bad_start.error, "start (4.50, 6.50) is in a lethal cell");
  const PlanResult bad_goal = planner.plan(view, {0.5, 0.5, 0.0}, {10.5, 4.5, 0.0});
  EXPECT_FALSE(bad_goal.ok);
  EXPECT_EQ(bad_goal.error, "goal (10.50, 4.50) is in a lethal cell");
  EXPECT_TRUE(bad_goal.poses.empty());
}

TEST(GlobalPlanner, GoalToleranceMovesTheGoalToTheNearestFreeCell) {
  const auto view = kTrap.view();
  PlannerConfig config;
  config.allow_goal_tolerance = true;
  config.goal_tolerance_m = 1.2;
  const Pose2D start{0.5, 0.5, 0.0}, goal{10.5, 4.4, 0.5};
  const PlanResult r = GlobalPlanner(config).plan(view, start, goal);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.goal_moved);
  // The nearest free centres are (9.5, 4.5) and (11.5, 4.5), 1.005 m away; either will do.
  EXPECT_NEAR(std::hypot(r.goal.x - goal.x, r.goal.y - goal.y), std::hypot(1.0, 0.1), 1e-9);
  expect_good_plan(r, view, config, start, r.goal);
  config.goal_tolerance_m = 0.5;
  const PlanResult too_far = GlobalPlanner(config).plan(view, start, goal);
  EXPECT_FALSE(too_far.ok);
  EXPECT_EQ(too_far.error,
            "goal (10.50, 4.40) is in a lethal cell and no free cell is within 0.50 m");
}

TEST(GlobalPlanner, NoPathIsAClearFailure) {
  // clang-format off
  const auto m = from_text({"..........",
                            "......###.",
                            "......#.#.",
                            "......###.",
                            ".........."});
  // clang-format on
  const auto view = m.view();
  for (const char* name : {"hybrid", "astar", "rrtconnect"}) {
    PlannerConfig config;
    config.planner = name;
    config.time_budget_s = 0.2;
    const PlanResult r = GlobalPlanner(config).plan(view, {0.5, 0.5, 0.0}, {7.5, 2.5, 0.0});
    SCOPED_TRACE(name);
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(r.poses.empty());
    EXPECT_NE(r.error.find("no path"), std::string::npos) << r.error;
  }
}

TEST(GlobalPlanner, BadInputGivesAnError) {
  const auto view = kCorridor.view();
  const Pose2D start{1.5, 1.5, 0.0}, goal{10.5, 1.5, 0.0};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const GlobalPlanner planner{PlannerConfig{}};
  EXPECT_EQ(planner.plan(veer::core::CostmapView(), start, goal).error, "the costmap is empty");
  EXPECT_EQ(planner.plan(view, {nan, 1.5, 0.0}, goal).error, "start is not finite");
  EXPECT_EQ(planner.plan(view, start, {10.5, 1.5, nan}).error, "goal is not finite");
  EXPECT_EQ(planner.plan(view, start, {20.5, 1.5, 0.0}).error,
            "goal (20.50, 1.50) is off the costmap");
  PlannerConfig zero_budget;
  zero_budget.time_budget_s = 0.0;
  EXPECT_NE(GlobalPlanner(zero_budget).plan(view, start, goal).error.find("time_budget_s"),
            std::string::npos);
  PlannerConfig unknown;
  unknown.planner = "dijkstra";
  const PlanResult r = GlobalPlanner(unknown).plan(view, start, goal);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("unknown planner 'dijkstra'"), std::string::npos) << r.error;
  PlannerConfig negative_weight;
  negative_weight.cost_weight = -1.0;
  EXPECT_NE(GlobalPlanner(negative_weight).plan(view, start, goal).error.find("cost_weight"),
            std::string::npos);
}

TEST(GlobalPlanner, UnknownCellsOnlyWhenAllowed) {
  // clang-format off
  const auto m = from_text({"....?....",
                            "....?....",
                            "....?...."});
  // clang-format on
  const auto view = m.view();
  PlannerConfig config;
  const Pose2D start{0.5, 1.5, 0.0}, goal{8.5, 1.5, 0.0};
  expect_good_plan(GlobalPlanner(config).plan(view, start, goal), view, config, start, goal);
  config.allow_unknown = false;
  const PlanResult r = GlobalPlanner(config).plan(view, start, goal);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("no path"), std::string::npos) << r.error;
}

TEST(GlobalPlanner, CostWeightKeepsThePathOffTheWalls) {
  // A room 4 m wide (0.1 m cells) with a pillar in the middle; inflated as costmap_2d does.
  std::vector<std::string> rows(40, std::string(60, '.'));
  for (int r = 0; r < 40; ++r) rows[r][0] = rows[r][59] = '#';
  rows[0] = rows[39] = std::string(60, '#');
  for (int r = 14; r < 26; ++r) {
    for (int c = 27; c < 33; ++c) rows[r][c] = '#';
  }
  TestMap m = from_text(rows, 0.1);
  veer::core::InflationLaw law;
  law.inscribed_radius = 0.1;
  law.inflation_radius = 1.0;
  law.cost_scaling_factor = 3.0;
  testing::inflate(m, law);
  const auto view = m.view();
  const Pose2D start{0.5, 2.0, 0.0}, goal{5.5, 2.0, 0.0};
  auto min_clearance = [&](const PlanResult& r) {
    double d = std::numeric_limits<double>::infinity();
    for (const Pose2D& p : r.poses) d = std::min(d, testing::clearance(m, p.x, p.y));
    return d;
  };
  PlannerConfig shortest;
  shortest.cost_weight = 0.0;
  shortest.footprint = Footprint::circle(0.1);
  const PlanResult tight = GlobalPlanner(shortest).plan(view, start, goal);
  expect_good_plan(tight, view, shortest, start, goal);
  PlannerConfig careful = shortest;
  careful.cost_weight = 5.0;
  const PlanResult wide = GlobalPlanner(careful).plan(view, start, goal);
  expect_good_plan(wide, view, careful, start, goal);
  EXPECT_GT(min_clearance(wide), min_clearance(tight) + 0.2);
  EXPECT_GT(wide.length, tight.length);
}

TEST(GlobalPlanner, PolygonFootprintTurnsIntoTheCorridor) {
  // A 0.6 x 0.3 m robot in a room (0.1 m cells) with a corridor 0.5 m wide leading right.
  std::vector<std::string> rows(30, std::string(50, '#'));
  for (int r = 3; r < 27; ++r) {
    for (int c = 1; c < 20; ++c) rows[r][c] = '.';
  }
  for (int r = 12; r < 17; ++r) {
    for (int c = 20; c < 49; ++c) rows[r][c] = '.';
  }
  const TestMap m = from_text(rows, 0.1);
  const auto view = m.view();
  PlannerConfig config;
  config.footprint = Footprint::polygon_from_flat({0.3, 0.15, 0.3, -0.15, -0.3, -0.15, -0.3, 0.15});
  const Pose2D start{1.0, 0.9, M_PI / 2}, goal{4.3, 1.55, 0.0};
  const PlanResult r = GlobalPlanner(config).plan(view, start, goal);
  expect_good_plan(r, view, config, start, goal);
}

}  // namespace
}  // namespace veer::planner
