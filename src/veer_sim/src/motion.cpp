#include "veer_sim/motion.hpp"

#include <cmath>
#include <vector>

namespace veer::sim {
namespace {

// The point at arc length s along the polyline through `points` (s is clamped to it).
Eigen::Vector2d point_along(const std::vector<Eigen::Vector2d>& points, double s) {
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    const double length = (points[i + 1] - points[i]).norm();
    if (s <= length) {
      return length > 0.0 ? Eigen::Vector2d(points[i] + (points[i + 1] - points[i]) * (s / length))
                          : points[i];
    }
    s -= length;
  }
  return points.back();
}

double path_length(const std::vector<Eigen::Vector2d>& points) {
  double total = 0.0;
  for (size_t i = 0; i + 1 < points.size(); ++i) total += (points[i + 1] - points[i]).norm();
  return total;
}

}  // namespace

Eigen::Vector2d dynamic_obstacle_center(const DynamicObstacle& obstacle, double t) {
  if (obstacle.waypoints.empty()) return Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> path = obstacle.waypoints;
  if (obstacle.mode == DynamicObstacle::Mode::Loop) path.push_back(path.front());
  const double total = path_length(path);
  const double travelled = obstacle.speed * std::max(0.0, t - obstacle.start_time_s);
  if (total <= 0.0 || travelled <= 0.0) return path.front();

  switch (obstacle.mode) {
    case DynamicObstacle::Mode::Once:
      return point_along(path, travelled);
    case DynamicObstacle::Mode::Loop:
      return point_along(path, std::fmod(travelled, total));
    case DynamicObstacle::Mode::PingPong: {
      const double s = std::fmod(travelled, 2.0 * total);
      return point_along(path, s <= total ? s : 2.0 * total - s);
    }
  }
  return path.front();
}

}  // namespace veer::sim
