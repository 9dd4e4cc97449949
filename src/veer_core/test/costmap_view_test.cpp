// The costmap view's conversions and lookups, the inflation law at chosen distances, and the
// footprint checker: explicit cases and its shortcuts against its plain outline walk.
#include "veer_core/costmap_view.hpp"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "veer_core/footprint_checker.hpp"

namespace veer::core {
namespace {

GridGeometry geometry(int nx, int ny, double res, double ox, double oy) {
  GridGeometry g;
  g.size_x = nx;
  g.size_y = ny;
  g.resolution = res;
  g.origin = {ox, oy};
  return g;
}

TEST(GridGeometry, WorldToMapAndBack) {
  const GridGeometry g = geometry(10, 20, 0.5, -1.0, 2.0);
  int mx = -1, my = -1;
  ASSERT_TRUE(g.world_to_map(-1.0, 2.0, mx, my));
  EXPECT_EQ(mx, 0);
  EXPECT_EQ(my, 0);
  ASSERT_TRUE(g.world_to_map(3.99, 11.99, mx, my));
  EXPECT_EQ(mx, 9);
  EXPECT_EQ(my, 19);
  EXPECT_FALSE(g.world_to_map(4.0, 3.0, mx, my));
  EXPECT_FALSE(g.world_to_map(-1.01, 3.0, mx, my));
  EXPECT_FALSE(g.world_to_map(NAN, 3.0, mx, my));
  EXPECT_EQ(g.map_to_world(3, 4), Eigen::Vector2d(0.75, 4.25));
  EXPECT_EQ(g.index(3, 4), 43u);
  EXPECT_EQ(g.cell_count(), 200u);
}

TEST(CostmapView, CostLookups) {
  std::vector<uint8_t> costs(12, kFreeSpace);
  costs[1 * 4 + 2] = kLethalObstacle;
  const CostmapView v(geometry(4, 3, 1.0, 0.0, 0.0), "odom", costs.data());
  EXPECT_EQ(v.frame_id(), "odom");
  EXPECT_EQ(v.cost(2, 1), kLethalObstacle);
  EXPECT_EQ(v.cost_at(2.5, 1.5), kLethalObstacle);
  EXPECT_EQ(v.cost_at(0.5, 0.5), kFreeSpace);
  EXPECT_EQ(v.cost_at(-0.5, 0.5), kNoInformation);
  EXPECT_FALSE(v.empty());
  EXPECT_TRUE(CostmapView().empty());
}

TEST(InflationLaw, MatchesTheClosedForm) {
  const InflationLaw law{0.2, 0.55, 10.0};
  EXPECT_EQ(law.cost(0.0), kLethalObstacle);
  EXPECT_EQ(law.cost(0.05), kInscribedInflatedObstacle);
  EXPECT_EQ(law.cost(0.2), kInscribedInflatedObstacle);
  EXPECT_EQ(law.cost(0.25), static_cast<uint8_t>(252.0 * std::exp(-10.0 * 0.05)));  // 152
  EXPECT_EQ(law.cost(0.25), 152);
  EXPECT_EQ(law.cost(0.5), static_cast<uint8_t>(252.0 * std::exp(-3.0)));  // 12
  EXPECT_EQ(law.cost(0.56), kFreeSpace);
}

// A grid with lethal cells, every cost set by `law` from the exact distance between centres.
struct InflatedGrid {
  GridGeometry g;
  std::vector<uint8_t> costs;
  InflatedGrid(const GridGeometry& geom, const std::vector<std::pair<int, int>>& lethal,
               const InflationLaw& law)
      : g(geom), costs(geom.cell_count(), kFreeSpace) {
    for (int my = 0; my < g.size_y; ++my) {
      for (int mx = 0; mx < g.size_x; ++mx) {
        double best = INFINITY;
        for (const auto& [lx, ly] : lethal) best = std::min(best, std::hypot(mx - lx, my - ly));
        costs[g.index(mx, my)] = law.cost(best * g.resolution);
      }
    }
  }
};

TEST(FootprintChecker, PolygonOutlineFindsAnObstacleUnderAnEdge) {
  const InflationLaw law{0.2, 0.55, 10.0};
  const InflatedGrid grid(geometry(40, 40, 0.05, 0.0, 0.0), {{20, 28}}, law);
  const CostmapView view(grid.g, "map", grid.costs.data(), law);
  const Footprint f = Footprint::polygon_from_flat({0.3, 0.2, -0.3, 0.2, -0.3, -0.2, 0.3, -0.2});
  const FootprintChecker check(view, f);
  // Centre at cell (20, 20) + half a cell; the upper edge is at y = 1.025 + 0.2 = 1.225, in row
  // 24. The obstacle in row 28 is 0.2 m beyond: no collision; moved up 0.2 m, collision.
  EXPECT_FALSE(check.collides(1.025, 1.025, 0.0));
  EXPECT_TRUE(check.collides(1.025, 1.225, 0.0));
  EXPECT_EQ(check.cost(1.025, 1.225, 0.0), kLethalObstacle);
  // Turned by 90 degrees the long side points up: the upper edge is at y = 1.025 + 0.3.
  EXPECT_TRUE(check.collides(1.025, 1.025 + 0.1, M_PI / 2));
  EXPECT_FALSE(check.collides(1.025, 1.025 + 0.1, 0.0));
  // Off the map: the centre collides, an edge reports unknown but does not collide.
  EXPECT_TRUE(check.collides(-1.0, 1.0, 0.0));
  EXPECT_EQ(check.cost(0.1, 1.0, 0.0), kNoInformation);
  EXPECT_FALSE(check.collides(0.1, 1.0, 0.0));
}

TEST(FootprintChecker, DiscUsesTheCentreWhenNoWiderThanTheInscribedRadius) {
  const InflationLaw law{0.25, 0.6, 5.0};
  const InflatedGrid grid(geometry(40, 40, 0.05, 0.0, 0.0), {{20, 20}}, law);
  const CostmapView view(grid.g, "map", grid.costs.data(), law);
  const Footprint small = Footprint::circle(0.25);
  const FootprintChecker check(view, small);
  EXPECT_TRUE(check.collides(1.025 + 0.2, 1.025, 0.0));
  EXPECT_FALSE(check.collides(1.025 + 0.3, 1.025, 0.0));
  EXPECT_EQ(check.cost(1.025 + 0.3, 1.025, 0.0), law.cost(0.3));
  // A wider disc than the view was inflated for is checked cell by cell.
  const Footprint wide = Footprint::circle(0.4);
  const FootprintChecker wide_check(view, wide);
  EXPECT_TRUE(wide_check.collides(1.025 + 0.35, 1.025, 0.0));
  EXPECT_FALSE(wide_check.collides(1.025 + 0.45, 1.025, 0.0));
}

// The checker with the inflation law (shortcuts) agrees with the one without (outline walk
// only) plus the inscribed rule: a centre of kInscribedInflatedObstacle collides.
TEST(FootprintChecker, ShortcutsNeverChangeTheAnswer) {
  const InflationLaw law{0.2, 0.55, 10.0};
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> cell(0, 79);
  std::vector<std::pair<int, int>> lethal;
  for (int i = 0; i < 25; ++i) lethal.emplace_back(cell(rng), cell(rng));
  const InflatedGrid grid(geometry(80, 80, 0.05, -2.0, -2.0), lethal, law);
  const CostmapView with_law(grid.g, "map", grid.costs.data(), law);
  const CostmapView without_law(grid.g, "map", grid.costs.data());
  const Footprint footprints[] = {
      Footprint::polygon_from_flat({0.3, 0.2, -0.3, 0.2, -0.3, -0.2, 0.3, -0.2}),
      Footprint::polygon_from_flat({0.25, 0.0, -0.2, 0.2, -0.2, -0.2}, 0.02),
      Footprint::circle(0.35)};
  std::uniform_real_distribution<double> pos(-1.9, 1.9), yaw(-M_PI, M_PI);
  int collisions = 0, shortcut_free = 0;
  for (const Footprint& f : footprints) {
    const FootprintChecker fast(with_law, f), plain(without_law, f);
    for (int i = 0; i < 4000; ++i) {
      const double x = pos(rng), y = pos(rng), t = yaw(rng);
      const bool c = fast.collides(x, y, t);
      const bool inscribed = with_law.cost_at(x, y) == kInscribedInflatedObstacle &&
                             f.inscribed_radius() >= law.inscribed_radius;
      ASSERT_EQ(c, plain.collides(x, y, t) || inscribed) << "at " << x << ", " << y << ", " << t;
      ASSERT_EQ(fast.cost(x, y, t), plain.cost(x, y, t));
      collisions += c;
      shortcut_free += with_law.cost_at(x, y) < law.cost(f.circumscribed_radius() + 0.1);
    }
  }
  // Both answers occur, and the shortcut was taken often.
  EXPECT_GT(collisions, 100);
  EXPECT_GT(shortcut_free, 1000);
}

}  // namespace
}  // namespace veer::core
