#include "veer_navigator/navigator.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace veer::nav {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

double angle_diff(double a, double b) {
  double d = std::fmod(a - b + kPi, 2.0 * kPi);
  if (d < 0.0) d += 2.0 * kPi;
  return d - kPi;
}

const char* to_string(State s) {
  switch (s) {
    case State::kIdle: return "idle";
    case State::kPlanning: return "planning";
    case State::kControlling: return "controlling";
    case State::kRecovering: return "recovering";
    case State::kSucceeded: return "succeeded";
    case State::kAborted: return "aborted";
    case State::kStopped: return "stopped";
  }
  return "unknown";
}

bool is_active(State s) {
  return s == State::kPlanning || s == State::kControlling || s == State::kRecovering;
}

const char* to_string(Recovery r) {
  switch (r) {
    case Recovery::kClearLocalCostmap: return "clear_local_costmap";
    case Recovery::kRotate: return "rotate";
    case Recovery::kBackUp: return "back_up";
    case Recovery::kReplan: return "replan";
  }
  return "unknown";
}

Recovery parse_recovery(const std::string& name) {
  for (Recovery r : {Recovery::kClearLocalCostmap, Recovery::kRotate, Recovery::kBackUp,
                     Recovery::kReplan}) {
    if (name == to_string(r)) return r;
  }
  throw std::invalid_argument("unknown recovery '" + name +
                              "' (choose clear_local_costmap, rotate, back_up or replan)");
}

std::string NavigatorConfig::validate() const {
  const std::pair<const char*, double> positive[] = {
      {"xy_goal_tolerance", xy_goal_tolerance}, {"yaw_goal_tolerance", yaw_goal_tolerance},
      {"progress_radius", progress_radius},     {"progress_time", progress_time},
      {"controller_patience", controller_patience}, {"plan_timeout", plan_timeout},
      {"input_fault_timeout", input_fault_timeout},
      {"controller_report_timeout", controller_report_timeout},
      {"rotate_angle", rotate_angle},           {"rotate_speed", rotate_speed},
      {"back_up_distance", back_up_distance},   {"back_up_speed", back_up_speed},
      {"recovery_timeout", recovery_timeout}};
  for (const auto& [name, v] : positive) {
    if (!std::isfinite(v) || v <= 0.0) {
      return std::string("'") + name + "' must be a positive number, not " + num(v);
    }
  }
  if (!std::isfinite(collision_lookahead) || collision_lookahead < 0.0) {
    return "'collision_lookahead' must be zero or more, not " + num(collision_lookahead);
  }
  if (!std::isfinite(recovery_clearance) || recovery_clearance < 0.0) {
    return "'recovery_clearance' must be zero or more, not " + num(recovery_clearance);
  }
  return {};
}

bool ProgressChecker::check(const Pose2D& pose, double now) {
  if (!baseline_ || std::hypot(pose.x - baseline_->x, pose.y - baseline_->y) > radius_) {
    baseline_ = pose;
    baseline_time_ = now;
    return true;
  }
  return now - baseline_time_ <= time_;
}

Navigator::Navigator(NavigatorConfig config)
    : config_(std::move(config)), progress_(config_.progress_radius, config_.progress_time) {
  if (const std::string bad = config_.validate(); !bad.empty()) throw std::invalid_argument(bad);
}

void Navigator::set_state(State s, const std::string& why) {
  if (s != state_ || why != reason_) changed_ = true;
  if (state_ == State::kRecovering && s != State::kRecovering &&
      (recovery_ == Recovery::kRotate || recovery_ == Recovery::kBackUp)) {
    halt_ = true;  // a recovery motion was driving: the next step sends a zero command
  }
  state_ = s;
  reason_ = why;
}

void Navigator::enter_planning(const std::string& why, double now) {
  set_state(State::kPlanning, why);
  planning_since_ = now;
  request_plan_ = true;
  progress_.reset();
  blocked_since_.reset();
  controller_ = {};
  input_fault_since_.reset();
}

void Navigator::start(const Goal& goal, double now) {
  goal_ = goal;
  goal_time_ = now;
  recoveries_used_ = 0;
  next_recovery_ = 0;
  enter_planning("planning a path to the new goal", now);
  changed_ = true;  // a new goal is news even when the state stays kPlanning
}

