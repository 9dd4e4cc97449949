#include "veer_sim/robot_config.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace veer::sim {
namespace {

constexpr int kCircleSides = 16;
constexpr double kPi = 3.14159265358979323846;

void require_finite(const char* field, double value) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(std::string("RobotConfig.") + field + " must be finite (got " +
                                std::to_string(value) + ")");
  }
}

void require_positive(const char* field, double value) {
  require_finite(field, value);
  if (value <= 0.0) {
    throw std::invalid_argument(std::string("RobotConfig.") + field +
                                " must be positive (got " + std::to_string(value) + ")");
  }
}

// The footprint in base_link as a polygon; a circle becomes a 16-gon.
Polygon local_polygon(const std::variant<Polygon, Circle>& footprint) {
  if (const auto* polygon = std::get_if<Polygon>(&footprint)) return *polygon;
  const auto& circle = std::get<Circle>(footprint);
  Polygon out;
  for (int i = 0; i < kCircleSides; ++i) {
    const double a = 2.0 * kPi * i / kCircleSides;
    out.points.push_back(circle.center + circle.radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return out;
}

}  // namespace

Polygon RobotConfig::footprint_at(const Pose2D& pose) const {
  const double c = std::cos(pose.yaw);
  const double s = std::sin(pose.yaw);
  Polygon out = local_polygon(footprint);
  for (auto& p : out.points) {
    p = Eigen::Vector2d(pose.x + c * p.x() - s * p.y(), pose.y + s * p.x() + c * p.y());
  }
  return out;
}

void RobotConfig::validate() const {
  require_positive("max_v", max_v);
  require_finite("min_v", min_v);
  if (min_v > 0.0) {
    throw std::invalid_argument("RobotConfig.min_v must not be positive (got " +
                                std::to_string(min_v) + ")");
  }
  require_positive("max_w", max_w);
  require_positive("max_acc_v", max_acc_v);
  require_positive("max_dec_v", max_dec_v);
  require_positive("max_acc_w", max_acc_w);
  require_positive("cmd_timeout_s", cmd_timeout_s);
  if (const auto* polygon = std::get_if<Polygon>(&footprint)) {
    if (polygon->points.size() < 3) {
      throw std::invalid_argument("RobotConfig.footprint needs at least 3 points (got " +
                                  std::to_string(polygon->points.size()) + ")");
    }
    for (const auto& p : polygon->points) {
      require_finite("footprint", p.x());
      require_finite("footprint", p.y());
    }
  } else {
    const auto& circle = std::get<Circle>(footprint);
    require_finite("footprint.center", circle.center.x());
    require_finite("footprint.center", circle.center.y());
    require_positive("footprint.radius", circle.radius);
  }
}

RobotConfig RobotConfig::paper() {
  RobotConfig c;
  c.footprint = make_rectangle({0.0, 0.0}, 0.5, 0.4, 0.0);
  c.max_v = 0.6;
  c.min_v = -0.2;
  c.max_w = 1.0;
  c.max_acc_v = 0.3;
  c.max_dec_v = 0.3;
  c.max_acc_w = 1.0;
  return c;
}

RobotConfig RobotConfig::barn() {
  RobotConfig c;
  c.footprint = make_rectangle({0.0, 0.0}, 0.508, 0.430, 0.0);
  c.max_v = 2.0;
  c.min_v = -0.5;
  c.max_w = 2.0;
  c.max_acc_v = 2.0;
  c.max_dec_v = 3.0;
  c.max_acc_w = 3.0;
  return c;
}

}  // namespace veer::sim
