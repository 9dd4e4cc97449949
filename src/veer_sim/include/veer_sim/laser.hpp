// A planar laser scanner: beams cast through an ObstacleIndex, with noise and dropouts,
// reported as sensor_msgs/LaserScan and REP 117 mean them.
#pragma once

#include <random>
#include <vector>

#include <Eigen/Core>

#include "veer_sim/obstacle_index.hpp"
#include "veer_sim/world.hpp"

namespace veer::sim {

struct LaserConfig {
  double angle_min{0.0};  // The first beam's angle in the laser frame (radians).
  double angle_max{0.0};  // The last beam's angle; the beams are spaced evenly between.
  int beams{1};
  double range_min{0.0};  // Metres.
  double range_max{1.0};
  double rate_hz{10.0};
  double noise_stddev{0.0};         // Gaussian range noise on real hits (metres).
  double dropout_probability{0.0};  // The chance that a beam returns nothing (NaN).
  Eigen::Vector3d mount{0.0, 0.0, 0.0};  // x, y, yaw of the laser in base_link.

  /// A SICK NAV245: 360 degrees in 1440 beams of 0.25 degrees, 0.5 m to 35 m, 25 Hz.
  static LaserConfig sick_nav245();
  /// The BARN robot's laser: 270 degrees in 720 beams, 0.1 m to 30 m, 10 Hz.
  static LaserConfig barn();

  /// The angle between neighbouring beams (zero for a single beam).
  double angle_increment() const;

  /// Throws std::invalid_argument naming the first field that is out of range.
  void validate() const;
};

/// One scan as sensor_msgs/LaserScan holds it: beam i lies at angle_min + i * angle_increment
/// in the laser frame. Per REP 117 a beam with no return within range_max is +inf, one whose
/// target is nearer than range_min is -inf, and a dropout is NaN.
struct Scan {
  double angle_min{0.0};
  double angle_increment{0.0};
  std::vector<float> ranges;
};

class LaserModel {
 public:
  /// Throws std::invalid_argument when the configuration is invalid.
  explicit LaserModel(LaserConfig config);

  const LaserConfig& config() const { return config_; }

  /// The laser's pose in the map frame when the robot's base_link is at robot_pose.
  Pose2D laser_pose(const Pose2D& robot_pose) const;

  /// Casts every beam from the laser's pose; rng draws the noise and the dropouts.
  Scan scan(const ObstacleIndex& index, const Pose2D& robot_pose, std::mt19937_64& rng) const;

 private:
  LaserConfig config_;
  // Each beam's direction (cos, sin) in the laser frame, computed once.
  std::vector<Eigen::Vector2d> directions_;
};

}  // namespace veer::sim
