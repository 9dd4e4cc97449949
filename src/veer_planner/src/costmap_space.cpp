#include "veer_planner/costmap_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "veer_core/cost_values.hpp"

namespace veer::planner {
namespace {

using veer::core::kFreeSpace;
using veer::core::kInscribedInflatedObstacle;
using veer::core::kLethalObstacle;
using veer::core::kNoInformation;

// Values within `eps` (in cells) of a cell boundary count as on it: a motion touching a
// boundary touches both cells beside it, so rounding never lets a motion slip between two
// blocked cells. Planned motions keep the larger margin, so that every piece of a planned
// motion (a resampled path) passes the check of a given path.
constexpr double kPlanningEps = 1e-6;
constexpr double kCheckingEps = 1e-9;

// The lowest cell index whose closed interval [i, i + 1] holds `v` (within `eps`).
int lowest_touching(double v, double eps) {
  const double f = std::floor(v);
  int i = static_cast<int>(f);
  if (v - f < eps) --i;
  return i;
}
// The highest cell index whose closed interval [i, i + 1] holds `v` (within `eps`).
int highest_touching(double v, double eps) {
  const double f = std::floor(v);
  int i = static_cast<int>(f);
  if (f + 1.0 - v < eps) ++i;
  return i;
}

double wrap_angle(double a) { return std::remainder(a, 2.0 * M_PI); }

}  // namespace

CostmapSpace::CostmapSpace(const veer::core::CostmapView& view,
                           const veer::core::Footprint& footprint, double cost_weight,
                           bool allow_unknown)
    : view_(view),
      position_footprint_(veer::core::Footprint::circle(footprint.inscribed_radius())),
      footprint_(&footprint),
      position_checker_(view_, position_footprint_),
      footprint_checker_(view_, *footprint_),
      cost_weight_(cost_weight),
      allow_unknown_(allow_unknown) {
  point_robot_ = footprint.is_circle() && footprint.circumscribed_radius() <= 0.0;
  const std::size_t n = view_.empty() ? 0 : view_.geometry().cell_count();
  passable_ = std::make_unique<std::atomic<uint8_t>[]>(n);
  for (std::size_t i = 0; i < n; ++i) passable_[i].store(0, std::memory_order_relaxed);
  if (cost_weight_ > 0.0) {
    const uint8_t* c = view_.data();
    for (std::size_t i = 0; i < n && !soft_costs_; ++i) {
      soft_costs_ = c[i] != kFreeSpace && c[i] < kLethalObstacle;
    }
  }
}

bool CostmapSpace::compute_passable(int mx, int my) const {
  const uint8_t c = view_.cost(mx, my);
  if (c == kLethalObstacle) return false;
  if (c == kNoInformation) {
    if (!allow_unknown_) return false;
  }
  if (point_robot_) return true;
  const Eigen::Vector2d centre = view_.map_to_world(mx, my);
  return !position_checker_.collides(centre.x(), centre.y(), 0.0);
}

bool CostmapSpace::cell_passable(int mx, int my) const {
  if (!view_.contains(mx, my)) return false;
  std::atomic<uint8_t>& slot = passable_[view_.geometry().index(mx, my)];
  uint8_t state = slot.load(std::memory_order_relaxed);
  if (state == 0) {
    state = compute_passable(mx, my) ? 1 : 2;
    slot.store(state, std::memory_order_relaxed);
  }
  return state == 1;
}

double CostmapSpace::cell_cost_factor(int mx, int my) const {
  if (!view_.contains(mx, my)) return 1.0 + cost_weight_;
  const uint8_t c = view_.cost(mx, my);
  if (c == kNoInformation) return 1.0;
  const double scaled = std::min<double>(c, kInscribedInflatedObstacle - 1) /
                        static_cast<double>(kInscribedInflatedObstacle - 1);
  return 1.0 + cost_weight_ * scaled;
}

bool CostmapSpace::point_valid(const Eigen::Vector2d& p) const {
  int mx, my;
  if (!view_.world_to_map(p.x(), p.y(), mx, my)) return false;
  return cell_passable(mx, my);
}

bool CostmapSpace::pose_valid(const Pose2D& pose) const {
  if (!point_valid({pose.x, pose.y})) return false;
  return point_robot_ || !footprint_checker_.collides(pose.x, pose.y, pose.yaw);
}

bool CostmapSpace::cells_passable_along(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                        double eps) const {
  if (!std::isfinite(a.x()) || !std::isfinite(a.y()) || !std::isfinite(b.x()) ||
      !std::isfinite(b.y())) {
    return false;
  }
  const double inv = 1.0 / view_.resolution();
  const Eigen::Vector2d& o = view_.origin();
  const double x0 = (a.x() - o.x()) * inv, y0 = (a.y() - o.y()) * inv;
  const double x1 = (b.x() - o.x()) * inv, y1 = (b.y() - o.y()) * inv;
  // Walk the slices of the major axis (the one the motion advances more along, so that the
  // minor coordinate is well conditioned), each slice widened by eps; in each, the cells of
  // the minor axis the motion touches.
  const bool x_major = std::abs(x1 - x0) >= std::abs(y1 - y0);
  const double u0 = x_major ? x0 : y0, v0 = x_major ? y0 : x0;
  const double u1 = x_major ? x1 : y1, v1 = x_major ? y1 : x1;
  const double du = u1 - u0;
  const double slope = du != 0.0 ? (v1 - v0) / du : 0.0;
  const double umin = std::min(u0, u1), umax = std::max(u0, u1);
  const int i_first = lowest_touching(umin, eps), i_last = highest_touching(umax, eps);
  for (int i = i_first; i <= i_last; ++i) {
    const double ua = std::max(i - eps, umin), ub = std::min(i + 1 + eps, umax);
    if (ua > ub) continue;
    const double va = v0 + (ua - u0) * slope, vb = v0 + (ub - u0) * slope;
    const int j_first = lowest_touching(std::min(va, vb), eps);
    const int j_last = highest_touching(std::max(va, vb), eps);
    for (int j = j_first; j <= j_last; ++j) {
      if (!(x_major ? cell_passable(i, j) : cell_passable(j, i))) return false;
    }
  }
  return true;
}

bool CostmapSpace::motion_valid(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  if (!cells_passable_along(a, b, kPlanningEps)) return false;
  if (point_robot_) return true;
  const Eigen::Vector2d d = b - a;
  const double len = d.norm();
  const double yaw = len > 0.0 ? std::atan2(d.y(), d.x()) : 0.0;
  const int steps = std::max(1, static_cast<int>(std::ceil(len / (0.5 * view_.resolution()))));
  for (int k = 0; k <= steps; ++k) {
    const Eigen::Vector2d p = a + d * (static_cast<double>(k) / steps);
    if (footprint_checker_.collides(p.x(), p.y(), yaw)) return false;
  }
  return true;
}

bool CostmapSpace::motion_valid(const Pose2D& a, const Pose2D& b) const {
  const Eigen::Vector2d pa(a.x, a.y), pb(b.x, b.y);
  if (!cells_passable_along(pa, pb, kCheckingEps)) return false;
  if (point_robot_) return true;
  const double len = (pb - pa).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(len / (0.5 * view_.resolution()))));
  for (int k = 0; k <= steps; ++k) {
    const Eigen::Vector2d p = pa + (pb - pa) * (static_cast<double>(k) / steps);
    if (footprint_checker_.collides(p.x(), p.y(), a.yaw)) return false;
  }
  return turn_valid(pb, a.yaw, b.yaw);
}

