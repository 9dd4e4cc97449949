// The world model: one navigation task as a world file describes it (see
// shared/docs/world-format.md). Plain data; world_loader.hpp fills it from YAML.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "veer_sim/shapes.hpp"

namespace veer::sim {

/// A position and heading in the map frame (metres, radians counter-clockwise from +x).
struct Pose2D {
  double x{0.0};
  double y{0.0};
  double yaw{0.0};
};

/// Where the robot must go. The yaw is checked only when yaw_tolerance is given.
struct Goal {
  double x{0.0};
  double y{0.0};
  std::optional<double> yaw;
  double xy_tolerance{0.25};
  std::optional<double> yaw_tolerance;
};

/// An axis-aligned box of the map frame.
struct Bounds {
  double xmin{0.0};
  double ymin{0.0};
  double xmax{0.0};
  double ymax{0.0};
};

/// A static obstacle; `line` is its 1-based line in the world file (0 when not from a file).
struct StaticObstacle {
  std::variant<Circle, Polygon> shape;
  int line{0};
};

/// A moving obstacle: a circle or an upright rectangle whose centre follows the waypoints.
struct DynamicObstacle {
  enum class Shape { Circle, Rectangle };
  enum class Mode { Once, Loop, PingPong };

  Shape shape{Shape::Circle};
  double radius{0.0};  // For Shape::Circle.
  double width{0.0};   // For Shape::Rectangle, along x.
  double height{0.0};  // For Shape::Rectangle, along y.
  double speed{0.0};   // Metres per second along the waypoints.
  std::vector<Eigen::Vector2d> waypoints;
  Mode mode{Mode::Once};
  double start_time_s{0.0};  // It waits at the first waypoint until then.
  int line{0};

  /// The obstacle's outline with its centre at `center`.
  std::variant<Circle, Polygon> shape_at(const Eigen::Vector2d& center) const;
};

/// One robot of a fleet world (the `robots:` list, docs/simulator.md): its name, which is also
/// its namespace (`/NAME/scan`, ...), where it starts and where it must go.
struct RobotEntry {
  std::string name;
  Pose2D start;
  Goal goal;
  int line{0};
};

/// The thickness of the walls that `walls: true` puts inside the bounds.
inline constexpr double kWallThickness = 0.1;

struct World {
  std::string name;
  std::string frame{"map"};
  std::optional<Bounds> bounds;
  bool walls{false};
  std::string robot_profile{"paper"};
  Pose2D start;
  Goal goal;
  double time_limit_s{60.0};
  std::optional<double> reference_path_length;
  std::vector<StaticObstacle> obstacles;
  std::vector<DynamicObstacle> dynamic_obstacles;
  /// A fleet world's robots (empty for a single-robot world). All are of `robot_profile`;
  /// `start` and `goal` then hold the first robot's.
  std::vector<RobotEntry> robots;
  std::string source_file;

  /// The world as robot `i` of the fleet sees it: its start and goal, no robots list.
  World for_robot(size_t i) const;

  /// The four walls (bottom, top, left, right), each kWallThickness thick and lying just
  /// inside the bounds; empty unless walls is true and bounds are given.
  std::vector<Polygon> wall_polygons() const;
};

}  // namespace veer::sim
