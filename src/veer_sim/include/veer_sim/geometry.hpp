// Exact 2D geometry on obstacle shapes: containment, distance and ray casts.
#pragma once

#include <optional>
#include <variant>

#include <Eigen/Core>

#include "veer_sim/shapes.hpp"

namespace veer::sim {

/// True when p is inside the circle or on its edge.
bool point_in_circle(const Eigen::Vector2d& p, const Circle& circle);

/// True when p is inside the polygon or on its edge (crossing rule, any winding).
bool point_in_polygon(const Eigen::Vector2d& p, const Polygon& polygon);

/// True when p is inside either kind of shape or on its edge.
bool point_in_shape(const Eigen::Vector2d& p, const std::variant<Circle, Polygon>& shape);

/// The distance from p to the shape's nearest point; zero when p is inside.
double distance(const Eigen::Vector2d& p, const Circle& circle);
double distance(const Eigen::Vector2d& p, const Polygon& polygon);
double distance(const Eigen::Vector2d& p, const std::variant<Circle, Polygon>& shape);

/// The distance from p to the segment a-b.
double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                           const Eigen::Vector2d& b);

/// The distance along a ray from `origin` at `angle` (radians from +x) to where it first
/// meets the shape, when that is within max_range. A ray that starts inside the shape (or on
/// its edge) meets it at 0; a ray that only touches a circle (a tangent) or runs along a
/// polygon's edge counts as a hit.
std::optional<double> ray_cast(const Eigen::Vector2d& origin, double angle, double max_range,
                               const Circle& circle);
std::optional<double> ray_cast(const Eigen::Vector2d& origin, double angle, double max_range,
                               const Polygon& polygon);
std::optional<double> ray_cast(const Eigen::Vector2d& origin, double angle, double max_range,
                               const std::variant<Circle, Polygon>& shape);

}  // namespace veer::sim