void Navigator::cancel(const std::string& why, double) {
  if (is_active(state_)) set_state(State::kStopped, why);
}

void Navigator::abort(const std::string& why, double) {
  if (is_active(state_)) set_state(State::kAborted, why);
}

void Navigator::on_plan(double) {
  if (state_ != State::kPlanning) return;
  set_state(State::kControlling, "following the plan");
  progress_.reset();
  blocked_since_.reset();
  controller_ = {};
  input_fault_since_.reset();
}

void Navigator::on_plan_failed(const std::string& why, double now) {
  abort("the planner gave up: " + why, now);
}

void Navigator::on_controller_cycle(bool blocked, double now) {
  on_controller_cycle(blocked ? ControllerReport{ControllerStop::kBlocked, "no admissible velocity"}
                              : ControllerReport{},
                      now);
}

void Navigator::on_controller_cycle(const ControllerReport& report, double now) {
  if (state_ != State::kControlling) {
    blocked_since_.reset();
    return;
  }
  controller_ = report;
  controller_time_ = now;
  if (report.stop != ControllerStop::kBlocked) {
    blocked_since_.reset();
  } else if (!blocked_since_) {
    blocked_since_ = now;
  }
  if (report.stop != ControllerStop::kInput) {
    input_fault_since_.reset();
  } else if (!input_fault_since_) {
    input_fault_since_ = now;
  }
}

std::optional<Recovery> Navigator::recovery() const {
  if (state_ != State::kRecovering) return std::nullopt;
  return recovery_;
}

bool Navigator::goal_reached(const Pose2D& pose, double& distance) const {
  distance = std::hypot(goal_->x - pose.x, goal_->y - pose.y);
  if (distance > config_.xy_goal_tolerance) return false;
  return !goal_->yaw || std::abs(angle_diff(pose.yaw, *goal_->yaw)) <= config_.yaw_goal_tolerance;
}

void Navigator::stuck(const std::string& why, double now) {
  const size_t n = config_.recoveries.size();
  if (next_recovery_ >= n) {
    abort(why + "; gave up after " + std::to_string(recoveries_used_) + " recoveries", now);
    return;
  }
  recovery_ = config_.recoveries[next_recovery_++];
  ++recoveries_used_;
  recovery_since_ = now;
  recovery_start_.reset();
  recovery_last_.reset();
  turned_ = 0.0;
  set_state(State::kRecovering, "recovery " + std::to_string(next_recovery_) + "/" +
                                    std::to_string(n) + " (" + to_string(recovery_) + "): " + why);
}

void Navigator::finish_recovery(const std::string& how, double now, StepOutput& out) {
  out.cmd = Command{};
  enter_planning(std::string("replanning after ") + to_string(recovery_) + ": " + how, now);
  halt_ = false;  // the zero command goes out in this step
}

Pose2D Navigator::ahead(const Pose2D& pose, double sign) const {
  Pose2D next = pose;
  const double t = config_.collision_lookahead;
  if (recovery_ == Recovery::kRotate) {
    next.yaw += sign * config_.rotate_speed * t;
  } else {
    next.x -= config_.back_up_speed * t * std::cos(pose.yaw);
    next.y -= config_.back_up_speed * t * std::sin(pose.yaw);
  }
  return next;
}

bool Navigator::may_move(const ClearanceCheck& clearance, const Pose2D& pose,
                         const Pose2D& next) const {
  if (!clearance) return true;
  const double c_next = clearance(next);
  return c_next >= config_.recovery_clearance || c_next > clearance(pose) + 1e-3;
}

