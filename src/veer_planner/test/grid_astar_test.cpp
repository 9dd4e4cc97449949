// Grid A*: optimal octile paths, no corner cutting, cost awareness, no path, the deadline.
#include "veer_planner/grid_astar.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "test_maps.hpp"

namespace veer::planner {
namespace {

using Clock = std::chrono::steady_clock;
using testing::from_text;
using veer::core::Footprint;

const Footprint kPoint = Footprint::circle(0.0);
const auto kLater = Clock::now() + std::chrono::hours(1);

TEST(GridAStar, OctileLengthInOpenSpace) {
  const auto m = from_text(std::vector<std::string>(10, std::string(10, '.')));
  const auto view = m.view();
  const CostmapSpace space(view, kPoint, 0.0, true);
  const GridPath p = GridAStar(space).search({0, 0}, {9, 4}, kLater);
  ASSERT_TRUE(p.found);
  EXPECT_NEAR(p.cost, 5.0 + 4.0 * std::sqrt(2.0), 1e-9);
  EXPECT_EQ(p.cells.front(), (Cell{0, 0}));
  EXPECT_EQ(p.cells.back(), (Cell{9, 4}));
  for (std::size_t i = 1; i < p.cells.size(); ++i) {
    EXPECT_LE(std::abs(p.cells[i].x - p.cells[i - 1].x), 1);
    EXPECT_LE(std::abs(p.cells[i].y - p.cells[i - 1].y), 1);
  }
}

TEST(GridAStar, DoesNotCutBlockedCorners) {
  // From the bottom left to the cell diagonally past the corner of the wall: 2 orthogonal
  // steps, not one diagonal.
  // clang-format off
  const auto m = from_text({"...",
                            "#..",
                            "..."});
  // clang-format on
  const auto view = m.view();
  const CostmapSpace space(view, kPoint, 0.0, true);
  const GridPath p = GridAStar(space).search({0, 0}, {1, 1}, kLater);
  ASSERT_TRUE(p.found);
  EXPECT_NEAR(p.cost, 2.0, 1e-9);
}

TEST(GridAStar, NoPathToAnEnclosedGoal) {
  // clang-format off
  const auto m = from_text({".......",
                            "...###.",
                            "...#.#.",
                            "...###.",
                            "......."});
  // clang-format on
  const auto view = m.view();
  const CostmapSpace space(view, kPoint, 0.0, true);
  const GridPath p = GridAStar(space).search({0, 0}, {4, 2}, kLater);
  EXPECT_FALSE(p.found);
  EXPECT_FALSE(p.timed_out);
}

TEST(GridAStar, AvoidsCostlyCellsWhenWeighted) {
  // A band of cost 252 across the direct route, with a free detour of 2 extra cells.
  // clang-format off
  auto m = from_text({".......",
                      ".......",
                      "......."});
  // clang-format on
  for (int x = 1; x < 6; ++x) m.at(x, 0) = 252;
  const auto view = m.view();
  const CostmapSpace weighted(view, kPoint, 3.0, true);
  const GridPath detour = GridAStar(weighted).search({0, 0}, {6, 0}, kLater);
  ASSERT_TRUE(detour.found);
  for (const Cell& c : detour.cells) {
    if (c.x > 0 && c.x < 6) {
      EXPECT_GT(c.y, 0);
    }
  }
  const CostmapSpace unweighted(view, kPoint, 0.0, true);
  const GridPath direct = GridAStar(unweighted).search({0, 0}, {6, 0}, kLater);
  ASSERT_TRUE(direct.found);
  EXPECT_NEAR(direct.cost, 6.0, 1e-9);
}

TEST(GridAStar, StopsAtThePassedDeadline) {
  // Large enough to need more than one deadline check, and no path.
  std::vector<std::string> rows(200, std::string(200, '.'));
  rows[100] = std::string(200, '#');
  const auto m = from_text(rows);
  const auto view = m.view();
  const CostmapSpace space(view, kPoint, 0.0, true);
  const GridPath p =
      GridAStar(space).search({0, 0}, {0, 199}, Clock::now() - std::chrono::seconds(1));
  EXPECT_FALSE(p.found);
  EXPECT_TRUE(p.timed_out);
}

}  // namespace
}  // namespace veer::planner
