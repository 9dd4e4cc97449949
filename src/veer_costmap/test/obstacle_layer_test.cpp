// The obstacle layer: marking and clearing on hand-made scans, +inf, NaN and -inf, the ranges,
// the height band, the octree's inner nodes, bad scans, the rolling window, and clearing all
// but a disc.
#include "veer_costmap/obstacle_layer.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "test_scans.hpp"

namespace veer::costmap {
namespace {

using testing::beam;
using testing::kInf;
using testing::make_scan;
using testing::sensor_at;
using Column = ObstacleLayer::Column;

class ObstacleLayerTest : public ::testing::Test {
 protected:
  ObstacleLayerConfig config() const {
    ObstacleLayerConfig c;
    c.obstacle_max_range = 2.5;
    c.raytrace_max_range = 3.0;
    return c;
  }
  // The column under world point (x, y).
  Column at(const ObstacleLayer& layer, double x, double y) const {
    int mx = 0, my = 0;
    if (!layer.geometry().world_to_map(x, y, mx, my)) {
      ADD_FAILURE() << x << ", " << y << " is off the window";
      return Column::Unknown;
    }
    return layer.column(mx, my);
  }
  std::vector<std::size_t> changed;
};

TEST_F(ObstacleLayerTest, MarksTheEndPointAndClearsUpToIt) {
  ObstacleLayer layer(config(), testing::window());
  const ScanInsertStats stats = layer.insert_scan(beam(1.0f), sensor_at(0.01, 0.01), changed);
  EXPECT_EQ(stats.beams_used, 1);
  EXPECT_EQ(at(layer, 1.01, 0.01), Column::Occupied);
  EXPECT_EQ(at(layer, 0.01, 0.01), Column::Free);
  EXPECT_EQ(at(layer, 0.51, 0.01), Column::Free);
  EXPECT_EQ(at(layer, 0.96, 0.01), Column::Free);
  EXPECT_EQ(at(layer, 1.06, 0.01), Column::Unknown);
  EXPECT_EQ(at(layer, 0.51, 0.11), Column::Unknown);
  // Every column that changed was reported once: 20 free cells and the hit.
  EXPECT_EQ(changed.size(), 21u);
  EXPECT_EQ(stats.cells_updated, 21);
}

TEST_F(ObstacleLayerTest, BeamsAlongOtherDirectionsAndSensorYaw) {
  ObstacleLayer layer(config(), testing::window());
  // The beam at +90 degrees from a sensor turned by +90 degrees points along -x.
  layer.insert_scan(beam(1.2f, M_PI / 2), sensor_at(0.01, 0.01, 0.1, M_PI / 2), changed);
  EXPECT_EQ(at(layer, -1.19, 0.01), Column::Occupied);
  EXPECT_EQ(at(layer, -0.5, 0.01), Column::Free);
  EXPECT_EQ(at(layer, 0.5, 0.01), Column::Unknown);
}

TEST_F(ObstacleLayerTest, ClearsAnObstacleOnceBeamsPassThroughItOften) {
  ObstacleLayerConfig c = config();
  ObstacleLayer layer(c, testing::window(6.0));
  layer.insert_scan(beam(1.0f), sensor_at(0.01, 0.01), changed);
  ASSERT_EQ(at(layer, 1.01, 0.01), Column::Occupied);
  // Log-odds: one hit adds l(0.7), each miss adds l(0.4) < 0; free once the sum is <= 0.
  auto logit = [](double p) { return std::log(p / (1.0 - p)); };
  const int misses_needed =
      static_cast<int>(std::floor(logit(c.hit_probability) / -logit(c.miss_probability))) + 1;
  ASSERT_EQ(misses_needed, 3);
  for (int i = 1; i <= misses_needed; ++i) {
    layer.insert_scan(beam(2.0f), sensor_at(0.01, 0.01), changed);
    EXPECT_EQ(at(layer, 1.01, 0.01), i < misses_needed ? Column::Occupied : Column::Free) << i;
  }
  EXPECT_EQ(at(layer, 2.01, 0.01), Column::Occupied);
}

TEST_F(ObstacleLayerTest, ClampingBoundsHowLongAnObstacleLasts) {
  ObstacleLayerConfig c = config();
  c.clamping_max = 0.8;  // l(0.8) = 1.386: two misses of l(0.4) = -0.405 are not enough.
  ObstacleLayer layer(c, testing::window());
  for (int i = 0; i < 20; ++i) layer.insert_scan(beam(1.0f), sensor_at(0.01, 0.01), changed);
  int misses = 0;
  while (at(layer, 1.01, 0.01) == Column::Occupied && misses < 100) {
    layer.insert_scan(beam(2.0f), sensor_at(0.01, 0.01), changed);
    ++misses;
  }
  EXPECT_EQ(misses, 4);  // ceil(1.386 / 0.405) = 4, whatever the 20 hits.
}

TEST_F(ObstacleLayerTest, InfinityClearsUpToTheRaytraceRangeAndMarksNothing) {
  ObstacleLayer layer(config(), testing::window(8.0));
  layer.insert_scan(beam(kInf), sensor_at(0.01, 0.01), changed);
  EXPECT_EQ(at(layer, 1.0, 0.01), Column::Free);
  EXPECT_EQ(at(layer, 2.99, 0.01), Column::Free);
  EXPECT_EQ(at(layer, 3.06, 0.01), Column::Unknown);
  for (std::size_t i = 0; i < layer.geometry().cell_count(); ++i) {
    ASSERT_NE(layer.column(i), Column::Occupied);
  }
}

TEST_F(ObstacleLayerTest, NanAndMinusInfinityAreIgnored) {
  ObstacleLayer layer(config(), testing::window());
  const ScanInsertStats stats =
      layer.insert_scan(make_scan({NAN, -kInf, NAN}), sensor_at(0.01, 0.01), changed);
  EXPECT_EQ(stats.beams_used, 0);
  EXPECT_EQ(stats.cells_updated, 0);
  EXPECT_TRUE(changed.empty());
  EXPECT_EQ(layer.octree().size(), 0u);
}

TEST_F(ObstacleLayerTest, ReadingsOutsideTheScanLimitsAreIgnored) {
  ObstacleLayer layer(config(), testing::window());
  LaserScan s = make_scan({0.05f, 31.0f});
  const ScanInsertStats stats = layer.insert_scan(s, sensor_at(0.01, 0.01), changed);
  EXPECT_EQ(stats.beams_used, 0);
}

TEST_F(ObstacleLayerTest, FarEndPointsClearButDoNotMark) {
  ObstacleLayer layer(config(), testing::window(10.0));
  // 2.8 m: beyond the marking range, within the raytrace range: clears up to the hit's cell.
  layer.insert_scan(beam(2.8f), sensor_at(0.01, 0.01), changed);
  EXPECT_EQ(at(layer, 2.7, 0.01), Column::Free);
  EXPECT_EQ(at(layer, 2.81, 0.01), Column::Unknown);
  // 4 m: beyond the raytrace range: clears up to 3 m only.
  layer.insert_scan(beam(4.0f, M_PI / 2), sensor_at(0.01, 0.01), changed);
  EXPECT_EQ(at(layer, 0.01, 2.95), Column::Free);
  EXPECT_EQ(at(layer, 0.01, 3.2), Column::Unknown);
  EXPECT_EQ(at(layer, 0.01, 4.01), Column::Unknown);
}

TEST_F(ObstacleLayerTest, OnlyTheHeightBandIsProjected) {
  ObstacleLayerConfig c = config();
  c.min_obstacle_height = 0.0;
  c.max_obstacle_height = 1.0;
  ObstacleLayer layer(c, testing::window());
  layer.insert_scan(beam(1.0f), sensor_at(0.01, 0.01, 1.5), changed);
  EXPECT_TRUE(changed.empty());
  EXPECT_EQ(at(layer, 1.01, 0.01), Column::Unknown);
  EXPECT_GT(layer.octree().size(), 0u) << "the octree keeps the scan";
  layer.insert_scan(beam(1.0f), sensor_at(0.01, 0.01, 0.5), changed);
  EXPECT_EQ(at(layer, 1.01, 0.01), Column::Occupied);
}

TEST_F(ObstacleLayerTest, OctreeCellsAndInnerNodesAreConsistent) {
  ObstacleLayer layer(config(), testing::window());
  std::vector<float> ranges;
  for (int i = 0; i < 360; ++i) ranges.push_back(1.0f + 0.8f * std::sin(i * 0.1f));
  const LaserScan scan = make_scan(ranges, -M_PI, 2 * M_PI / 360);
  for (int k = 0; k < 3; ++k) layer.insert_scan(scan, sensor_at(0.01 * k, 0.02, 0.1), changed);
  const octomap::OcTree& tree = layer.octree();
  std::size_t leaves = 0, inner = 0;
  for (auto it = tree.begin_tree(), end = tree.end_tree(); it != end; ++it) {
    if (it.isLeaf()) {
      ++leaves;
      ASSERT_EQ(it.getDepth(), tree.getTreeDepth()) << "no pruning under lazy updates";
    } else {
      ++inner;
      ASSERT_FLOAT_EQ(it->getLogOdds(), it->getMaxChildLogOdds()) << "inner node at depth "
                                                                   << it.getDepth();
    }
  }
  EXPECT_GT(leaves, 500u);
  EXPECT_GT(inner, 100u);
  // Each leaf's occupancy matches its projected column (the sensor's z is in the band).
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const double x = it.getX() + layer.geometry().origin.x();
    const double y = it.getY() + layer.geometry().origin.y();
    int mx, my;
    ASSERT_TRUE(layer.geometry().world_to_map(x, y, mx, my));
    EXPECT_EQ(layer.column(mx, my), tree.isNodeOccupied(*it) ? Column::Occupied : Column::Free);
  }
}

TEST_F(ObstacleLayerTest, BadScansAreRejectedWithTheReasonAndChangeNothing) {
  ObstacleLayer layer(config(), testing::window());
  layer.insert_scan(beam(1.0f), sensor_at(0.01, 0.01), changed);
  const std::size_t before = layer.octree().size();
  LaserScan bad = make_scan({1.0f, 1.0f, 1.0f});
  bad.angle_max = bad.angle_min + 10 * bad.angle_increment;
  try {
    layer.insert_scan(bad, sensor_at(0.01, 0.01), changed);
    FAIL() << "a scan whose ranges do not match its angles must be rejected";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ranges has 3 values"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("give 11"), std::string::npos) << e.what();
  }
  EXPECT_EQ(layer.octree().size(), before);
  EXPECT_EQ(at(layer, 1.01, 0.01), Column::Occupied);
  EXPECT_THROW(layer.insert_scan(beam(1.0f), sensor_at(NAN, 0.0), changed),
               std::invalid_argument);
  EXPECT_THROW(layer.insert_scan(beam(1.0f), sensor_at(0.0, 0.0, 1e6), changed),
               std::invalid_argument);
}

TEST_F(ObstacleLayerTest, MovingTheWindowKeepsWhatStaysInViewAndForgetsTheRest) {
  ObstacleLayer layer(config(), testing::window());
  layer.insert_scan(beam(1.0f), sensor_at(0.01, 0.01), changed);           // Mark at x = +1.
  layer.insert_scan(beam(1.5f, M_PI), sensor_at(0.01, 0.01), changed);     // Mark at x = -1.5.
  ASSERT_EQ(at(layer, -1.49, 0.01), Column::Occupied);
  // 0.8 m to +x: the window now spans [-1.2, 2.8); the mark at -1.5 leaves it.
  layer.move_origin(16, 0);
  EXPECT_NEAR(layer.geometry().origin.x(), -1.2, 1e-9);
  EXPECT_EQ(at(layer, 1.01, 0.01), Column::Occupied);
  EXPECT_EQ(at(layer, 0.51, 0.01), Column::Free);
  EXPECT_EQ(at(layer, 2.7, 0.01), Column::Unknown);
  // Back again: the mark at -1.5 was forgotten, not kept.
  layer.move_origin(-16, 0);
  EXPECT_EQ(at(layer, -1.49, 0.01), Column::Unknown);
  EXPECT_EQ(at(layer, 1.01, 0.01), Column::Occupied);
  // Keys still line up after moving: a new scan marks where it should and clears the old mark.
  layer.move_origin(10, -6);
  for (int i = 0; i < 3; ++i) layer.insert_scan(beam(2.0f), sensor_at(0.01, 0.01), changed);
  EXPECT_EQ(at(layer, 1.01, 0.01), Column::Free);
  EXPECT_EQ(at(layer, 2.01, 0.01), Column::Occupied);
  // A jump farther than the window forgets everything.
  layer.move_origin(200, 0);
  for (std::size_t i = 0; i < layer.geometry().cell_count(); ++i) {
    ASSERT_EQ(layer.column(i), Column::Unknown);
  }
  EXPECT_EQ(layer.octree().size(), 0u);
}

TEST_F(ObstacleLayerTest, ClearingAllButADiscKeepsTheDiscAsItWas) {
  ObstacleLayer layer(config(), testing::window());
  // Marks 0.3 m and 1.2 m ahead (+x) and 0.3 m behind (-x), in a window moved by a few cells
  // so that the kept leaves' keys are not the anchor's.
  layer.move_origin(3, -2);
  layer.insert_scan(beam(0.3f), sensor_at(0.01, 0.01), changed);
  layer.insert_scan(beam(1.2f, M_PI / 2), sensor_at(0.01, 0.01), changed);
  layer.insert_scan(beam(0.3f, M_PI), sensor_at(0.01, 0.01), changed);
  ASSERT_EQ(at(layer, 0.31, 0.01), Column::Occupied);
  ASSERT_EQ(at(layer, 0.01, 1.21), Column::Occupied);
  ASSERT_EQ(at(layer, -0.29, 0.01), Column::Occupied);
  ASSERT_EQ(at(layer, 0.01, 0.61), Column::Free);

  layer.clear_except_within({0.01, 0.01}, 0.5);
  EXPECT_EQ(at(layer, 0.31, 0.01), Column::Occupied) << "within the disc: kept";
  EXPECT_EQ(at(layer, -0.29, 0.01), Column::Occupied) << "within the disc: kept";
  EXPECT_EQ(at(layer, 0.16, 0.01), Column::Free) << "free within the disc: kept too";
  EXPECT_EQ(at(layer, 0.01, 1.21), Column::Unknown) << "outside: forgotten";
  EXPECT_EQ(at(layer, 0.01, 0.61), Column::Unknown) << "outside: forgotten";
  // The octree holds the kept leaves only, with their occupancy (its x and y are the world's
  // less the window's first origin).
  std::size_t occupied = 0;
  const Eigen::Vector2d anchor = testing::window().origin;
  for (auto it = layer.octree().begin_leafs(); it != layer.octree().end_leafs(); ++it) {
    const Eigen::Vector2d w = Eigen::Vector2d(it.getX(), it.getY()) + anchor;
    EXPECT_LE((w - Eigen::Vector2d(0.01, 0.01)).norm(), 0.5 + 0.04) << w.transpose();
    if (layer.octree().isNodeOccupied(*it)) ++occupied;
  }
  EXPECT_EQ(occupied, 2u);
  // The kept cells go on as any other: beams through them clear them, new scans mark and
  // clear where they should.
  for (int i = 0; i < 12; ++i) layer.insert_scan(beam(1.0f), sensor_at(0.01, 0.01), changed);
  EXPECT_EQ(at(layer, 0.31, 0.01), Column::Free);
  EXPECT_EQ(at(layer, 1.01, 0.01), Column::Occupied);
  EXPECT_EQ(at(layer, -0.29, 0.01), Column::Occupied);

  // A radius of 0 keeps nothing but a cell centred on the point; bad arguments are named.
  layer.clear_except_within({5.0, 5.0}, 0.0);
  for (std::size_t i = 0; i < layer.geometry().cell_count(); ++i) {
    ASSERT_EQ(layer.column(i), Column::Unknown);
  }
  try {
    layer.clear_except_within({0.0, NAN}, 0.5);
    FAIL() << "a NaN centre was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("centre"), std::string::npos) << e.what();
  }
  try {
    layer.clear_except_within({0.0, 0.0}, -1.0);
    FAIL() << "a negative radius was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("radius"), std::string::npos) << e.what();
  }
  EXPECT_THROW(layer.clear_except_within({0.0, 0.0}, INFINITY), std::invalid_argument);
}

TEST_F(ObstacleLayerTest, ALongDriveKeepsTheOctreeBounded) {
  ObstacleLayer layer(config(), testing::window(2.0));
  std::vector<float> ranges(90, 0.8f);
  const LaserScan scan = make_scan(ranges, -M_PI, 2 * M_PI / 90);
  // 60 m along +x, a cell a step, scanning all the way.
  std::size_t largest = 0;
  for (int step = 0; step < 1200; ++step) {
    layer.move_origin(1, 0);
    const double x = layer.geometry().origin.x() + 1.0;
    layer.insert_scan(scan, sensor_at(x + 0.01, 0.01), changed);
    largest = std::max(largest, layer.octree().size());
  }
  EXPECT_LE(largest, 4 * layer.geometry().cell_count() + 1024 + 2000);
  // What is in view now is right: the ring of marks around the sensor.
  const double x = layer.geometry().origin.x() + 1.0;
  EXPECT_EQ(at(layer, x + 0.01 + 0.79, 0.01), Column::Occupied);
  EXPECT_EQ(at(layer, x + 0.01 + 0.4, 0.01), Column::Free);
}

}  // namespace
}  // namespace veer::costmap
