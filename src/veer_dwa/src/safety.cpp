#include "veer_dwa/safety.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace veer::dwa {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void require(bool ok, const char* field, const char* reason) {
  if (!ok) throw std::invalid_argument(std::string("SafetyConfig.") + field + ": " + reason);
}

double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double u = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + u * ab)).norm();
}

// Where the arc (v, w) from (x, y, yaw) (c0, s0 its heading's cosine and sine) has the robot
// after tau seconds held: its position and heading.
struct ArcPose {
  double x, y, yaw;
};
ArcPose arc_pose(double x, double y, double yaw, double c0, double s0, double v, double w, double tau) {
  const double th = yaw + w * tau;
  if (std::abs(w) > 1e-9) return {x + v / w * (std::sin(th) - s0), y - v / w * (std::cos(th) - c0), th};
  return {x + v * tau * c0, y + v * tau * s0, th};
}

}  // namespace

void SafetyConfig::validate() const {
  require(std::isfinite(time_before_collision) && time_before_collision >= 0.0,
          "time_before_collision", "must be finite and not negative");
  require(std::isfinite(horizon) && horizon > 0.0, "horizon", "must be positive");
  require(std::isfinite(dec_v) && dec_v > 0.0, "dec_v", "must be positive");
  require(std::isfinite(dec_w) && dec_w > 0.0, "dec_w", "must be positive");
  require(std::isfinite(dt) && dt > 0.0 && dt <= horizon, "dt", "must be positive and at most horizon");
  require(std::isfinite(padding) && padding >= 0.0, "padding", "must be finite and not negative");
  require(std::isfinite(stop_below) && stop_below >= 0.0 && stop_below <= 1.0, "stop_below",
          "must lie in [0, 1]");
}

CollisionMonitor::CollisionMonitor(SafetyConfig config, const core::Footprint& footprint)
    : config_((config.validate(), config)) {
  if (footprint.is_circle()) {
    radius_ = footprint.circumscribed_radius() + config_.padding;
  } else {
    for (const Eigen::Vector2d& p : footprint.points()) {
      polygon_.emplace_back(p.x() + std::copysign(config_.padding, p.x()),
                            p.y() + std::copysign(config_.padding, p.y()));
      radius_ = std::max(radius_, polygon_.back().norm());
    }
  }
}

bool CollisionMonitor::inside(const Eigen::Vector2d& p) const {
  if (polygon_.empty()) return p.norm() <= radius_;
  bool in = false;
  for (size_t i = 0, j = polygon_.size() - 1; i < polygon_.size(); j = i++) {
    const Eigen::Vector2d &a = polygon_[i], &b = polygon_[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      in = !in;
    }
  }
  return in;
}

double CollisionMonitor::distance_out(const Eigen::Vector2d& p) const {
  if (inside(p)) return 0.0;
  if (polygon_.empty()) return p.norm() - radius_;
  double d = kInf;
  for (size_t i = 0, j = polygon_.size() - 1; i < polygon_.size(); j = i++) {
    d = std::min(d, segment_distance(p, polygon_[j], polygon_[i]));
  }
  return d;
}

double CollisionMonitor::time_to_contact(double x, double y, double yaw, double v, double w,
                                         const std::vector<Eigen::Vector2d>& points,
                                         const std::vector<MovingObstacle>& moving) const {
  const double dt = config_.dt;
  const int steps = static_cast<int>(std::ceil(config_.horizon / dt - 1e-9));
  const double travel = (std::abs(v) + std::abs(w) * radius_) * config_.horizon;
  const double c0 = std::cos(yaw), s0 = std::sin(yaw);
  const auto at_start = [&](const Eigen::Vector2d& q) {
    const double dx = q.x() - x, dy = q.y() - y;
    return Eigen::Vector2d(c0 * dx + s0 * dy, -s0 * dx + c0 * dy);
  };
  // Only the returns the footprint can reach within the horizon; one already inside it at
  // the start is the robot's own or noise (and the planner's business), no contact ahead.
  std::vector<Eigen::Vector2d> near;
  for (const Eigen::Vector2d& p : points) {
    if ((p - Eigen::Vector2d(x, y)).norm() <= radius_ + travel && !inside(at_start(p))) near.push_back(p);
  }
  // Likewise a mover that touches the footprint now: the planner's evasion deals with it.
  std::vector<const MovingObstacle*> movers;
  for (const MovingObstacle& m : moving) {
    if (distance_out(at_start(m.position)) - m.radius > 0.0) movers.push_back(&m);
  }
  for (int k = 1; k <= steps; ++k) {
    const double t = k * dt;
    const ArcPose at = arc_pose(x, y, yaw, c0, s0, v, w, t);
    const double px = at.x, py = at.y, c = std::cos(at.yaw), s = std::sin(at.yaw);
    const auto local = [&](const Eigen::Vector2d& q) {
      const double dx = q.x() - px, dy = q.y() - py;
      return Eigen::Vector2d(c * dx + s * dy, -s * dx + c * dy);
    };
    for (const Eigen::Vector2d& q : near) {
      if (inside(local(q))) return t;
    }
    for (const MovingObstacle* m : movers) {
      if (distance_out(local(m->position + m->velocity * t)) - m->radius <= 0.0) return t;
    }
  }
  return kInf;
}

