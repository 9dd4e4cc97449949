// Footprint checks against a costmap view, prepared once per footprint so that a controller
// can call them ~10^5 times a control cycle.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "veer_core/cost_values.hpp"
#include "veer_core/costmap_view.hpp"
#include "veer_core/footprint.hpp"

namespace veer::core {

/// Checks one footprint at poses (x, y, yaw of base_link in the view's frame) against one
/// view; both must outlive the checker. Polygons are checked along their outline, the cells
/// of each edge found as costmap_2d's FootprintCollisionChecker finds them (Bresenham between
/// the corner cells).
class FootprintChecker {
 public:
  FootprintChecker(const CostmapView& view, const Footprint& footprint)
      : view_(&view), footprint_(&footprint) {
    const double res = view.resolution();
    if (view.inflation()) {
      const InflationLaw& law = *view.inflation();
      // A lethal cell under the outline lies within circumscribed_radius + 2 cells (corner
      // cell centres, Bresenham's half cell, the centre cell's own offset) of the centre
      // cell's centre, so the centre cell then costs at least law.cost() of that distance.
      no_lethal_below_ = law.cost(footprint.circumscribed_radius() + 2.0 * res);
      centre_decides_ = footprint.is_circle() &&
                        footprint.circumscribed_radius() <= law.inscribed_radius + 1e-9;
      inscribed_means_collision_ = footprint.inscribed_radius() + 1e-9 >= law.inscribed_radius;
    }
  }

  /// The highest cost under the footprint: for a polygon, of the cell under (x, y) and of the
  /// cells under the outline (kNoInformation as soon as one is off the map); for a disc, of
  /// the cell under its centre, as costmap_2d does for circular robots (the inflation holds
  /// the distance). Stops early at kLethalObstacle.
  uint8_t cost(double x, double y, double yaw) const {
    int cx, cy;
    if (!view_->world_to_map(x, y, cx, cy)) return kNoInformation;
    const uint8_t centre = view_->cost(cx, cy);
    if (footprint_->is_circle() || centre == kLethalObstacle) return centre;
    return outline_max(x, y, yaw, centre, /*off_map_is_unknown=*/true);
  }

  /// True when the footprint overlaps a kLethalObstacle cell: for a polygon, a cell under its
  /// outline or its centre; for a disc, any cell whose centre it covers. Also true when the
  /// centre cell is kInscribedInflatedObstacle and the footprint is no thinner than the one
  /// the view was inflated for. Cells of kNoInformation and cells off the map do not collide
  /// (ask cost() for those), except that a centre off the map does.
  bool collides(double x, double y, double yaw) const {
    int cx, cy;
    if (!view_->world_to_map(x, y, cx, cy)) return true;
    const uint8_t centre = view_->cost(cx, cy);
    if (centre == kLethalObstacle) return true;
    if (centre == kInscribedInflatedObstacle && inscribed_means_collision_) return true;
    if (centre != kNoInformation && centre < no_lethal_below_) return false;
    if (centre_decides_) return false;
    if (footprint_->is_circle()) return disc_touches_lethal(x, y);
    return outline_max(x, y, yaw, 0, /*off_map_is_unknown=*/false) == kLethalObstacle;
  }

