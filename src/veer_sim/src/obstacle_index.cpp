#include "veer_sim/obstacle_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "veer_sim/geometry.hpp"
#include "veer_sim/motion.hpp"

namespace veer::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Boxes grow by this much before they are put into cells, so that a shape lying exactly on
// a cell boundary is found from both sides.
constexpr double kMargin = 1e-9;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// True when the closed segments p1-p2 and q1-q2 share a point.
bool segments_touch(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2,
                    const Eigen::Vector2d& q1, const Eigen::Vector2d& q2) {
  const double d1 = cross(q2 - q1, p1 - q1);
  const double d2 = cross(q2 - q1, p2 - q1);
  const double d3 = cross(p2 - p1, q1 - p1);
  const double d4 = cross(p2 - p1, q2 - p1);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  // The collinear and end-point cases: some end point lies on the other segment.
  return distance_to_segment(p1, q1, q2) <= 1e-12 || distance_to_segment(p2, q1, q2) <= 1e-12 ||
         distance_to_segment(q1, p1, p2) <= 1e-12 || distance_to_segment(q2, p1, p2) <= 1e-12;
}

std::vector<Shape> world_shapes(const World& world) {
  std::vector<Shape> shapes;
  for (const auto& o : world.obstacles) shapes.push_back(o.shape);
  for (auto& w : world.wall_polygons()) shapes.emplace_back(std::move(w));
  return shapes;
}

}  // namespace

bool intersects(const Polygon& polygon, const Shape& shape) {
  if (polygon.points.empty()) return false;
  if (const auto* c = std::get_if<Circle>(&shape)) return distance(c->center, polygon) <= c->radius;
  const auto& other = std::get<Polygon>(shape);
  if (other.points.empty()) return false;
  // Either one holds a corner of the other, or their edges cross.
  if (point_in_polygon(polygon.points[0], other) || point_in_polygon(other.points[0], polygon))
    return true;
  const auto& a = polygon.points;
  const auto& b = other.points;
  for (size_t i = 0, j = a.size() - 1; i < a.size(); j = i++) {
    for (size_t k = 0, l = b.size() - 1; k < b.size(); l = k++) {
      if (segments_touch(a[j], a[i], b[l], b[k])) return true;
    }
  }
  return false;
}

double distance(const Polygon& polygon, const Shape& shape) {
  if (polygon.points.empty()) return kInf;
  if (intersects(polygon, shape)) return 0.0;
  if (const auto* c = std::get_if<Circle>(&shape)) {
    return std::max(0.0, distance(c->center, polygon) - c->radius);
  }
  // Apart, the nearest points of two polygons include a corner of one of them.
  const auto& a = polygon.points;
  const auto& b = std::get<Polygon>(shape).points;
  if (b.empty()) return kInf;
  double best = kInf;
  auto corners_to_edges = [&best](const std::vector<Eigen::Vector2d>& corners,
                                  const std::vector<Eigen::Vector2d>& edges) {
    for (const auto& p : corners) {
      for (size_t i = 0, j = edges.size() - 1; i < edges.size(); j = i++) {
        best = std::min(best, distance_to_segment(p, edges[j], edges[i]));
      }
    }
  };
  corners_to_edges(a, b);
  corners_to_edges(b, a);
  return best;
}

Bounds bounding_box(const Shape& shape) {
  if (const auto* c = std::get_if<Circle>(&shape)) {
    return {c->center.x() - c->radius, c->center.y() - c->radius, c->center.x() + c->radius,
            c->center.y() + c->radius};
  }
  Bounds b{kInf, kInf, -kInf, -kInf};
  for (const auto& p : std::get<Polygon>(shape).points) {
    b.xmin = std::min(b.xmin, p.x());
    b.ymin = std::min(b.ymin, p.y());
    b.xmax = std::max(b.xmax, p.x());
    b.ymax = std::max(b.ymax, p.y());
  }
  return b;
}