double CollisionMonitor::braking_contact(double x, double y, double yaw, double v, double w,
                                         const std::vector<Eigen::Vector2d>& points,
                                         const std::vector<MovingObstacle>& moving) const {
  // Braking keeps the curve: after t the robot has gone s(t) along it and turned w/v of that.
  const bool driving = std::abs(v) > 1e-9;
  const double u0 = driving ? std::abs(v) : std::abs(w);
  if (u0 <= 1e-9) return kInf;
  const double a = driving ? config_.dec_v : config_.dec_w;
  const double stop = u0 / a;
  const double c0 = std::cos(yaw), s0 = std::sin(yaw);
  const auto to_base = [](const Eigen::Vector2d& q, double px, double py, double c, double s) {
    const double dx = q.x() - px, dy = q.y() - py;
    return Eigen::Vector2d(c * dx + s * dy, -s * dx + c * dy);
  };
  const double travel = (std::abs(v) + std::abs(w) * radius_) * stop;
  std::vector<Eigen::Vector2d> near;
  for (const Eigen::Vector2d& p : points) {
    if ((p - Eigen::Vector2d(x, y)).norm() <= radius_ + travel && !inside(to_base(p, x, y, c0, s0))) {
      near.push_back(p);
    }
  }
  std::vector<const MovingObstacle*> movers;
  for (const MovingObstacle& m : moving) {
    if (distance_out(to_base(m.position, x, y, c0, s0)) - m.radius > 0.0) movers.push_back(&m);
  }
  const int steps = std::max(1, static_cast<int>(std::ceil(stop / config_.dt - 1e-9)));
  for (int k = 1; k <= steps; ++k) {
    const double t = std::min(stop, k * config_.dt);
    // The fraction of the held motion covered by t: u0 t - a t^2 / 2 over u0.
    const double tau = t - a * t * t / (2.0 * u0);
    const ArcPose at = arc_pose(x, y, yaw, c0, s0, v, w, tau);
    const double px = at.x, py = at.y, c = std::cos(at.yaw), s = std::sin(at.yaw);
    for (const Eigen::Vector2d& q : near) {
      if (inside(to_base(q, px, py, c, s))) return t;
    }
    for (const MovingObstacle* m : movers) {
      if (distance_out(to_base(m->position + m->velocity * t, px, py, c, s)) - m->radius <= 0.0) return t;
    }
  }
  return kInf;
}

SafetyVerdict CollisionMonitor::check(double x, double y, double yaw, double v, double w,
                                      const std::vector<Eigen::Vector2d>& points,
                                      const std::vector<MovingObstacle>& moving) const {
  SafetyVerdict out;
  out.v = v;
  out.w = w;
  if (!config_.enabled || (v == 0.0 && w == 0.0)) return out;
  // A command that cannot be braked before a contact: stop.
  const double braking = braking_contact(x, y, yaw, v, w, points, moving);
  if (std::isfinite(braking)) {
    out.time_to_contact = braking;
    out.scale = 0.0;
    out.action = SafetyAction::kStopped;
    out.v = out.w = 0.0;
    return out;
  }
  if (!(config_.time_before_collision > 0.0)) return out;
  out.time_to_contact = time_to_contact(x, y, yaw, v, w, points, moving);
  if (!(out.time_to_contact < config_.time_before_collision)) return out;
  // At the speed times s the contact with what stands comes at T / s.
  out.scale = config_.time_before_collision > 0.0 ? out.time_to_contact / config_.time_before_collision : 0.0;
  if (out.scale < config_.stop_below) {
    out.scale = 0.0;
    out.action = SafetyAction::kStopped;
  } else {
    out.action = SafetyAction::kSlowed;
  }
  out.v = v * out.scale;
  out.w = w * out.scale;
  return out;
}

}  // namespace veer::dwa
