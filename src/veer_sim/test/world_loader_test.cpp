// Every world shipped under shared/data loads, with its values as the YAML gives them.
#include "veer_sim/world_loader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace veer::sim {
namespace {

namespace fs = std::filesystem;

const fs::path kData = VEER_SHARED_DATA_DIR;

std::vector<fs::path> worlds_in(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

#define SKIP_WITHOUT_DATA()                                                       \
  if (!fs::is_directory(kData)) GTEST_SKIP() << "no shared data at " << kData

TEST(WorldLoader, LoadsEveryScenarioAndBarnWorld) {
  SKIP_WITHOUT_DATA();
  const auto scenarios = worlds_in(kData / "scenarios");
  const auto barn = worlds_in(kData / "barn");
  EXPECT_EQ(scenarios.size(), 3u);
  EXPECT_EQ(barn.size(), 50u);
  size_t obstacles = 0;
  for (const auto& files : {scenarios, barn}) {
    for (const auto& file : files) {
      SCOPED_TRACE(file.string());
      World w;
      ASSERT_NO_THROW(w = load_world(file.string()));
      EXPECT_EQ(w.name, file.stem().string());
      EXPECT_EQ(w.frame, "map");
      EXPECT_EQ(w.source_file, file.string());
      EXPECT_GT(w.time_limit_s, 0.0);
      obstacles += w.obstacles.size();
    }
  }
  EXPECT_EQ(obstacles, 13006u + 4u + 2u);  // 13006 in BARN, 4 in case 1, 2 in case 3.
}

TEST(WorldLoader, Barn000) {
  SKIP_WITHOUT_DATA();
  const World w = load_world((kData / "barn" / "barn_000.yaml").string());
  EXPECT_EQ(w.robot_profile, "barn");
  EXPECT_DOUBLE_EQ(w.start.x, -2.25);
  EXPECT_DOUBLE_EQ(w.start.y, 3.0);
  EXPECT_DOUBLE_EQ(w.start.yaw, 1.57);
  EXPECT_DOUBLE_EQ(w.goal.x, -2.25);
  EXPECT_DOUBLE_EQ(w.goal.y, 13.0);
  EXPECT_DOUBLE_EQ(w.goal.xy_tolerance, 1.0);
  EXPECT_FALSE(w.goal.yaw);
  EXPECT_DOUBLE_EQ(w.time_limit_s, 100.0);
  ASSERT_TRUE(w.reference_path_length);
  EXPECT_DOUBLE_EQ(*w.reference_path_length, 13.5923);
  EXPECT_FALSE(w.bounds);
  EXPECT_FALSE(w.walls);
  ASSERT_EQ(w.obstacles.size(), 209u);
  const auto& first = std::get<Circle>(w.obstacles.front().shape);
  EXPECT_DOUBLE_EQ(first.center.x(), -0.075);
  EXPECT_DOUBLE_EQ(first.center.y(), 0.075);
  EXPECT_DOUBLE_EQ(first.radius, 0.075);
  EXPECT_EQ(w.obstacles.front().line, 12);
  EXPECT_TRUE(w.dynamic_obstacles.empty());
}

TEST(WorldLoader, Barn288) {
  SKIP_WITHOUT_DATA();
  const World w = load_world((kData / "barn" / "barn_288.yaml").string());
  EXPECT_EQ(w.name, "barn_288");
  EXPECT_DOUBLE_EQ(*w.reference_path_length, 12.4863);
  EXPECT_EQ(w.obstacles.size(), 236u);
}

TEST(WorldLoader, PaperCase1) {
  SKIP_WITHOUT_DATA();
  const World w = load_world((kData / "scenarios" / "paper_case1.yaml").string());
  EXPECT_EQ(w.robot_profile, "paper");
  ASSERT_TRUE(w.bounds);
  EXPECT_DOUBLE_EQ(w.bounds->xmax, 10.0);
  EXPECT_DOUBLE_EQ(w.bounds->ymax, 6.0);
  EXPECT_TRUE(w.walls);
  EXPECT_EQ(w.wall_polygons().size(), 4u);
  EXPECT_DOUBLE_EQ(w.start.x, 1.0);
  EXPECT_DOUBLE_EQ(w.goal.x, 9.0);
  EXPECT_DOUBLE_EQ(w.goal.xy_tolerance, 0.25);
  EXPECT_DOUBLE_EQ(w.time_limit_s, 60.0);
  EXPECT_FALSE(w.reference_path_length);
  ASSERT_EQ(w.obstacles.size(), 4u);
  EXPECT_TRUE(std::holds_alternative<Circle>(w.obstacles[0].shape));
  // The second is the 0.6 m square centred (4.8, 2.4).
  const auto& square = std::get<Polygon>(w.obstacles[1].shape);
  ASSERT_EQ(square.points.size(), 4u);
  EXPECT_NEAR(square.points[0].x(), 4.5, 1e-12);
  EXPECT_NEAR(square.points[0].y(), 2.1, 1e-12);
  EXPECT_NEAR(square.points[2].x(), 5.1, 1e-12);
  EXPECT_NEAR(square.points[2].y(), 2.7, 1e-12);
}

TEST(WorldLoader, PaperCase2MovingObstacle) {
  SKIP_WITHOUT_DATA();
  const World w = load_world((kData / "scenarios" / "paper_case2.yaml").string());
  EXPECT_TRUE(w.obstacles.empty());
  ASSERT_EQ(w.dynamic_obstacles.size(), 1u);
  const auto& d = w.dynamic_obstacles[0];
  EXPECT_EQ(d.shape, DynamicObstacle::Shape::Rectangle);
  EXPECT_DOUBLE_EQ(d.width, 0.5);
  EXPECT_DOUBLE_EQ(d.height, 0.5);
  EXPECT_DOUBLE_EQ(d.speed, 0.3);
  EXPECT_EQ(d.mode, DynamicObstacle::Mode::Once);
  EXPECT_DOUBLE_EQ(d.start_time_s, 0.0);
  ASSERT_EQ(d.waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(d.waypoints[0].x(), 8.5);
  EXPECT_DOUBLE_EQ(d.waypoints[1].x(), 1.5);
}

TEST(WorldLoader, EveryDocumentedKeyAndDefault) {
  const World w = parse_world(R"(
name: all_keys
frame: map
bounds: {xmin: -1, ymin: -2, xmax: 10, ymax: 6}
walls: false
robot:
  profile: barn
  start: {x: 0, y: 0, yaw: 0.5}
goal: {x: 9, y: 3, yaw: 1.0, xy_tolerance: 0.3, yaw_tolerance: 0.2}
limits: {time_s: 30}
reference_path_length: 12.5
obstacles:
  - {type: circle, x: 3.0, y: 3.1, radius: 0.25}
  - {type: rectangle, x: 4.8, y: 2.4, width: 0.6, height: 0.6}
  - {type: polygon, points: [[1, 1], [2, 1], [1.5, 2]]}
  - {type: segment, from: [0, 5], to: [10, 5], thickness: 0.1}
dynamic_obstacles:
  - {type: circle, radius: 0.3, speed: 0.5, waypoints: [[5, 1], [5, 4], [6, 4]], mode: pingpong, start_time_s: 2}
  - {type: rectangle, width: 0.5, height: 0.4, speed: 0.3, waypoints: [[8.5, 3.0], [1.5, 3.0]]}
)", "all_keys.yaml");
  EXPECT_DOUBLE_EQ(w.bounds->ymin, -2.0);
  EXPECT_EQ(*w.goal.yaw, 1.0);
  EXPECT_EQ(*w.goal.yaw_tolerance, 0.2);
  EXPECT_DOUBLE_EQ(w.time_limit_s, 30.0);
  ASSERT_EQ(w.obstacles.size(), 4u);
  EXPECT_EQ(w.obstacles[3].line, 16);
  EXPECT_EQ(std::get<Polygon>(w.obstacles[2].shape).points.size(), 3u);
  ASSERT_EQ(w.dynamic_obstacles.size(), 2u);
  EXPECT_EQ(w.dynamic_obstacles[0].mode, DynamicObstacle::Mode::PingPong);
  EXPECT_DOUBLE_EQ(w.dynamic_obstacles[0].start_time_s, 2.0);
  EXPECT_EQ(w.dynamic_obstacles[1].mode, DynamicObstacle::Mode::Once);  // The default.

  const World minimal = parse_world(
      "name: m\nrobot: {start: {x: 0, y: 0, yaw: 0}}\ngoal: {x: 1, y: 1}\n", "m.yaml");
  EXPECT_EQ(minimal.frame, "map");
  EXPECT_EQ(minimal.robot_profile, "paper");
  EXPECT_DOUBLE_EQ(minimal.goal.xy_tolerance, 0.25);
  EXPECT_DOUBLE_EQ(minimal.time_limit_s, 60.0);
  EXPECT_FALSE(minimal.bounds);
  EXPECT_TRUE(minimal.obstacles.empty());
}

}  // namespace
}  // namespace veer::sim
