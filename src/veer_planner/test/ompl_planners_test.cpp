// Every OMPL planner by name: solves the U-shaped trap with a valid path, solves again, and
// fails cleanly (or still returns a valid path) on a tiny budget. Seeded, and asserting only
// what holds for any successful plan.
#include <gtest/gtest.h>

#include <cmath>

#include "test_maps.hpp"
#include "veer_planner/costmap_space.hpp"
#include "veer_planner/global_planner.hpp"
#include "veer_planner/path_check.hpp"

namespace veer::planner {
namespace {

using testing::from_text;

// Seeds OMPL once per test process, before any planner exists.
const bool kSeeded = [] {
  set_random_seed(42);
  return true;
}();

// clang-format off
const testing::TestMap kTrap = from_text({"..............",
                                          "..............",
                                          "....#######...",
                                          "..........#...",
                                          "..........#...",
                                          "..........#...",
                                          "....#######...",
                                          "..............",
                                          ".............."});
// clang-format on

class OmplPlanner : public ::testing::TestWithParam<const char*> {};

void expect_valid(const PlanResult& r, const veer::core::CostmapView& view, const Pose2D& goal) {
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_GE(r.poses.size(), 2u);
  EXPECT_NEAR(r.poses.back().x, goal.x, 1e-9);
  EXPECT_NEAR(r.poses.back().y, goal.y, 1e-9);
  const veer::core::Footprint point = veer::core::Footprint::circle(0.0);
  const CostmapSpace space(view, point, 0.0, true);
  EXPECT_EQ(check_path(r.poses, space, view.resolution()), "");
  // Out of the trap and round an arm (see global_planner_test).
  EXPECT_GT(r.length, 13.8);
}

TEST_P(OmplPlanner, SolvesTheTrapTwice) {
  ASSERT_TRUE(kSeeded);
  PlannerConfig config;
  config.planner = GetParam();
  config.time_budget_s = 0.3;
  const GlobalPlanner planner(config);
  const auto view = kTrap.view();
  const Pose2D start{6.5, 4.5, 0.0}, goal{12.5, 4.5, 0.0};
  expect_valid(planner.plan(view, start, goal), view, goal);
  expect_valid(planner.plan(view, start, goal), view, goal);
}

TEST_P(OmplPlanner, TinyBudgetFailsCleanly) {
  PlannerConfig config;
  config.planner = GetParam();
  config.time_budget_s = 1e-6;
  const auto view = kTrap.view();
  const Pose2D start{6.5, 4.5, 0.0}, goal{12.5, 4.5, 0.0};
  const PlanResult r = GlobalPlanner(config).plan(view, start, goal);
  if (r.ok) {
    expect_valid(r, view, goal);
  } else {
    EXPECT_TRUE(r.poses.empty());
    EXPECT_NE(r.error.find("no path within"), std::string::npos) << r.error;
  }
}

INSTANTIATE_TEST_SUITE_P(AllOmplPlanners, OmplPlanner,
                         ::testing::Values("rrtstar", "informed_rrtstar", "prmstar", "lazyprmstar",
                                           "bitstar", "abitstar", "rrtconnect"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace veer::planner