void Navigator::step_recovery(double now, const std::optional<Pose2D>& pose,
                              const ClearanceCheck& clearance, StepOutput& out) {
  if (recovery_ == Recovery::kClearLocalCostmap) {
    out.clear_local_costmap = true;
    enter_planning("replanning after clearing the local costmap", now);
    return;
  }
  if (recovery_ == Recovery::kReplan) {
    enter_planning("replanning (recovery)", now);
    return;
  }
  if (now - recovery_since_ >= config_.recovery_timeout) {
    finish_recovery("timed out after " + num(config_.recovery_timeout) + " s", now, out);
    return;
  }
  if (!pose) {
    out.cmd = Command{};  // no pose, no motion
    return;
  }
  const bool rotate = recovery_ == Recovery::kRotate;
  if (!recovery_start_) {
    recovery_start_ = recovery_last_ = pose;
    // Turn towards the goal, the side the controller most likely wants, unless only the
    // other side is free.
    const double bearing = std::atan2(goal_->y - pose->y, goal_->x - pose->x);
    turn_direction_ = angle_diff(bearing, pose->yaw) >= 0.0 ? 1.0 : -1.0;
    if (rotate && !may_move(clearance, *pose, ahead(*pose, turn_direction_)) &&
        may_move(clearance, *pose, ahead(*pose, -turn_direction_))) {
      turn_direction_ = -turn_direction_;
    }
  }
  Command cmd;
  if (rotate) {
    turned_ += std::abs(angle_diff(pose->yaw, recovery_last_->yaw));
    recovery_last_ = pose;
    if (turned_ >= config_.rotate_angle) {
      finish_recovery("turned " + num(turned_) + " rad", now, out);
      return;
    }
    cmd.w = turn_direction_ * config_.rotate_speed;
  } else {
    const double travelled = std::hypot(pose->x - recovery_start_->x, pose->y - recovery_start_->y);
    if (travelled >= config_.back_up_distance) {
      finish_recovery("backed up " + num(travelled) + " m", now, out);
      return;
    }
    cmd.v = -config_.back_up_speed;
  }
  if (!may_move(clearance, *pose, ahead(*pose, turn_direction_))) {
    finish_recovery(rotate ? "stopped: an obstacle in the turn" : "stopped: an obstacle behind",
                    now, out);
    return;
  }
  out.cmd = cmd;
}

StepOutput Navigator::step(double now, const std::optional<Pose2D>& pose,
                           const ClearanceCheck& clearance) {
  StepOutput out;
  switch (state_) {
    case State::kPlanning:
      if (now - planning_since_ >= config_.plan_timeout) {
        abort("no plan from the planner within " + num(config_.plan_timeout) + " s", now);
      }
      break;
    case State::kControlling: {
      double distance = 0.0;
      if (pose && goal_reached(*pose, distance)) {
        set_state(State::kSucceeded, "goal reached (" + num(distance) + " m from it)");
        break;
      }
      // A controller that has gone silent says nothing about why the robot stands.
      if (now - controller_time_ > config_.controller_report_timeout) {
        controller_ = {};
        blocked_since_.reset();
        input_fault_since_.reset();
      }
      if (controller_.stop == ControllerStop::kInput) {
        // A sensor fault: the robot stands because it must, not because it is stuck. The
        // progress check starts afresh when the data returns; a fault that lasts is fatal.
        progress_.reset();
        if (input_fault_since_ && now - *input_fault_since_ >= config_.input_fault_timeout) {
          abort("a sensor fault stopped the controller for " + num(config_.input_fault_timeout) +
                    " s: " + controller_.reason,
                now);
          break;
        }
        set_state(State::kControlling, "controller stopped: " + controller_.reason);
        break;
      }
      set_state(State::kControlling, controller_.stop == ControllerStop::kNone
                                         ? std::string("following the plan")
                                         : "controller: " + controller_.reason);
      if (pose && !progress_.check(*pose, now)) {
        stuck("no progress: the robot moved less than " + num(config_.progress_radius) + " m in " +
                  num(config_.progress_time) + " s",
              now);
        break;
      }
      if (blocked_since_ && now - *blocked_since_ >= config_.controller_patience) {
        stuck("the controller found no admissible velocity for " +
                  num(config_.controller_patience) + " s",
              now);
      }
      break;
    }
    case State::kRecovering:
      step_recovery(now, pose, clearance, out);
      break;
    default:
      break;
  }
  if (std::exchange(halt_, false) && !out.cmd) out.cmd = Command{};
  out.request_plan = std::exchange(request_plan_, false);
  out.changed = std::exchange(changed_, false);
  return out;
}

}  // namespace veer::nav