ObstacleIndex::ObstacleIndex(const World& world, double cell_size)
    : ObstacleIndex(world_shapes(world), cell_size) {}

ObstacleIndex::ObstacleIndex(std::vector<Shape> static_shapes, double cell_size)
    : shapes_(std::move(static_shapes)), cell_(cell_size) {
  if (!(cell_size > 0.0)) throw std::invalid_argument("cell_size must be positive");
  // The grid covers the union of the shapes' boxes.
  std::vector<Bounds> boxes;
  Bounds all{kInf, kInf, -kInf, -kInf};
  for (const auto& s : shapes_) {
    Bounds b = bounding_box(s);
    b = {b.xmin - kMargin, b.ymin - kMargin, b.xmax + kMargin, b.ymax + kMargin};
    boxes.push_back(b);
    discs_.emplace_back(0.5 * (b.xmin + b.xmax), 0.5 * (b.ymin + b.ymax),
                        0.5 * std::hypot(b.xmax - b.xmin, b.ymax - b.ymin));
    all = {std::min(all.xmin, b.xmin), std::min(all.ymin, b.ymin), std::max(all.xmax, b.xmax),
           std::max(all.ymax, b.ymax)};
  }
  if (boxes.empty() || !(all.xmin <= all.xmax) || !(all.ymin <= all.ymax)) return;
  x0_ = all.xmin;
  y0_ = all.ymin;
  nx_ = std::max(1, static_cast<int>(std::ceil((all.xmax - all.xmin) / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((all.ymax - all.ymin) / cell_)));
  // Two passes: count the shapes per cell, then fill them in.
  std::vector<int> count(static_cast<size_t>(nx_) * ny_ + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    for (size_t i = 0; i < boxes.size(); ++i) {
      int cx0, cy0, cx1, cy1;
      if (!cell_range(boxes[i], cx0, cy0, cx1, cy1)) continue;
      for (int iy = cy0; iy <= cy1; ++iy) {
        for (int ix = cx0; ix <= cx1; ++ix) {
          const int c = iy * nx_ + ix;
          if (pass == 0) ++count[c];
          else cell_items_[cell_start_[c] + count[c]++] = static_cast<int>(i);
        }
      }
    }
    if (pass == 0) {
      cell_start_.assign(count.size(), 0);
      for (size_t c = 0; c + 1 < count.size(); ++c) cell_start_[c + 1] = cell_start_[c] + count[c];
      cell_items_.resize(cell_start_.back());
      std::fill(count.begin(), count.end(), 0);
    }
  }
}

bool ObstacleIndex::cell_range(const Bounds& box, int& x0, int& y0, int& x1, int& y1) const {
  if (nx_ == 0) return false;
  const double fx0 = std::floor((box.xmin - x0_) / cell_);
  const double fy0 = std::floor((box.ymin - y0_) / cell_);
  const double fx1 = std::floor((box.xmax - x0_) / cell_);
  const double fy1 = std::floor((box.ymax - y0_) / cell_);
  if (fx1 < 0 || fy1 < 0 || fx0 >= nx_ || fy0 >= ny_) return false;
  x0 = static_cast<int>(std::max(0.0, fx0));
  y0 = static_cast<int>(std::max(0.0, fy0));
  x1 = static_cast<int>(std::min<double>(nx_ - 1, fx1));
  y1 = static_cast<int>(std::min<double>(ny_ - 1, fy1));
  return true;
}

void ObstacleIndex::set_moving(const World& world, double t) {
  moving_.clear();
  for (const auto& d : world.dynamic_obstacles) {
    moving_.push_back(d.shape_at(dynamic_obstacle_center(d, t)));
  }
}

void ObstacleIndex::set_moving_shapes(std::vector<Shape> shapes) { moving_ = std::move(shapes); }

std::optional<double> ObstacleIndex::ray_cast(const Eigen::Vector2d& origin, double angle,
                                              double max_range) const {
  return ray_cast(origin, angle, Eigen::Vector2d(std::cos(angle), std::sin(angle)), max_range);
}

std::optional<double> ObstacleIndex::ray_cast(const Eigen::Vector2d& origin, double angle,
                                              const Eigen::Vector2d& d, double max_range) const {
  std::optional<double> best;
  auto consider = [&](const Shape& s) {
    const auto t = veer::sim::ray_cast(origin, angle, best ? *best : max_range, s);
    if (t && (!best || *t < *best)) best = t;
  };
  for (const auto& s : moving_) consider(s);
  if (nx_ == 0) return best;
  // The exact test runs only when the ray meets the shape's disc nearer than the best hit.
  auto consider_static = [&](int i) {
    const Eigen::Vector3d& disc = discs_[i];
    const Eigen::Vector2d m = disc.head<2>() - origin;
    const double b = m.dot(d), r = disc.z();
    if (b < -r || b - r > (best ? *best : max_range)) return;
    if (m.squaredNorm() - b * b > r * r) return;
    if (const auto* c = std::get_if<Circle>(&shapes_[i])) {
      // The circle test of geometry.cpp, with the same arithmetic but the direction computed
      // once per ray rather than once per shape.
      const Eigen::Vector2d mo = origin - c->center;
      const double bo = mo.dot(d);
      const double co = mo.squaredNorm() - c->radius * c->radius;
      std::optional<double> t;
      if (co <= 0.0) t = 0.0;
      else if (bo <= 0.0 && bo * bo - co >= 0.0) t = std::max(0.0, -bo - std::sqrt(bo * bo - co));
      if (t && *t <= (best ? *best : max_range) && (!best || *t < *best)) best = t;
      return;
    }
    consider(shapes_[i]);
  };

  // Clip the ray to the grid's box (slab method) to find where it enters.
  const double gx1 = x0_ + nx_ * cell_, gy1 = y0_ + ny_ * cell_;
  double t_in = 0.0, t_out = max_range;
  for (int a = 0; a < 2; ++a) {
    const double o = origin[a], lo = a == 0 ? x0_ : y0_, hi = a == 0 ? gx1 : gy1;
    if (d[a] == 0.0) {
      if (o < lo || o > hi) return best;
      continue;
    }
    double t0 = (lo - o) / d[a], t1 = (hi - o) / d[a];
    if (t0 > t1) std::swap(t0, t1);
    t_in = std::max(t_in, t0);
    t_out = std::min(t_out, t1);
  }
  if (t_in > t_out) return best;

  // Amanatides-Woo: step from cell to cell in the order the ray crosses them.
  const Eigen::Vector2d start = origin + t_in * d;
  int ix = std::clamp(static_cast<int>(std::floor((start.x() - x0_) / cell_)), 0, nx_ - 1);
  int iy = std::clamp(static_cast<int>(std::floor((start.y() - y0_) / cell_)), 0, ny_ - 1);
  const int step_x = d.x() > 0 ? 1 : -1, step_y = d.y() > 0 ? 1 : -1;
  const double delta_x = d.x() != 0.0 ? cell_ / std::abs(d.x()) : kInf;
  const double delta_y = d.y() != 0.0 ? cell_ / std::abs(d.y()) : kInf;
  double next_x = d.x() != 0.0 ? (x0_ + (ix + (step_x > 0)) * cell_ - origin.x()) / d.x() : kInf;
  double next_y = d.y() != 0.0 ? (y0_ + (iy + (step_y > 0)) * cell_ - origin.y()) / d.y() : kInf;
  while (true) {
    const int c = iy * nx_ + ix;
    for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) consider_static(cell_items_[k]);
    const double t_exit = std::min(next_x, next_y);
    // A hit before the ray leaves this cell lies in a cell already searched.
    if (best && *best <= t_exit) break;
    if (t_exit > t_out) break;
    if (next_x < next_y) {
      ix += step_x;
      next_x += delta_x;
      if (ix < 0 || ix >= nx_) break;
    } else {
      iy += step_y;
      next_y += delta_y;
      if (iy < 0 || iy >= ny_) break;
    }
  }
  return best;
}

