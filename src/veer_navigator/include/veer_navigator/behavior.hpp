// Nav2's behaviours (nav2_behaviors' Spin, BackUp, Wait) as pure C++ motions: each step takes
// the time, the robot's pose (none: unknown now) and a collision check, and returns the
// command, the progress and, once it ends, how (Nav2 Jazzy's error codes are picked by the
// component from `End`).
//   spin:    turns by target_yaw (signed, rad) in place, at sqrt(2 * rotational_acc_lim *
//            remaining) clamped to [min_rotational_vel, max_rotational_vel], as Nav2's Spin;
//            progress: the angle turned so far (signed, rad).
//   back_up: drives backwards |distance| at |speed| (clipped to max_back_up_speed); progress:
//            the distance driven (m).
//   wait:    stands still (no command) for the duration; progress: the time left (s).
// Before each motion command the poses of the next simulate_ahead_time (at the command, up
// to the rest of the motion) are checked: a collision there ends the motion with
// kCollisionAhead before it moves, as Nav2's behaviours do. A motion longer than its time
// allowance ends with kTimeout; a pose unknown for longer than pose_patience with kNoPose.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "veer_navigator/navigator.hpp"

namespace veer::nav {

struct BehaviorLimits {
  double max_rotational_vel{1.0};   ///< rad/s
  double min_rotational_vel{0.4};   ///< rad/s
  double rotational_acc_lim{3.2};   ///< rad/s^2
  double max_back_up_speed{0.25};   ///< m/s, a back-up's speed is clipped to this
  double simulate_ahead_time{2.0};  ///< s of the motion checked ahead
  double check_step{0.1};           ///< s between the poses checked ahead
  double pose_patience{1.0};        ///< s a pose may stay unknown before the motion ends

  /// Empty when usable, else the first bad field and why.
  std::string validate() const;
};

/// True when the robot's footprint at that pose touches an obstacle.
using CollisionCheck = std::function<bool(const Pose2D&)>;

class Behavior {
 public:
  enum class Kind { kSpin, kBackUp, kWait };
  enum class End { kRunning, kSucceeded, kTimeout, kCollisionAhead, kNoPose };

  struct Step {
    Command cmd;  ///< zero once ended (and always for wait)
    End end{End::kRunning};
    std::string why;  ///< how it ended
  };

  /// `time_allowance` and `duration` in s; throws std::invalid_argument for a value that is
  /// not finite, a negative time, a zero speed or distance of the wrong sign (the message
  /// names the field).
  static Behavior spin(double target_yaw, double time_allowance, double now,
                       const BehaviorLimits& limits);
  static Behavior back_up(double distance, double speed, double time_allowance, double now,
                          const BehaviorLimits& limits);
  static Behavior wait(double duration, double now);

  Step step(double now, const std::optional<Pose2D>& pose, const CollisionCheck& collides);

  Kind kind() const { return kind_; }
  /// Spin: the angle turned (rad, signed); back-up: the distance driven (m); wait: time left (s).
  double progress(double now) const;
  double elapsed(double now) const { return now - start_; }
  /// The back-up's speed after clipping (m/s, positive).
  double speed() const { return speed_; }

 private:
  Behavior(Kind kind, double now, double allowance, const BehaviorLimits& limits);
  bool clear_ahead(const Pose2D& pose, const Command& cmd, double rest,
                   const CollisionCheck& collides) const;

  Kind kind_;
  BehaviorLimits limits_;
  double start_, allowance_;
  double target_{0.0}, speed_{0.0};
  std::optional<Pose2D> origin_, last_;
  double turned_{0.0}, driven_{0.0};
  std::optional<double> pose_lost_since_;
};

}  // namespace veer::nav
