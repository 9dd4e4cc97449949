#include "veer_sim/robot.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace veer::sim {
namespace {

// Below this turn rate a step is integrated as a straight line.
constexpr double kStraightW = 1e-9;
constexpr double kPi = 3.14159265358979323846;

// Moves `value` towards `target` by at most `max_step`.
double approach(double value, double target, double max_step) {
  return value + std::clamp(target - value, -max_step, max_step);
}

// The next linear velocity: it brakes at the deceleration limit down to zero and speeds up
// at the acceleration limit, so a reversal brakes first and then speeds up within one step.
double next_v(double v, double target, double acc, double dec, double dt) {
  const bool slowing = (v > 0.0 && target < v) || (v < 0.0 && target > v);
  if (!slowing) return approach(v, target, acc * dt);
  const bool crosses_zero = (v > 0.0 && target < 0.0) || (v < 0.0 && target > 0.0);
  if (!crosses_zero) return approach(v, target, dec * dt);
  const double brake_time = std::abs(v) / dec;
  if (brake_time >= dt) return approach(v, 0.0, dec * dt);
  return approach(0.0, target, acc * (dt - brake_time));
}

}  // namespace

Pose2D integrate_arc(const Pose2D& pose, double v, double w, double dt) {
  Pose2D out = pose;
  const double dyaw = w * dt;
  if (std::abs(w) < kStraightW) {
    // A straight line; the tiny turn is taken at the middle of the step.
    const double mid = pose.yaw + 0.5 * dyaw;
    out.x += v * dt * std::cos(mid);
    out.y += v * dt * std::sin(mid);
  } else {
    const double r = v / w;
    out.x += r * (std::sin(pose.yaw + dyaw) - std::sin(pose.yaw));
    out.y -= r * (std::cos(pose.yaw + dyaw) - std::cos(pose.yaw));
  }
  out.yaw = std::remainder(pose.yaw + dyaw, 2.0 * kPi);
  return out;
}

DiffDriveRobot::DiffDriveRobot(RobotConfig config, Pose2D start)
    : config_(std::move(config)), pose_(start) {
  config_.validate();
}

void DiffDriveRobot::reset(const Pose2D& pose, double v, double w, double t) {
  pose_ = pose;
  v_ = v;
  w_ = w;
  cmd_v_ = v;
  cmd_w_ = w;
  last_cmd_t_ = t;
}

bool DiffDriveRobot::set_command(double v, double w, double t) {
  if (!std::isfinite(v) || !std::isfinite(w) || !std::isfinite(t)) return false;
  cmd_v_ = std::clamp(v, config_.min_v, config_.max_v);
  cmd_w_ = std::clamp(w, -config_.max_w, config_.max_w);
  last_cmd_t_ = t;
  return true;
}

void DiffDriveRobot::step(double dt, double t) {
  if (!(dt > 0.0)) return;
  const bool timed_out = t - last_cmd_t_ > config_.cmd_timeout_s;
  const double target_v = timed_out ? 0.0 : cmd_v_;
  const double target_w = timed_out ? 0.0 : cmd_w_;
  v_ = next_v(v_, target_v, config_.max_acc_v, config_.max_dec_v, dt);
  w_ = approach(w_, target_w, config_.max_acc_w * dt);
  pose_ = integrate_arc(pose_, v_, w_, dt);
}

}  // namespace veer::sim