template <class Visit>
double ObstacleIndex::ring_search(int bx0, int by0, int bx1, int by1, Visit&& visit) const {
  double best = kInf;
  auto cell = [&](int ix, int iy) {
    if (ix < 0 || iy < 0 || ix >= nx_ || iy >= ny_) return;
    const int c = iy * nx_ + ix;
    for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
      best = std::min(best, visit(cell_items_[k]));
    }
  };
  // No cell of ring r lies nearer than (r - 1) cells to the box, and past max_r no ring
  // meets the grid.
  const int max_r = std::max({std::abs(bx0), std::abs(bx1 - (nx_ - 1)), std::abs(by0),
                              std::abs(by1 - (ny_ - 1)), std::abs(bx1), std::abs(by1),
                              std::abs(bx0 - (nx_ - 1)), std::abs(by0 - (ny_ - 1))});
  for (int r = 0; r <= max_r; ++r) {
    if ((r - 1) * cell_ > best) break;
    if (r == 0) {
      for (int iy = std::max(0, by0); iy <= std::min(ny_ - 1, by1); ++iy) {
        for (int ix = std::max(0, bx0); ix <= std::min(nx_ - 1, bx1); ++ix) cell(ix, iy);
      }
      continue;
    }
    for (int ix = bx0 - r; ix <= bx1 + r; ++ix) {
      cell(ix, by0 - r);
      cell(ix, by1 + r);
    }
    for (int iy = by0 - r + 1; iy <= by1 + r - 1; ++iy) {
      cell(bx0 - r, iy);
      cell(bx1 + r, iy);
    }
  }
  return best;
}