  /// Signed distance (m) from the footprint at the pose to the nearest kLethalObstacle cell
  /// centre within `horizon` of it: negative when a cell centre lies inside the footprint;
  /// `horizon` when none is that close. Graded where collides() is yes or no: a motion out of
  /// a tight spot raises it.
  double clearance(double x, double y, double yaw, double horizon) const {
    const GridGeometry& g = view_->geometry();
    const double reach = footprint_->circumscribed_radius() + horizon;
    const double res = g.resolution;
    const int x0 = std::max(0, static_cast<int>(std::floor((x - reach - g.origin.x()) / res)));
    const int y0 = std::max(0, static_cast<int>(std::floor((y - reach - g.origin.y()) / res)));
    const int x1 = std::min(g.size_x - 1, static_cast<int>(std::floor((x + reach - g.origin.x()) / res)));
    const int y1 = std::min(g.size_y - 1, static_cast<int>(std::floor((y + reach - g.origin.y()) / res)));
    const double c = std::cos(yaw), s = std::sin(yaw);
    double best = horizon;
    for (int my = y0; my <= y1; ++my) {
      for (int mx = x0; mx <= x1; ++mx) {
        if (view_->cost(mx, my) != kLethalObstacle) continue;
        const Eigen::Vector2d d = g.map_to_world(mx, my) - Eigen::Vector2d(x, y);
        // The cell centre in base_link.
        const Eigen::Vector2d q(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
        best = std::min(best, signed_distance(q));
      }
    }
    return best;
  }

 private:
  // Signed distance from the footprint (in base_link) to the point q: negative inside.
  double signed_distance(const Eigen::Vector2d& q) const {
    if (footprint_->is_circle()) return q.norm() - footprint_->circumscribed_radius();
    const std::vector<Eigen::Vector2d>& pts = footprint_->points();
    double d = std::numeric_limits<double>::infinity();
    bool inside = false;
    for (std::size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) {
      const Eigen::Vector2d& a = pts[j];
      const Eigen::Vector2d& b = pts[i];
      const Eigen::Vector2d ab = b - a;
      const double t = std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      d = std::min(d, (a + t * ab - q).norm());
      if ((a.y() > q.y()) != (b.y() > q.y()) &&
          q.x() < a.x() + (q.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x())) {
        inside = !inside;
      }
    }
    return inside ? -d : d;
  }

  // The highest cost along the outline at the pose, starting from `start`; stops at lethal.
  uint8_t outline_max(double x, double y, double yaw, uint8_t start,
                      bool off_map_is_unknown) const {
    const std::vector<Eigen::Vector2d>& pts = footprint_->points();
    const double c = std::cos(yaw), s = std::sin(yaw);
    const double inv_res = 1.0 / view_->resolution();
    const Eigen::Vector2d& o = view_->origin();
    auto cell_of = [&](const Eigen::Vector2d& p, int& mx, int& my) {
      mx = static_cast<int>(std::floor((x + c * p.x() - s * p.y() - o.x()) * inv_res));
      my = static_cast<int>(std::floor((y + s * p.x() + c * p.y() - o.y()) * inv_res));
    };
    uint8_t best = start;
    int x0, y0;
    cell_of(pts.back(), x0, y0);
    for (const Eigen::Vector2d& p : pts) {
      int x1, y1;
      cell_of(p, x1, y1);
      if (!line_max(x0, y0, x1, y1, best, off_map_is_unknown)) return best;
      x0 = x1;
      y0 = y1;
    }
    return best;
  }

  // Bresenham from (x0, y0) to (x1, y1), both ends included, raising `best`; false once the
  // answer is final (lethal, or off the map when that means unknown).
  bool line_max(int x0, int y0, int x1, int y1, uint8_t& best, bool off_map_is_unknown) const {
    const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
    const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    int err = dx + dy;
    while (true) {
      if (view_->contains(x0, y0)) {
        const uint8_t v = view_->cost(x0, y0);
        if (v == kLethalObstacle) {
          best = v;
          return false;
        }
        if (v > best && (off_map_is_unknown || v != kNoInformation)) best = v;
      } else if (off_map_is_unknown) {
        best = kNoInformation;
        return false;
      }
      if (x0 == x1 && y0 == y1) return true;
      const int e2 = 2 * err;
      if (e2 >= dy) {
        err += dy;
        x0 += sx;
      }
      if (e2 <= dx) {
        err += dx;
        y0 += sy;
      }
    }
  }

  // True when a lethal cell's centre lies within the disc's radius of (x, y).
  bool disc_touches_lethal(double x, double y) const {
    const double r = footprint_->circumscribed_radius();
    const GridGeometry& g = view_->geometry();
    int x0, y0, x1, y1;
    const double res = g.resolution;
    x0 = std::max(0, static_cast<int>(std::floor((x - r - g.origin.x()) / res)));
    y0 = std::max(0, static_cast<int>(std::floor((y - r - g.origin.y()) / res)));
    x1 = std::min(g.size_x - 1, static_cast<int>(std::floor((x + r - g.origin.x()) / res)));
    y1 = std::min(g.size_y - 1, static_cast<int>(std::floor((y + r - g.origin.y()) / res)));
    for (int my = y0; my <= y1; ++my) {
      for (int mx = x0; mx <= x1; ++mx) {
        if (view_->cost(mx, my) != kLethalObstacle) continue;
        if ((g.map_to_world(mx, my) - Eigen::Vector2d(x, y)).squaredNorm() <= r * r) return true;
      }
    }
    return false;
  }

  const CostmapView* view_;
  const Footprint* footprint_;
  uint8_t no_lethal_below_{0};  ///< A centre cost below this rules out a lethal outline cell.
  bool centre_decides_{false};  ///< A disc no wider than the inscribed radius: centre only.
  bool inscribed_means_collision_{false};
};

}  // namespace veer::core
