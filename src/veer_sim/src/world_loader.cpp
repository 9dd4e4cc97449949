#include "veer_sim/world_loader.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "veer_sim/geometry.hpp"

namespace veer::sim {

WorldError::WorldError(const std::string& file, int line, const std::string& key,
                       const std::string& reason)
    : std::runtime_error(file + ":" + std::to_string(line) + ": '" + key + "': " + reason),
      file_(file), line_(line), key_(key), reason_(reason) {}

namespace {

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string indexed(const std::string& path, size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

// Reads one document's nodes, turning every problem into a WorldError that names the file,
// the 1-based line and the dotted key.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  // The node's 1-based line, or `fallback` when yaml-cpp has no mark for it.
  static int line_of(const YAML::Node& node, int fallback = 0) {
    const int line = node.Mark().line;
    return line >= 0 ? line + 1 : fallback;
  }

  [[noreturn]] void fail(int line, const std::string& key, const std::string& reason) const {
    throw WorldError(file_, line, key, reason);
  }

  // Checks that `node` is a map whose keys are all in `allowed`.
  void check_map(const YAML::Node& node, const std::string& path, int owner_line,
                 std::initializer_list<const char*> allowed) const {
    if (!node.IsMap()) {
      fail(owner_line > 0 ? owner_line : line_of(node, 1), path, "expected a map");
    }
    for (const auto& entry : node) {
      const std::string key = entry.first.Scalar();
      bool known = false;
      for (const char* a : allowed) known = known || key == a;
      if (!known) fail(line_of(entry.first, line_of(node)), join(path, key), "unknown key");
    }
  }

  // The line of `key` in `map`, or the map's own line when it lacks the key. A missing key
  // is reported at the key that holds its map, as a block map's own mark is its first entry.
  static int key_line(const YAML::Node& map, const std::string& key) {
    if (map.IsMap()) {
      for (const auto& entry : map) {
        if (entry.first.Scalar() == key) return line_of(entry.first, line_of(map));
      }
    }
    return line_of(map, 1);
  }

  // `owner_line` is the line of the key that holds `map` (0: the map's own line).
  YAML::Node require(const YAML::Node& map, const std::string& path, const char* key,
                     int owner_line = 0) const {
    const YAML::Node node = map[key];
    if (!node) fail(owner_line > 0 ? owner_line : line_of(map, 1), join(path, key),
                    "missing required key");
    return node;
  }

  double number(const YAML::Node& node, const std::string& path) const {
    if (node.IsScalar()) {
      try {
        const double value = node.as<double>();
        if (std::isfinite(value)) return value;
      } catch (const YAML::Exception&) {
      }
    }
    fail(line_of(node), path, "expected a number");
  }

  double number(const YAML::Node& map, const std::string& path, const char* key) const {
    return number(require(map, path, key), join(path, key));
  }

  double positive(const YAML::Node& node, const std::string& path) const {
    const double value = number(node, path);
    if (value <= 0.0) fail(line_of(node), path, "must be greater than zero");
    return value;
  }

  double positive(const YAML::Node& map, const std::string& path, const char* key) const {
    return positive(require(map, path, key), join(path, key));
  }

  std::string text(const YAML::Node& node, const std::string& path) const {
    if (!node.IsScalar()) fail(line_of(node), path, "expected a string");
    return node.Scalar();
  }

  bool boolean(const YAML::Node& node, const std::string& path) const {
    if (node.IsScalar()) {
      try {
        return node.as<bool>();
      } catch (const YAML::Exception&) {
      }
    }
    fail(line_of(node), path, "expected true or false");
  }

  Eigen::Vector2d point(const YAML::Node& node, const std::string& path) const {
    if (!node.IsSequence() || node.size() != 2) fail(line_of(node), path, "expected [x, y]");
    return {number(node[0], indexed(path, 0)), number(node[1], indexed(path, 1))};
  }

  std::vector<Eigen::Vector2d> points(const YAML::Node& node, const std::string& path) const {
    if (!node.IsSequence()) fail(line_of(node), path, "expected a list of [x, y] points");
    std::vector<Eigen::Vector2d> result;
    for (size_t i = 0; i < node.size(); ++i) result.push_back(point(node[i], indexed(path, i)));
    return result;
  }

  Bounds bounds(const YAML::Node& node) const {
    check_map(node, "bounds", 0, {"xmin", "ymin", "xmax", "ymax"});
    const Bounds b{number(node, "bounds", "xmin"), number(node, "bounds", "ymin"),
                   number(node, "bounds", "xmax"), number(node, "bounds", "ymax")};
    if (b.xmin >= b.xmax) fail(line_of(node), "bounds", "xmin must be less than xmax");
    if (b.ymin >= b.ymax) fail(line_of(node), "bounds", "ymin must be less than ymax");
    return b;
  }

  void robot(const YAML::Node& node, int owner_line, World& world, bool fleet) const {
    if (fleet) {
      check_map(node, "robot", owner_line, {"profile"});
    } else {
      check_map(node, "robot", owner_line, {"profile", "start"});
    }
    if (const YAML::Node profile = node["profile"]) {
      world.robot_profile = text(profile, "robot.profile");
      if (world.robot_profile != "paper" && world.robot_profile != "barn") {
        fail(line_of(profile), "robot.profile",
             "unknown profile '" + world.robot_profile + "' (paper or barn)");
      }
    }
    if (fleet) return;
    world.start = pose(require(node, "robot", "start", owner_line), "robot.start",
                       key_line(node, "start"));
  }

  Pose2D pose(const YAML::Node& start, const std::string& path, int start_line) const {
    check_map(start, path, start_line, {"x", "y", "yaw"});
    return {number(require(start, path, "x", start_line), join(path, "x")),
            number(require(start, path, "y", start_line), join(path, "y")),
            number(require(start, path, "yaw", start_line), join(path, "yaw"))};
  }

  // One entry of `robots:`: name, start, goal. The name becomes a namespace, so it must be
  // a valid ROS name token.
  RobotEntry robot_entry(const YAML::Node& node, const std::string& path) const {
    if (!node.IsMap()) fail(line_of(node), path, "expected a map");
    check_map(node, path, 0, {"name", "start", "goal"});
    RobotEntry r;
    r.line = line_of(node);
    const YAML::Node name = require(node, path, "name");
    r.name = text(name, join(path, "name"));
    bool ok = !r.name.empty() && !std::isdigit(static_cast<unsigned char>(r.name[0]));
    for (char c : r.name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
    if (!ok) {
      fail(line_of(name), join(path, "name"),
           "'" + r.name + "' is not a namespace name (letters, digits and '_', not starting "
           "with a digit)");
    }
    r.start = pose(require(node, path, "start"), join(path, "start"), key_line(node, "start"));
    r.goal = goal(require(node, path, "goal"), key_line(node, "goal"), join(path, "goal"));
    return r;
  }

  Goal goal(const YAML::Node& node, int owner_line, const std::string& path = "goal") const {
    check_map(node, path, owner_line, {"x", "y", "yaw", "xy_tolerance", "yaw_tolerance"});
    Goal g;
    g.x = number(require(node, path, "x", owner_line), join(path, "x"));
    g.y = number(require(node, path, "y", owner_line), join(path, "y"));
    if (node["yaw"]) g.yaw = number(node, path, "yaw");
    if (node["xy_tolerance"]) g.xy_tolerance = positive(node, path, "xy_tolerance");
    if (node["yaw_tolerance"]) g.yaw_tolerance = positive(node, path, "yaw_tolerance");
    return g;
  }

  StaticObstacle static_obstacle(const YAML::Node& node, const std::string& path) const {
    if (!node.IsMap()) fail(line_of(node), path, "expected a map");
    const std::string type = text(require(node, path, "type"), join(path, "type"));
    StaticObstacle obstacle;
    obstacle.line = line_of(node);
    if (type == "circle") {
      check_map(node, path, 0, {"type", "x", "y", "radius"});
      obstacle.shape = Circle{{number(node, path, "x"), number(node, path, "y")},
                              positive(node, path, "radius")};
    } else if (type == "rectangle") {
      check_map(node, path, 0, {"type", "x", "y", "width", "height", "yaw"});
      const double yaw = node["yaw"] ? number(node, path, "yaw") : 0.0;
      obstacle.shape = make_rectangle({number(node, path, "x"), number(node, path, "y")},
                                      positive(node, path, "width"),
                                      positive(node, path, "height"), yaw);
    } else if (type == "polygon") {
      check_map(node, path, 0, {"type", "points"});
      const YAML::Node points_node = require(node, path, "points");
      Polygon polygon{points(points_node, join(path, "points"))};
      if (polygon.points.size() < 3) {
        fail(line_of(points_node), join(path, "points"), "a polygon needs at least 3 points");
      }
      obstacle.shape = std::move(polygon);
    } else if (type == "segment") {
      check_map(node, path, 0, {"type", "from", "to", "thickness"});
      const Eigen::Vector2d from = point(require(node, path, "from"), join(path, "from"));
      const YAML::Node to_node = require(node, path, "to");
      const Eigen::Vector2d to = point(to_node, join(path, "to"));
      if ((to - from).norm() <= 0.0) fail(line_of(to_node), join(path, "to"), "zero length");
      obstacle.shape = make_segment(from, to, positive(node, path, "thickness"));
    } else {
      fail(line_of(node["type"]), join(path, "type"),
           "unknown obstacle type '" + type + "' (circle, rectangle, polygon or segment)");
    }
    return obstacle;
  }

  DynamicObstacle dynamic_obstacle(const YAML::Node& node, const std::string& path) const {
    if (!node.IsMap()) fail(line_of(node), path, "expected a map");
    const std::string type = text(require(node, path, "type"), join(path, "type"));
    DynamicObstacle obstacle;
    obstacle.line = line_of(node);
    if (type == "circle") {
      check_map(node, path, 0, {"type", "radius", "speed", "waypoints", "mode", "start_time_s"});
      obstacle.shape = DynamicObstacle::Shape::Circle;
      obstacle.radius = positive(node, path, "radius");
    } else if (type == "rectangle") {
      check_map(node, path, 0,
                {"type", "width", "height", "speed", "waypoints", "mode", "start_time_s"});
      obstacle.shape = DynamicObstacle::Shape::Rectangle;
      obstacle.width = positive(node, path, "width");
      obstacle.height = positive(node, path, "height");
    } else {
      fail(line_of(node["type"]), join(path, "type"),
           "unknown moving obstacle type '" + type + "' (circle or rectangle)");
    }
    obstacle.speed = positive(node, path, "speed");
    const YAML::Node waypoints = require(node, path, "waypoints");
    obstacle.waypoints = points(waypoints, join(path, "waypoints"));
    if (obstacle.waypoints.size() < 2) {
      fail(line_of(waypoints), join(path, "waypoints"), "a moving obstacle needs 2 waypoints or more");
    }
    if (const YAML::Node mode = node["mode"]) {
      const std::string m = text(mode, join(path, "mode"));
      if (m == "once") obstacle.mode = DynamicObstacle::Mode::Once;
      else if (m == "loop") obstacle.mode = DynamicObstacle::Mode::Loop;
      else if (m == "pingpong") obstacle.mode = DynamicObstacle::Mode::PingPong;
      else fail(line_of(mode), join(path, "mode"), "unknown mode '" + m + "' (once, loop or pingpong)");
    }
    if (const YAML::Node start = node["start_time_s"]) {
      obstacle.start_time_s = number(start, join(path, "start_time_s"));
      if (obstacle.start_time_s < 0.0) {
        fail(line_of(start), join(path, "start_time_s"), "must not be negative");
      }
    }
    return obstacle;
  }

  // Each list is optional; an empty value (`obstacles:`) means none.
  template <typename T, typename Fn>
  std::vector<T> list(const YAML::Node& node, const std::string& path, Fn read_one) const {
    std::vector<T> result;
    if (!node || node.IsNull()) return result;
    if (!node.IsSequence()) fail(line_of(node), path, "expected a list");
    for (size_t i = 0; i < node.size(); ++i) result.push_back(read_one(node[i], indexed(path, i)));
    return result;
  }

  World world(const YAML::Node& root) const {
    if (!root.IsMap()) fail(line_of(root, 1), "", "expected a map of world keys");
    check_map(root, "", 1,
              {"name", "frame", "bounds", "walls", "robot", "goal", "limits",
               "reference_path_length", "obstacles", "dynamic_obstacles", "robots"});
    World w;
    w.source_file = file_;
    w.name = text(require(root, "", "name"), "name");
    if (const YAML::Node frame = root["frame"]) {
      w.frame = text(frame, "frame");
      if (w.frame != "map") fail(line_of(frame), "frame", "must be map, not '" + w.frame + "'");
    }
    if (const YAML::Node b = root["bounds"]) w.bounds = bounds(b);
    if (const YAML::Node walls = root["walls"]) {
      w.walls = boolean(walls, "walls");
      if (w.walls && !w.bounds) fail(line_of(walls), "walls", "walls need bounds");
    }
    // A fleet world (`robots:`) gives each robot its start and goal; `robot:` then holds
    // only the profile, and there is no top-level goal.
    const YAML::Node fleet = root["robots"];
    if (fleet) {
      if (root["goal"]) {
        fail(key_line(root, "goal"), "goal", "a world with robots: gives each robot its goal");
      }
      if (root["robot"] && root["robot"]["start"]) {
        fail(key_line(root["robot"], "start"), "robot.start",
             "a world with robots: gives each robot its start");
      }
      if (root["robot"]) robot(root["robot"], key_line(root, "robot"), w, true);
      w.robots = list<RobotEntry>(fleet, "robots",
          [this](const YAML::Node& n, const std::string& p) { return robot_entry(n, p); });
      if (w.robots.empty()) fail(key_line(root, "robots"), "robots", "needs at least one robot");
      for (size_t i = 0; i < w.robots.size(); ++i) {
        for (size_t j = 0; j < i; ++j) {
          if (w.robots[i].name == w.robots[j].name) {
            fail(w.robots[i].line, indexed("robots", i) + ".name",
                 "the name '" + w.robots[i].name + "' is taken by robots[" + std::to_string(j) + "]");
          }
        }
      }
      w.start = w.robots.front().start;
      w.goal = w.robots.front().goal;
    } else {
      robot(require(root, "", "robot"), key_line(root, "robot"), w, false);
      w.goal = goal(require(root, "", "goal"), key_line(root, "goal"));
    }
    if (const YAML::Node limits = root["limits"]) {
      check_map(limits, "limits", 0, {"time_s"});
      if (limits["time_s"]) w.time_limit_s = positive(limits, "limits", "time_s");
    }
    if (root["reference_path_length"]) {
      w.reference_path_length = positive(root, "", "reference_path_length");
    }
    w.obstacles = list<StaticObstacle>(root["obstacles"], "obstacles",
        [this](const YAML::Node& n, const std::string& p) { return static_obstacle(n, p); });
    w.dynamic_obstacles = list<DynamicObstacle>(root["dynamic_obstacles"], "dynamic_obstacles",
        [this](const YAML::Node& n, const std::string& p) { return dynamic_obstacle(n, p); });
    if (w.robots.empty()) {
      check_start(key_line(root["robot"], "start"), "robot.start", w.start, w);
    } else {
      for (size_t i = 0; i < w.robots.size(); ++i) {
        check_start(key_line(fleet[i], "start"), indexed("robots", i) + ".start",
                    w.robots[i].start, w);
      }
    }
    return w;
  }

  // A robot's centre must start clear of every static obstacle and wall.
  void check_start(int start_line, const std::string& key, const Pose2D& pose,
                   const World& w) const {
    const Eigen::Vector2d start(pose.x, pose.y);
    for (const auto& obstacle : w.obstacles) {
      if (point_in_shape(start, obstacle.shape)) {
        fail(start_line, key,
             "the start is inside the obstacle at line " + std::to_string(obstacle.line));
      }
    }
    for (const auto& wall : w.wall_polygons()) {
      if (point_in_polygon(start, wall)) fail(start_line, key, "the start is inside a wall");
    }
  }

 private:
  std::string file_;
};

}  // namespace

World parse_world(const std::string& yaml_text, const std::string& name_for_errors) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw WorldError(name_for_errors, e.mark.line + 1, "", "malformed YAML: " + e.msg);
  }
  return Reader(name_for_errors).world(root);
}

World load_world(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw WorldError(path, 0, "", "cannot open the file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_world(buffer.str(), path);
}

}  // namespace veer::sim
