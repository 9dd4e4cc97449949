#include "veer_sim/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace veer::sim {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

bool point_in_circle(const Eigen::Vector2d& p, const Circle& circle) {
  return (p - circle.center).squaredNorm() <= circle.radius * circle.radius;
}

bool point_in_polygon(const Eigen::Vector2d& p, const Polygon& polygon) {
  const auto& pts = polygon.points;
  const size_t n = pts.size();
  if (n < 3) return false;
  bool inside = false;
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = pts[j];
    const Eigen::Vector2d& b = pts[i];
    // A point on an edge counts as inside.
    if (distance_to_segment(p, a, b) <= 1e-12) return true;
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x_cross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

bool point_in_shape(const Eigen::Vector2d& p, const std::variant<Circle, Polygon>& shape) {
  return std::visit([&](const auto& s) {
    if constexpr (std::is_same_v<std::decay_t<decltype(s)>, Circle>) return point_in_circle(p, s);
    else return point_in_polygon(p, s);
  }, shape);
}

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                           const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double distance(const Eigen::Vector2d& p, const Circle& circle) {
  return std::max(0.0, (p - circle.center).norm() - circle.radius);
}

double distance(const Eigen::Vector2d& p, const Polygon& polygon) {
  if (point_in_polygon(p, polygon)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  const auto& pts = polygon.points;
  for (size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) {
    best = std::min(best, distance_to_segment(p, pts[j], pts[i]));
  }
  return best;
}

double distance(const Eigen::Vector2d& p, const std::variant<Circle, Polygon>& shape) {
  return std::visit([&](const auto& s) { return distance(p, s); }, shape);
}

std::optional<double> ray_cast(const Eigen::Vector2d& origin, double angle, double max_range,
                               const Circle& circle) {
  if (point_in_circle(origin, circle)) return 0.0;
  // Solve |origin + t d - center|^2 = r^2 for the smaller t >= 0, with |d| = 1.
  const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
  const Eigen::Vector2d m = origin - circle.center;
  const double b = m.dot(d);
  const double c = m.squaredNorm() - circle.radius * circle.radius;
  if (b > 0.0) return std::nullopt;  // Outside and pointing away.
  const double discriminant = b * b - c;
  if (discriminant < 0.0) return std::nullopt;
  const double t = -b - std::sqrt(discriminant);
  if (t > max_range) return std::nullopt;
  return std::max(0.0, t);
}

std::optional<double> ray_cast(const Eigen::Vector2d& origin, double angle, double max_range,
                               const Polygon& polygon) {
  if (point_in_polygon(origin, polygon)) return 0.0;
  const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
  std::optional<double> best;
  const auto& pts = polygon.points;
  for (size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) {
    const Eigen::Vector2d& a = pts[j];
    const Eigen::Vector2d e = pts[i] - a;
    const Eigen::Vector2d w = a - origin;
    const double denom = cross(d, e);
    std::optional<double> t;
    if (denom != 0.0) {
      // origin + t d = a + u e, with t >= 0 and u in [0, 1].
      const double tt = cross(w, e) / denom;
      const double u = cross(w, d) / denom;
      if (tt >= 0.0 && u >= 0.0 && u <= 1.0) t = tt;
    } else if (cross(w, d) == 0.0) {
      // The ray runs along the edge's line. The origin is not on the edge (it would be
      // inside), so both end points lie ahead of it or both behind; it meets the nearer.
      const double t0 = w.dot(d);
      const double t1 = (pts[i] - origin).dot(d);
      if (t0 >= 0.0 && t1 >= 0.0) t = std::min(t0, t1);
    }
    if (t && *t <= max_range && (!best || *t < *best)) best = t;
  }
  return best;
}

std::optional<double> ray_cast(const Eigen::Vector2d& origin, double angle, double max_range,
                               const std::variant<Circle, Polygon>& shape) {
  return std::visit([&](const auto& s) { return ray_cast(origin, angle, max_range, s); }, shape);
}

}  // namespace veer::sim