bool CostmapSpace::turn_valid(const Eigen::Vector2d& at, double yaw_from, double yaw_to) const {
  if (!heading_matters()) return true;
  const double turn = wrap_angle(yaw_to - yaw_from);
  const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(turn) / 0.1)));
  for (int k = 0; k <= steps; ++k) {
    const double yaw = yaw_from + turn * (static_cast<double>(k) / steps);
    if (footprint_checker_.collides(at.x(), at.y(), yaw)) return false;
  }
  return true;
}

double CostmapSpace::motion_cost(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const double len = (b - a).norm();
  if (!soft_costs_ || len == 0.0) return len;
  // Amanatides and Woo's traversal: the parameter t runs from 0 to 1 along a -> b; each cell
  // contributes the stretch of t it holds times its cost factor.
  const double inv = 1.0 / view_.resolution();
  const Eigen::Vector2d& o = view_.origin();
  const double x0 = (a.x() - o.x()) * inv, y0 = (a.y() - o.y()) * inv;
  const double dx = (b.x() - a.x()) * inv, dy = (b.y() - a.y()) * inv;
  int ix = static_cast<int>(std::floor(x0)), iy = static_cast<int>(std::floor(y0));
  const int step_x = dx > 0.0 ? 1 : -1, step_y = dy > 0.0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double t_max_x = dx != 0.0 ? ((ix + (dx > 0.0 ? 1 : 0)) - x0) / dx : kInf;
  double t_max_y = dy != 0.0 ? ((iy + (dy > 0.0 ? 1 : 0)) - y0) / dy : kInf;
  const double t_delta_x = dx != 0.0 ? 1.0 / std::abs(dx) : kInf;
  const double t_delta_y = dy != 0.0 ? 1.0 / std::abs(dy) : kInf;
  double t = 0.0, sum = 0.0;
  const int max_cells = static_cast<int>(std::abs(dx) + std::abs(dy)) + 4;
  for (int n = 0; n < max_cells; ++n) {
    const double t_next = std::min({t_max_x, t_max_y, 1.0});
    sum += (t_next - t) * cell_cost_factor(ix, iy);
    t = t_next;
    if (t >= 1.0) break;
    if (t_max_x < t_max_y) {
      ix += step_x;
      t_max_x += t_delta_x;
    } else {
      iy += step_y;
      t_max_y += t_delta_y;
    }
  }
  if (t < 1.0) sum += (1.0 - t) * cell_cost_factor(ix, iy);
  return sum * len;
}

}  // namespace veer::planner
