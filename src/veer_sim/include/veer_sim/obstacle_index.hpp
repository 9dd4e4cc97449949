// A uniform grid over a world's static shapes, plus the few moving shapes of the current
// step, for fast ray casts, collision checks and clearance queries.
#pragma once

#include <optional>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "veer_sim/shapes.hpp"
#include "veer_sim/world.hpp"

namespace veer::sim {

using Shape = std::variant<Circle, Polygon>;

/// True when the polygon and the shape overlap or touch (either may contain the other).
bool intersects(const Polygon& polygon, const Shape& shape);

/// The distance between the polygon and the shape: zero when they overlap or touch.
double distance(const Polygon& polygon, const Shape& shape);

/// The axis-aligned bounding box of a shape.
Bounds bounding_box(const Shape& shape);

class ObstacleIndex {
 public:
  /// Indexes the world's static obstacles and walls in cells of `cell_size` metres.
  /// Throws std::invalid_argument when cell_size is not positive.
  explicit ObstacleIndex(const World& world, double cell_size = 0.5);

  /// Indexes the given static shapes.
  explicit ObstacleIndex(std::vector<Shape> static_shapes, double cell_size = 0.5);

  /// Replaces the moving shapes with the world's moving obstacles at time t (seconds).
  void set_moving(const World& world, double t);

  /// Replaces the moving shapes with the given ones.
  void set_moving_shapes(std::vector<Shape> shapes);

  /// The distance along the ray to the first shape it meets within max_range.
  std::optional<double> ray_cast(const Eigen::Vector2d& origin, double angle,
                                 double max_range) const;

  /// The same, for a caller that already holds the ray's direction (cos angle, sin angle).
  std::optional<double> ray_cast(const Eigen::Vector2d& origin, double angle,
                                 const Eigen::Vector2d& direction, double max_range) const;

  /// True when the footprint overlaps or touches any shape.
  bool intersects(const Polygon& footprint) const;

  /// A shape that the footprint overlaps or touches: a static one (its index in
  /// static_shapes(); for a World, the obstacles in file order and then the walls) or a
  /// moving one (its index in moving_shapes()).
  struct Contact {
    bool moving{false};
    int index{0};
  };
  std::optional<Contact> contact(const Polygon& footprint) const;

  /// The distance from the polygon to the nearest shape: zero when they touch, +inf when
  /// there is none.
  double clearance(const Polygon& polygon) const;

  /// The distance from p to the nearest shape (zero inside one, +inf when there is none).
  double clearance(const Eigen::Vector2d& p) const;

  const std::vector<Shape>& static_shapes() const { return shapes_; }
  const std::vector<Shape>& moving_shapes() const { return moving_; }
  double cell_size() const { return cell_; }
  int cells_x() const { return nx_; }
  int cells_y() const { return ny_; }

 private:
  // The range of cell indices [x0, x1] x [y0, y1] that a box touches, clamped to the grid;
  // false when the box misses the grid.
  bool cell_range(const Bounds& box, int& x0, int& y0, int& x1, int& y1) const;
  // Visits the cells of the rings around the cell box [x0, x1] x [y0, y1] (ring 0 is the box
  // itself, which may lie partly outside the grid), nearest ring first, until the visitor's
  // best distance is nearer than the next ring can hold; returns that best.
  template <class Visit>
  double ring_search(int x0, int y0, int x1, int y1, Visit&& visit) const;

  std::vector<Shape> shapes_;
  // A disc around each static shape (x, y, radius), so that rays can skip shapes cheaply.
  std::vector<Eigen::Vector3d> discs_;
  std::vector<Shape> moving_;
  double cell_;
  double x0_{0.0};
  double y0_{0.0};
  int nx_{0};
  int ny_{0};
  // Cell (ix, iy) holds the shape indices cell_items_[cell_start_[c] .. cell_start_[c + 1]),
  // with c = iy * nx_ + ix.
  std::vector<int> cell_start_;
  std::vector<int> cell_items_;
};

}  // namespace veer::sim
