// The robot's footprint in base_link: a disc or a polygon, padded, with its inscribed and
// circumscribed radii.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace veer::core {

class Footprint {
 public:
  /// A disc of `radius` + `padding` metres around base_link's origin. Throws
  /// std::invalid_argument when `radius` or `padding` is negative or not finite.
  static Footprint circle(double radius, double padding = 0.0) {
    check_finite_non_negative(radius, "radius");
    check_finite_non_negative(padding, "padding");
    Footprint f;
    f.padding_ = padding;
    f.inscribed_radius_ = f.circumscribed_radius_ = radius + padding;
    return f;
  }

  /// A polygon through `points` (base_link, in order, either way round; the last joins the
  /// first), each point moved `padding` metres away from both axes as costmap_2d's
  /// padFootprint does. Throws std::invalid_argument with fewer than 3 points, a coordinate
  /// that is not finite, a negative padding, or a polygon that does not contain base_link's
  /// origin (the inscribed radius would mean nothing).
  static Footprint polygon(std::vector<Eigen::Vector2d> points, double padding = 0.0) {
    if (points.size() < 3) {
      throw std::invalid_argument("footprint polygon needs at least 3 points, got " +
                                  std::to_string(points.size()));
    }
    check_finite_non_negative(padding, "padding");
    for (auto& p : points) {
      if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
        throw std::invalid_argument("footprint polygon has a coordinate that is not finite");
      }
      p.x() += sign(p.x()) * padding;
      p.y() += sign(p.y()) * padding;
    }
    if (!contains_origin(points)) {
      throw std::invalid_argument("footprint polygon does not contain base_link's origin");
    }
    Footprint f;
    f.padding_ = padding;
    f.points_ = std::move(points);
    f.inscribed_radius_ = std::numeric_limits<double>::infinity();
    f.circumscribed_radius_ = 0.0;
    const std::size_t n = f.points_.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& a = f.points_[i];
      const Eigen::Vector2d& b = f.points_[(i + 1) % n];
      f.inscribed_radius_ = std::min(f.inscribed_radius_, distance_to_segment(a, b));
      f.circumscribed_radius_ = std::max(f.circumscribed_radius_, a.norm());
    }
    return f;
  }

  /// A polygon from the flat list [x0, y0, x1, y1, ...] that the `footprint` parameter holds.
  /// Throws std::invalid_argument for an odd count and as polygon() does.
  static Footprint polygon_from_flat(const std::vector<double>& xy, double padding = 0.0) {
    if (xy.size() % 2 != 0) {
      throw std::invalid_argument("footprint polygon needs pairs of x, y; got " +
                                  std::to_string(xy.size()) + " numbers");
    }
    std::vector<Eigen::Vector2d> points;
    for (std::size_t i = 0; i + 1 < xy.size(); i += 2) points.emplace_back(xy[i], xy[i + 1]);
    return polygon(std::move(points), padding);
  }

  bool is_circle() const { return points_.empty(); }
  /// The padded polygon's points; empty for a disc.
  const std::vector<Eigen::Vector2d>& points() const { return points_; }
  double padding() const { return padding_; }
  /// The largest disc about base_link's origin inside the footprint (the disc's radius).
  double inscribed_radius() const { return inscribed_radius_; }
  /// The smallest disc about base_link's origin holding the footprint (the disc's radius).
  double circumscribed_radius() const { return circumscribed_radius_; }

 private:
  Footprint() = default;

  static void check_finite_non_negative(double v, const char* what) {
    if (!std::isfinite(v) || v < 0.0) {
      throw std::invalid_argument(std::string("footprint ") + what +
                                  " must be finite and not negative, got " + std::to_string(v));
    }
  }
  static double sign(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }
  // The distance from the origin to the segment a-b.
  static double distance_to_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp(-a.dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (a + t * ab).norm();
  }
  // True when the origin is inside the polygon or on its boundary.
  static bool contains_origin(const std::vector<Eigen::Vector2d>& pts) {
    bool inside = false;
    const std::size_t n = pts.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const Eigen::Vector2d& a = pts[i];
      const Eigen::Vector2d& b = pts[j];
      if (distance_to_segment(a, b) < 1e-12) return true;
      if ((a.y() > 0.0) != (b.y() > 0.0) && 0.0 < (b.x() - a.x()) * (-a.y()) / (b.y() - a.y()) + a.x()) {
        inside = !inside;
      }
    }
    return inside;
  }

  std::vector<Eigen::Vector2d> points_{};
  double padding_{0.0};
  double inscribed_radius_{0.0};
  double circumscribed_radius_{0.0};
};

}  // namespace veer::core
