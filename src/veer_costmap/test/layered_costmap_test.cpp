// The layered costmap: static layer loading and bad maps, obstacles over static space,
// inflation around both, the rolling window, clearing (all, or all but a disc) and snapshots.
#include "veer_costmap/layered_costmap.hpp"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "test_scans.hpp"
#include "veer_core/cost_values.hpp"
#include "veer_core/footprint_checker.hpp"

namespace veer::costmap {
namespace {

using core::kFreeSpace;
using core::kInscribedInflatedObstacle;
using core::kLethalObstacle;
using core::kNoInformation;
using testing::beam;
using testing::sensor_at;

// A 20 x 10 map of 0.1 m cells at (-1, -0.5): a wall at column 15, unknown in the last two
// rows left of it.
OccupancyMap test_map() {
  OccupancyMap m;
  m.width = 20;
  m.height = 10;
  m.resolution = 0.1;
  m.origin = {-1.0, -0.5};
  m.data.assign(200, 0);
  for (int y = 0; y < 10; ++y) m.data[y * 20 + 15] = 100;
  for (int x = 0; x < 15; ++x) m.data[8 * 20 + x] = m.data[9 * 20 + x] = -1;
  m.data[3 * 20 + 2] = 99;  // Below the lethal threshold: free.
  return m;
}

CostmapConfig global_config() {
  CostmapConfig c;
  c.footprint = core::Footprint::circle(0.1);
  c.inflation.inflation_radius = 0.3;
  c.inflation.cost_scaling_factor = 5.0;
  return c;
}

uint8_t cost_at(const LayeredCostmap& cm, double x, double y) { return cm.view().cost_at(x, y); }

TEST(LayeredCostmap, GlobalTakesTheStaticMap) {
  LayeredCostmap cm(global_config());
  cm.set_static_map(test_map());
  cm.update();
  const core::GridGeometry& g = cm.geometry();
  EXPECT_EQ(g.size_x, 20);
  EXPECT_EQ(g.size_y, 10);
  EXPECT_DOUBLE_EQ(g.resolution, 0.1);
  EXPECT_EQ(g.origin, Eigen::Vector2d(-1.0, -0.5));
  EXPECT_EQ(cost_at(cm, 0.55, 0.0), kLethalObstacle);                 // Column 15.
  EXPECT_EQ(cost_at(cm, 0.45, 0.0), kInscribedInflatedObstacle);      // 0.1 m away.
  EXPECT_EQ(cost_at(cm, 0.35, 0.0), cm.inflation_law()->cost(0.2));   // 0.2 m away.
  EXPECT_EQ(cost_at(cm, -0.75, -0.15), kFreeSpace);                    // The 99.
  EXPECT_EQ(cost_at(cm, -0.5, 0.35), kNoInformation);                  // Row 8: unknown.
  EXPECT_EQ(cost_at(cm, 0.45, 0.35), kInscribedInflatedObstacle) << "inscribed beats unknown";
}

TEST(LayeredCostmap, UnknownSpaceCanBeTreatedAsFree) {
  CostmapConfig c = global_config();
  c.static_layer.track_unknown_space = false;
  LayeredCostmap cm(c);
  cm.set_static_map(test_map());
  cm.update();
  EXPECT_EQ(cost_at(cm, -0.5, 0.35), kFreeSpace);
}

TEST(LayeredCostmap, LethalThreshold) {
  CostmapConfig c = global_config();
  c.static_layer.lethal_threshold = 65;
  LayeredCostmap cm(c);
  cm.set_static_map(test_map());
  cm.update();
  EXPECT_EQ(cost_at(cm, -0.75, -0.15), kLethalObstacle);
}

std::string map_error(const OccupancyMap& m, LayeredCostmap& cm) {
  try {
    cm.set_static_map(m);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(LayeredCostmap, BadMapsAreRejectedAndTheLastGoodOneStays) {
  LayeredCostmap cm(global_config());
  cm.set_static_map(test_map());
  cm.update();
  const std::vector<uint8_t> before = cm.costs();
  OccupancyMap m = test_map();
  m.resolution = 0.0;
  EXPECT_NE(map_error(m, cm).find("resolution 0 is not positive"), std::string::npos);
  m.resolution = -0.05;
  EXPECT_NE(map_error(m, cm).find("resolution -0.05 is not positive"), std::string::npos);
  m = test_map();
  m.data.pop_back();
  EXPECT_NE(map_error(m, cm).find("data has 199 values but width x height is 20 x 10 = 200"),
            std::string::npos);
  m = test_map();
  m.width = 0;
  m.data.clear();
  EXPECT_NE(map_error(m, cm).find("empty"), std::string::npos);
  cm.update();
  EXPECT_EQ(cm.costs(), before);
  EXPECT_EQ(cm.geometry().size_x, 20);
}

TEST(LayeredCostmap, ANewMapOfTheSameShapeUpdatesOnlyWhatChanged) {
  LayeredCostmap cm(global_config());
  cm.set_static_map(test_map());
  cm.update();
  OccupancyMap m = test_map();
  m.data[5 * 20 + 5] = 100;
  cm.set_static_map(m);
  ASSERT_TRUE(cm.update());
  EXPECT_EQ(cost_at(cm, -0.45, 0.05), kLethalObstacle);
  EXPECT_EQ(cost_at(cm, 0.55, 0.0), kLethalObstacle);
  EXPECT_FALSE(cm.update()) << "nothing changed since";
}

TEST(LayeredCostmap, LaserUncoversUnknownStaticSpaceAndAddsObstacles) {
  LayeredCostmap cm(global_config());
  cm.set_static_map(test_map());
  cm.update();
  // From (-0.95, 0.35) along +x through the unknown row 8 to 1.0 m: free, then an obstacle.
  cm.insert_scan(beam(1.0f), sensor_at(-0.95, 0.35));
  cm.update();
  EXPECT_EQ(cost_at(cm, -0.75, 0.35), kFreeSpace);
  EXPECT_EQ(cost_at(cm, 0.05, 0.35), kLethalObstacle);
  EXPECT_EQ(cost_at(cm, -0.05, 0.35), kInscribedInflatedObstacle);
  EXPECT_EQ(cost_at(cm, -0.75, 0.45), kNoInformation) << "row 9 was not seen";
  // A beam through the static wall does not clear it.
  cm.insert_scan(beam(1.5f), sensor_at(-0.05, 0.05));
  cm.update();
  EXPECT_EQ(cost_at(cm, 0.55, 0.05), kLethalObstacle);
}

TEST(LayeredCostmap, ClearingForgetsObstaclesAndKeepsTheMap) {
  LayeredCostmap cm(global_config());
  cm.set_static_map(test_map());
  cm.insert_scan(beam(1.0f), sensor_at(-0.95, 0.05));
  cm.update();
  ASSERT_EQ(cost_at(cm, 0.05, 0.05), kLethalObstacle);
  cm.clear_obstacles();
  cm.update();
  EXPECT_EQ(cost_at(cm, 0.05, 0.05), kFreeSpace);
  EXPECT_EQ(cost_at(cm, 0.55, 0.05), kLethalObstacle);
}

TEST(LayeredCostmap, ClearingAllButADiscKeepsItsObstaclesAndTheMap) {
  LayeredCostmap cm(global_config());
  cm.set_static_map(test_map());
  cm.insert_scan(beam(0.3f), sensor_at(-0.95, 0.05));
  cm.insert_scan(beam(1.0f), sensor_at(-0.95, 0.15));
  cm.update();
  ASSERT_EQ(cost_at(cm, -0.65, 0.05), kLethalObstacle);
  ASSERT_EQ(cost_at(cm, 0.05, 0.15), kLethalObstacle);
  cm.clear_obstacles_except_within({-0.95, 0.05}, 0.5);
  cm.update();
  EXPECT_EQ(cost_at(cm, -0.65, 0.05), kLethalObstacle) << "within the disc";
  EXPECT_EQ(cost_at(cm, -0.75, 0.05), kInscribedInflatedObstacle) << "and its inflation";
  EXPECT_EQ(cost_at(cm, 0.05, 0.15), kFreeSpace) << "outside the disc";
  EXPECT_EQ(cost_at(cm, 0.55, 0.05), kLethalObstacle) << "the static wall";
  EXPECT_THROW(cm.clear_obstacles_except_within({-0.95, 0.05}, -0.1), std::invalid_argument);
}

TEST(LayeredCostmap, RollingWindowFollowsTheRobotAndKeepsMarksInView) {
  CostmapConfig c = global_config();
  c.rolling_window = true;
  c.static_layer.enabled = false;
  c.width = c.height = 5.0;
  c.resolution = 0.05;
  c.global_frame = "odom";
  LayeredCostmap cm(c);
  cm.update_origin(0.0, 0.0);
  EXPECT_EQ(cm.geometry().size_x, 100);
  EXPECT_NEAR(cm.geometry().origin.x(), -2.5, 1e-9);
  cm.insert_scan(beam(1.0f), sensor_at(0.01, 0.01));
  cm.insert_scan(beam(2.0f, M_PI), sensor_at(0.01, 0.01));
  cm.update();
  ASSERT_EQ(cost_at(cm, 1.01, 0.01), kLethalObstacle);
  ASSERT_EQ(cost_at(cm, -1.99, 0.01), kLethalObstacle);
  // The robot drives 1.03 m along +x: the window moves by 21 cells.
  EXPECT_TRUE(cm.update_origin(1.03, 0.0));
  EXPECT_FALSE(cm.update_origin(1.04, 0.0)) << "less than half a cell further";
  cm.update();
  EXPECT_NEAR(cm.geometry().origin.x(), -2.5 + 21 * 0.05, 1e-9);
  EXPECT_EQ(cost_at(cm, 1.01, 0.01), kLethalObstacle) << "stays in view, stays marked";
  EXPECT_EQ(cost_at(cm, 0.96, 0.01), kInscribedInflatedObstacle);
  EXPECT_EQ(cost_at(cm, -1.99, 0.01), kNoInformation) << "left the window";
  EXPECT_EQ(cm.view().cost_at(3.5, 0.01), kFreeSpace) << "new cells start free, not unknown";
  // Back: the left mark is forgotten.
  cm.update_origin(0.0, 0.0);
  cm.update();
  EXPECT_EQ(cost_at(cm, -1.99, 0.01), kFreeSpace);
  EXPECT_EQ(cost_at(cm, 1.01, 0.01), kLethalObstacle);
}

TEST(LayeredCostmap, SnapshotsDoNotChangeAndViewsCheckFootprints) {
  CostmapConfig c = global_config();
  c.static_layer.enabled = false;
  c.width = c.height = 4.0;
  c.origin_x = c.origin_y = -2.0;
  LayeredCostmap cm(c);
  cm.insert_scan(beam(1.0f), sensor_at(0.01, 0.01));
  cm.update();
  const auto snapshot = cm.snapshot();
  const auto view = share_view(snapshot);
  ASSERT_EQ(view->cost_at(1.01, 0.01), kLethalObstacle);
  EXPECT_EQ(view->frame_id(), "map");
  ASSERT_TRUE(view->inflation());
  EXPECT_DOUBLE_EQ(view->inflation()->inscribed_radius, 0.1);
  cm.clear_obstacles();
  cm.update();
  EXPECT_EQ(cost_at(cm, 1.01, 0.01), kFreeSpace);
  EXPECT_EQ(view->cost_at(1.01, 0.01), kLethalObstacle) << "the snapshot kept its costs";
  EXPECT_GT(cm.version(), snapshot->version());
  const core::Footprint fp = core::Footprint::circle(0.1);
  const core::FootprintChecker check(*view, fp);
  EXPECT_TRUE(check.collides(0.97, 0.0, 0.0));
  EXPECT_FALSE(check.collides(0.5, 0.0, 0.0));
}

TEST(LayeredCostmap, BadConfigurationsNameTheField) {
  CostmapConfig c = global_config();
  c.obstacle.max_obstacle_height = -1.0;
  try {
    LayeredCostmap cm(c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("obstacle_layer.max_obstacle_height"), std::string::npos);
  }
  c = global_config();
  c.resolution = 0.0;
  EXPECT_THROW(LayeredCostmap{c}, std::invalid_argument);
}

}  // namespace
}  // namespace veer::costmap
