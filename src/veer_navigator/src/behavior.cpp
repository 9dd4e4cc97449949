#include "veer_navigator/behavior.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace veer::nav {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

std::string BehaviorLimits::validate() const {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(max_rotational_vel)) return "max_rotational_vel must be > 0";
  if (!positive(min_rotational_vel) || min_rotational_vel > max_rotational_vel) {
    return "min_rotational_vel must be > 0 and at most max_rotational_vel";
  }
  if (!positive(rotational_acc_lim)) return "rotational_acc_lim must be > 0";
  if (!positive(max_back_up_speed)) return "max_back_up_speed must be > 0";
  if (!std::isfinite(simulate_ahead_time) || simulate_ahead_time < 0.0) {
    return "simulate_ahead_time must be >= 0";
  }
  if (!positive(check_step)) return "check_step must be > 0";
  if (!positive(pose_patience)) return "pose_patience must be > 0";
  return {};
}

Behavior::Behavior(Kind kind, double now, double allowance, const BehaviorLimits& limits)
    : kind_(kind), limits_(limits), start_(now), allowance_(allowance) {
  const std::string bad = limits.validate();
  require(bad.empty(), bad);
  require(std::isfinite(allowance) && allowance >= 0.0,
          "time_allowance must be finite and >= 0");
}

Behavior Behavior::spin(double target_yaw, double time_allowance, double now,
                        const BehaviorLimits& limits) {
  require(std::isfinite(target_yaw), "target_yaw is not finite");
  Behavior b(Kind::kSpin, now, time_allowance, limits);
  b.target_ = target_yaw;
  return b;
}

Behavior Behavior::back_up(double distance, double speed, double time_allowance, double now,
                           const BehaviorLimits& limits) {
  require(std::isfinite(distance) && distance != 0.0, "target.x must be finite and not 0");
  require(std::isfinite(speed) && speed != 0.0, "speed must be finite and not 0");
  Behavior b(Kind::kBackUp, now, time_allowance, limits);
  // As Nav2's BackUp: the signs do not matter, it always drives backwards.
  b.target_ = std::abs(distance);
  b.speed_ = std::min(std::abs(speed), limits.max_back_up_speed);
  return b;
}

Behavior Behavior::wait(double duration, double now) {
  require(std::isfinite(duration) && duration >= 0.0, "time must be finite and >= 0");
  Behavior b(Kind::kWait, now, duration, BehaviorLimits{});
  return b;
}

double Behavior::progress(double now) const {
  switch (kind_) {
    case Kind::kSpin: return turned_;
    case Kind::kBackUp: return driven_;
    case Kind::kWait: return std::max(0.0, allowance_ - (now - start_));
  }
  return 0.0;
}

bool Behavior::clear_ahead(const Pose2D& pose, const Command& cmd, double rest,
                           const CollisionCheck& collides) const {
  if (!collides) return true;
  const double rate = kind_ == Kind::kSpin ? std::abs(cmd.w) : std::abs(cmd.v);
  const double horizon = std::min(limits_.simulate_ahead_time, rate > 0.0 ? rest / rate : 0.0);
  for (double t = limits_.check_step; t <= horizon + 1e-9; t += limits_.check_step) {
    Pose2D p = pose;
    p.yaw += cmd.w * t;
    p.x += cmd.v * t * std::cos(pose.yaw);
    p.y += cmd.v * t * std::sin(pose.yaw);
    if (collides(p)) return false;
  }
  return true;
}

Behavior::Step Behavior::step(double now, const std::optional<Pose2D>& pose,
                              const CollisionCheck& collides) {
  Step s;
  const double elapsed = now - start_;
  if (kind_ == Kind::kWait) {
    if (elapsed >= allowance_) {
      s.end = End::kSucceeded;
      s.why = "waited " + std::to_string(allowance_) + " s";
    }
    return s;
  }
  if (!pose) {
    if (!pose_lost_since_) pose_lost_since_ = now;
    if (now - *pose_lost_since_ >= limits_.pose_patience) {
      s.end = End::kNoPose;
      s.why = "no robot pose for " + std::to_string(limits_.pose_patience) + " s";
    }
    return s;  // a zero command meanwhile
  }
  pose_lost_since_.reset();
  if (!origin_) origin_ = last_ = pose;
  double rest = 0.0;
  if (kind_ == Kind::kSpin) {
    turned_ += angle_diff(pose->yaw, last_->yaw);
    last_ = pose;
    rest = std::abs(target_) - std::abs(turned_);
    if (rest <= 1e-3) {
      s.end = End::kSucceeded;
      s.why = "turned " + std::to_string(turned_) + " rad";
      return s;
    }
  } else {
    driven_ = std::hypot(pose->x - origin_->x, pose->y - origin_->y);
    rest = target_ - driven_;
    if (rest <= 0.0) {
      s.end = End::kSucceeded;
      s.why = "backed up " + std::to_string(driven_) + " m";
      return s;
    }
  }
  if (elapsed >= allowance_) {
    s.end = End::kTimeout;
    s.why = "not done within its time_allowance of " + std::to_string(allowance_) + " s";
    return s;
  }
  Command cmd;
  if (kind_ == Kind::kSpin) {
    const double w = std::clamp(std::sqrt(2.0 * limits_.rotational_acc_lim * rest),
                                limits_.min_rotational_vel, limits_.max_rotational_vel);
    cmd.w = std::copysign(w, target_);
  } else {
    cmd.v = -speed_;
  }
  if (!clear_ahead(*pose, cmd, rest, collides)) {
    s.end = End::kCollisionAhead;
    s.why = kind_ == Kind::kSpin ? "an obstacle in the turn" : "an obstacle behind";
    return s;
  }
  s.cmd = cmd;
  return s;
}

}  // namespace veer::nav
