#include "veer_sim/shapes.hpp"

#include <cmath>

namespace veer::sim {

Polygon make_rectangle(const Eigen::Vector2d& center, double width, double height, double yaw) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  const double hx = width / 2.0;
  const double hy = height / 2.0;
  Polygon polygon;
  for (const auto& corner : {Eigen::Vector2d(-hx, -hy), Eigen::Vector2d(hx, -hy),
                             Eigen::Vector2d(hx, hy), Eigen::Vector2d(-hx, hy)}) {
    polygon.points.emplace_back(center.x() + c * corner.x() - s * corner.y(),
                                center.y() + s * corner.x() + c * corner.y());
  }
  return polygon;
}

Polygon make_segment(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double thickness) {
  const Eigen::Vector2d d = to - from;
  return make_rectangle((from + to) / 2.0, d.norm(), thickness, std::atan2(d.y(), d.x()));
}

Polygon make_box(double xmin, double ymin, double xmax, double ymax) {
  return Polygon{{{xmin, ymin}, {xmax, ymin}, {xmax, ymax}, {xmin, ymax}}};
}

}  // namespace veer::sim
