#include "veer_sim/laser.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace veer::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

double degrees(double deg) { return deg * kPi / 180.0; }

void require(bool ok, const char* field, const char* reason) {
  if (!ok) throw std::invalid_argument(std::string("LaserConfig.") + field + ": " + reason);
}

}  // namespace

LaserConfig LaserConfig::sick_nav245() {
  LaserConfig c;
  c.beams = 1440;
  c.angle_min = -kPi;
  c.angle_max = -kPi + (c.beams - 1) * degrees(0.25);
  c.range_min = 0.5;
  c.range_max = 35.0;
  c.rate_hz = 25.0;
  c.noise_stddev = 0.012;  // The data sheet's statistical error, one sigma.
  return c;
}

LaserConfig LaserConfig::barn() {
  LaserConfig c;
  c.beams = 720;
  c.angle_min = -degrees(135.0);
  c.angle_max = degrees(135.0);
  c.range_min = 0.1;
  c.range_max = 30.0;
  c.rate_hz = 10.0;
  c.noise_stddev = 0.01;
  return c;
}

double LaserConfig::angle_increment() const {
  return beams > 1 ? (angle_max - angle_min) / (beams - 1) : 0.0;
}

void LaserConfig::validate() const {
  require(beams >= 1, "beams", "must be at least 1");
  require(angle_max > angle_min, "angle_max", "must be greater than angle_min");
  require(range_min >= 0.0, "range_min", "must not be negative");
  require(range_max > range_min, "range_max", "must be greater than range_min");
  require(rate_hz > 0.0, "rate_hz", "must be positive");
  require(noise_stddev >= 0.0, "noise_stddev", "must not be negative");
  require(dropout_probability >= 0.0 && dropout_probability <= 1.0, "dropout_probability",
          "must lie in [0, 1]");
}

LaserModel::LaserModel(LaserConfig config) : config_(std::move(config)) {
  config_.validate();
  for (int i = 0; i < config_.beams; ++i) {
    const double a = config_.angle_min + i * config_.angle_increment();
    directions_.emplace_back(std::cos(a), std::sin(a));
  }
}

Pose2D LaserModel::laser_pose(const Pose2D& robot_pose) const {
  const double c = std::cos(robot_pose.yaw), s = std::sin(robot_pose.yaw);
  const Eigen::Vector3d& m = config_.mount;
  return {robot_pose.x + c * m.x() - s * m.y(), robot_pose.y + s * m.x() + c * m.y(),
          robot_pose.yaw + m.z()};
}

Scan LaserModel::scan(const ObstacleIndex& index, const Pose2D& robot_pose,
                      std::mt19937_64& rng) const {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const LaserConfig& c = config_;
  const Pose2D laser = laser_pose(robot_pose);
  const Eigen::Vector2d origin(laser.x, laser.y);
  Scan out{c.angle_min, c.angle_increment(), std::vector<float>(c.beams)};
  const double cy = std::cos(laser.yaw), sy = std::sin(laser.yaw);
  std::normal_distribution<double> noise(0.0, c.noise_stddev);
  std::bernoulli_distribution dropout(c.dropout_probability);
  for (int i = 0; i < c.beams; ++i) {
    const double angle = laser.yaw + c.angle_min + i * out.angle_increment;
    const Eigen::Vector2d& u = directions_[i];
    const Eigen::Vector2d d(cy * u.x() - sy * u.y(), sy * u.x() + cy * u.y());
    const auto hit = index.ray_cast(origin, angle, d, c.range_max);
    float& r = out.ranges[i];
    if (c.dropout_probability > 0.0 && dropout(rng)) {
      r = std::numeric_limits<float>::quiet_NaN();
    } else if (!hit) {
      r = kInf;
    } else if (*hit < c.range_min) {
      r = -kInf;
    } else {
      // Noise moves a real reading but never turns it into a non-reading.
      const double noisy = c.noise_stddev > 0.0 ? *hit + noise(rng) : *hit;
      r = static_cast<float>(std::clamp(noisy, c.range_min, c.range_max));
    }
  }
  return out;
}

}  // namespace veer::sim
