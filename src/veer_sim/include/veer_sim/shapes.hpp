// Obstacle shapes in the map frame, and the builders that turn a world file's rectangles
// and thick segments into polygons.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace veer::sim {

/// A disc with its centre and radius (metres).
struct Circle {
  Eigen::Vector2d center{0.0, 0.0};
  double radius{0.0};
};

/// A simple polygon; its points may run either way round and the last joins the first.
struct Polygon {
  std::vector<Eigen::Vector2d> points;
};

/// A rectangle as a polygon: centred on `center`, `width` along x and `height` along y
/// before it is turned by `yaw` about its centre. The corners run counter-clockwise.
Polygon make_rectangle(const Eigen::Vector2d& center, double width, double height, double yaw);

/// A segment of some thickness as a polygon: the rectangle that runs from `from` to `to`
/// (no caps beyond the end points) and extends thickness / 2 to each side of the line.
Polygon make_segment(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double thickness);

/// An axis-aligned box as a polygon, counter-clockwise.
Polygon make_box(double xmin, double ymin, double xmax, double ymax);

}  // namespace veer::sim
