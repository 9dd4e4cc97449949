#include "veer_sim/world.hpp"

namespace veer::sim {

std::variant<Circle, Polygon> DynamicObstacle::shape_at(const Eigen::Vector2d& center) const {
  if (shape == Shape::Circle) return Circle{center, radius};
  return make_rectangle(center, width, height, 0.0);
}

World World::for_robot(size_t i) const {
  World w = *this;
  w.robots.clear();
  w.start = robots.at(i).start;
  w.goal = robots.at(i).goal;
  return w;
}

std::vector<Polygon> World::wall_polygons() const {
  if (!walls || !bounds) return {};
  const Bounds& b = *bounds;
  const double t = kWallThickness;
  return {make_box(b.xmin, b.ymin, b.xmax, b.ymin + t), make_box(b.xmin, b.ymax - t, b.xmax, b.ymax),
          make_box(b.xmin, b.ymin, b.xmin + t, b.ymax), make_box(b.xmax - t, b.ymin, b.xmax, b.ymax)};
}

}  // namespace veer::sim