double ObstacleIndex::clearance(const Eigen::Vector2d& p) const {
  double best = kInf;
  for (const auto& s : moving_) best = std::min(best, distance(p, s));
  if (nx_ == 0) return best;
  // The cell of p, which may lie outside the grid.
  const int px = static_cast<int>(std::floor((p.x() - x0_) / cell_));
  const int py = static_cast<int>(std::floor((p.y() - y0_) / cell_));
  return std::min(best, ring_search(px, py, px, py, [&](int i) { return distance(p, shapes_[i]); }));
}

double ObstacleIndex::clearance(const Polygon& polygon) const {
  double best = kInf;
  if (polygon.points.empty()) return best;
  for (const auto& s : moving_) best = std::min(best, distance(polygon, s));
  if (nx_ == 0) return best;
  const Bounds box = bounding_box(polygon);
  auto cell_of = [this](double v, double origin) {
    return static_cast<int>(std::floor((v - origin) / cell_));
  };
  return std::min(best, ring_search(cell_of(box.xmin, x0_), cell_of(box.ymin, y0_),
                                    cell_of(box.xmax, x0_), cell_of(box.ymax, y0_),
                                    [&](int i) { return distance(polygon, shapes_[i]); }));
}

std::optional<ObstacleIndex::Contact> ObstacleIndex::contact(const Polygon& footprint) const {
  for (size_t i = 0; i < moving_.size(); ++i) {
    if (veer::sim::intersects(footprint, moving_[i])) return Contact{true, static_cast<int>(i)};
  }
  if (footprint.points.empty()) return std::nullopt;
  int cx0, cy0, cx1, cy1;
  if (!cell_range(bounding_box(footprint), cx0, cy0, cx1, cy1)) return std::nullopt;
  for (int iy = cy0; iy <= cy1; ++iy) {
    for (int ix = cx0; ix <= cx1; ++ix) {
      const int c = iy * nx_ + ix;
      for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
        if (veer::sim::intersects(footprint, shapes_[cell_items_[k]])) {
          return Contact{false, cell_items_[k]};
        }
      }
    }
  }
  return std::nullopt;
}

bool ObstacleIndex::intersects(const Polygon& footprint) const {
  return contact(footprint).has_value();
}

}  // namespace veer::sim
