// Each kind of bad world file names the right key and line.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "veer_sim/world_loader.hpp"

namespace veer::sim {
namespace {

// A good world; each case swaps one line (1-based) for something bad.
const std::vector<std::string> kGood = {
    "name: good",                                                          // 1
    "frame: map",                                                          // 2
    "bounds: {xmin: 0.0, ymin: 0.0, xmax: 10.0, ymax: 6.0}",               // 3
    "walls: true",                                                         // 4
    "robot:",                                                              // 5
    "  profile: paper",                                                    // 6
    "  start: {x: 1.0, y: 3.0, yaw: 0.0}",                                 // 7
    "goal: {x: 9.0, y: 3.0, xy_tolerance: 0.25}",                          // 8
    "limits: {time_s: 60}",                                                // 9
    "obstacles:",                                                          // 10
    "  - {type: circle, x: 3.0, y: 3.1, radius: 0.25}",                    // 11
    "  - {type: rectangle, x: 4.8, y: 2.4, width: 0.6, height: 0.6}",      // 12
    "dynamic_obstacles:",                                                  // 13
    "  - {type: circle, radius: 0.3, speed: 0.3, waypoints: [[8, 3], [2, 3]], mode: loop}",  // 14
};

std::string with_line(int line, const std::string& text) {
  std::string yaml;
  for (size_t i = 0; i < kGood.size(); ++i) {
    yaml += (static_cast<int>(i) + 1 == line ? text : kGood[i]) + "\n";
  }
  return yaml;
}

struct BadCase {
  const char* what;
  int line;               // The line replaced.
  const char* text;       // Its new text.
  int error_line;         // The line the error must name.
  const char* key;        // The key it must name.
};

const BadCase kBadCases[] = {
    {"missing robot.start", 7, "  profile: barn", 5, "robot.start"},
    {"missing goal", 8, "", 1, "goal"},
    {"missing goal.x", 8, "goal: {y: 3.0}", 8, "goal.x"},
    {"missing start yaw", 7, "  start: {x: 1.0, y: 3.0}", 7, "robot.start.yaw"},
    {"missing name", 1, "", 2, "name"},
    {"unknown obstacle type", 12, "  - {type: star, x: 1, y: 1}", 12, "obstacles[1].type"},
    {"polygon with 2 points", 12, "  - {type: polygon, points: [[1, 1], [2, 1]]}", 12,
     "obstacles[1].points"},
    {"zero radius", 11, "  - {type: circle, x: 3.0, y: 3.1, radius: 0}", 11, "obstacles[0].radius"},
    {"negative width", 12, "  - {type: rectangle, x: 4.8, y: 2.4, width: -1, height: 0.6}", 12,
     "obstacles[1].width"},
    {"zero height", 12, "  - {type: rectangle, x: 4.8, y: 2.4, width: 1, height: 0.0}", 12,
     "obstacles[1].height"},
    {"zero thickness", 12, "  - {type: segment, from: [1, 1], to: [2, 2], thickness: 0}", 12,
     "obstacles[1].thickness"},
    {"zero xy_tolerance", 8, "goal: {x: 9.0, y: 3.0, xy_tolerance: 0}", 8, "goal.xy_tolerance"},
    {"zero speed", 14, "  - {type: circle, radius: 0.3, speed: 0, waypoints: [[8, 3], [2, 3]]}", 14,
     "dynamic_obstacles[0].speed"},
    {"negative moving radius", 14, "  - {type: circle, radius: -0.3, speed: 1, waypoints: [[8, 3], [2, 3]]}",
     14, "dynamic_obstacles[0].radius"},
    {"a word for a number", 8, "goal: {x: nine, y: 3.0}", 8, "goal.x"},
    {"a list for a number", 9, "limits: {time_s: [60]}", 9, "limits.time_s"},
    {"a word in a point", 12, "  - {type: polygon, points: [[1, 1], [2, a], [1, 2]]}", 12,
     "obstacles[1].points[1][1]"},
    {"unknown mode", 14, "  - {type: circle, radius: 0.3, speed: 0.3, waypoints: [[8, 3], [2, 3]], mode: bounce}",
     14, "dynamic_obstacles[0].mode"},
    {"one waypoint", 14, "  - {type: circle, radius: 0.3, speed: 0.3, waypoints: [[8, 3]]}", 14,
     "dynamic_obstacles[0].waypoints"},
    {"frame other than map", 2, "frame: odom", 2, "frame"},
    {"unknown profile", 6, "  profile: turtle", 6, "robot.profile"},
    {"xmin not below xmax", 3, "bounds: {xmin: 10.0, ymin: 0.0, xmax: 10.0, ymax: 6.0}", 3, "bounds"},
    {"ymin above ymax", 3, "bounds: {xmin: 0.0, ymin: 7.0, xmax: 10.0, ymax: 6.0}", 3, "bounds"},
    {"start inside an obstacle", 11, "  - {type: circle, x: 1.2, y: 3.0, radius: 0.25}", 7,
     "robot.start"},
    {"start inside a wall", 7, "  start: {x: 0.05, y: 3.0, yaw: 0.0}", 7, "robot.start"},
    {"unknown top-level key", 9, "limitz: {time_s: 60}", 9, "limitz"},
    {"unknown key in goal", 8, "goal: {x: 9.0, y: 3.0, tolerance: 0.25}", 8, "goal.tolerance"},
    {"unknown key in an obstacle", 11, "  - {type: circle, x: 3.0, y: 3.1, radius: 0.25, z: 1}", 11,
     "obstacles[0].z"},
    {"unknown key in robot", 6, "  colour: red", 6, "robot.colour"},
    {"rectangle key on a circle", 11, "  - {type: circle, x: 3.0, y: 3.1, radius: 0.25, yaw: 1}", 11,
     "obstacles[0].yaw"},
    {"walls without bounds", 3, "", 4, "walls"},
    {"walls not a bool", 4, "walls: maybe", 4, "walls"},
    {"malformed YAML", 8, "goal: {x: 9.0, y: 3.0", 9, ""},
};

class BadWorld : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadWorld, NamesKeyAndLine) {
  const BadCase& c = GetParam();
  try {
    parse_world(with_line(c.line, c.text), "bad.yaml");
    FAIL() << c.what << ": no error";
  } catch (const WorldError& e) {
    EXPECT_EQ(e.key(), c.key) << c.what << ": " << e.what();
    EXPECT_EQ(e.line(), c.error_line) << c.what << ": " << e.what();
    const std::string prefix = "bad.yaml:" + std::to_string(c.error_line) + ": '" + c.key + "': ";
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(WorldLoader, BadWorld, ::testing::ValuesIn(kBadCases));

TEST(WorldLoaderErrors, TheGoodWorldLoads) {
  EXPECT_NO_THROW(parse_world(with_line(0, ""), "good.yaml"));
}

TEST(WorldLoaderErrors, MissingFile) {
  try {
    load_world("/nonexistent/world.yaml");
    FAIL() << "no error";
  } catch (const WorldError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/world.yaml");
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/world.yaml:0: '': ", 0), 0u) << e.what();
  }
}

TEST(WorldLoaderErrors, BlockMapsReportTheirOwnKeyLine) {
  const std::string yaml =
      "name: block\n"       // 1
      "robot:\n"            // 2
      "  start:\n"          // 3
      "    x: 1.0\n"        // 4
      "    y: 3.0\n"        // 5
      "goal:\n"             // 6
      "  y: 3.0\n";         // 7
  try {
    parse_world(yaml, "block.yaml");
    FAIL() << "no error";
  } catch (const WorldError& e) {
    EXPECT_EQ(e.key(), "robot.start.yaw") << e.what();
    EXPECT_EQ(e.line(), 3) << e.what();
  }
  try {
    parse_world("name: n\nrobot:\ngoal: {x: 1, y: 1}\n", "null.yaml");
    FAIL() << "no error";
  } catch (const WorldError& e) {
    EXPECT_EQ(e.key(), "robot") << e.what();
    EXPECT_EQ(e.line(), 2) << e.what();
  }
}

TEST(WorldLoaderErrors, EmptyDocument) {
  EXPECT_THROW(parse_world("", "empty.yaml"), WorldError);
  EXPECT_THROW(parse_world("- 1\n- 2\n", "list.yaml"), WorldError);
}

}  // namespace
}  // namespace veer::sim
