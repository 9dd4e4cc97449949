// The safety layer after the local planner, as Nav2's collision monitor: it never plans, it
// only stops or slows a command. Each cycle it follows the command's braking path (v and w
// braked together at dec_v, or acc_w turning on the spot, the curve kept) and, when the
// footprint (grown by `padding`) would touch a return of the raw scan (standing still) or a
// tracked mover (at constant velocity) before the robot stands, it stops the robot: the
// command cannot be braked in time, whatever the planner meant to do next. With
// `time_before_collision` > 0 it also follows the command held (v, w constant) for `horizon`
// seconds, as the approach model of Nav2's collision monitor does, and slows a command whose
// contact comes sooner than that, v and w by one factor, so that at the slower speed the
// contact is that far ahead (a factor below `stop_below` stops). Off by default: a local
// planner drives arcs that would touch something if held, and turns off them later.
//
// It reads the scan the planner's costmap is built from, but not the costmap, the plan or
// the planner's prediction: what the planner missed, it may still catch. Its verdict goes
// out on dwa/diagnostics (safety_action), so a run's report says how often it acted.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "veer_core/footprint.hpp"
#include "veer_dwa/prediction.hpp"

namespace veer::dwa {

struct SafetyConfig {
  /// Off by default: on BARN's clutter, stopping the commands that cannot be braked before a
  /// scan return cost 4 of 20 soak goals on barn_000 (the robot stopped in a gap, then found
  /// nothing admissible); with it off all 20 succeed (docs/results.md).
  bool enabled{false};
  double dec_v{0.3};                  ///< m/s^2, the robot's braking (the braking path)
  double dec_w{1.0};                  ///< rad/s^2, turning on the spot
  double time_before_collision{0.0};  ///< s, the held command's contact (0: not checked)
  double horizon{2.0};                ///< s, how far the command's arc is followed
  double dt{0.02};                    ///< s, its step
  double padding{0.0};                ///< m, added to the footprint
  double stop_below{0.2};             ///< a factor below this stops the robot
  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

enum class SafetyAction : uint8_t { kNone = 0, kSlowed = 1, kStopped = 2 };

struct SafetyVerdict {
  SafetyAction action{SafetyAction::kNone};
  double scale{1.0};  ///< what the command was multiplied by
  double time_to_contact{std::numeric_limits<double>::infinity()};  ///< braking, or held
  double v{0.0}, w{0.0};  ///< the command let through
};

class CollisionMonitor {
 public:
  /// Throws std::invalid_argument on a bad config.
  CollisionMonitor(SafetyConfig config, const core::Footprint& footprint);

  const SafetyConfig& config() const { return config_; }

  /// The first time the footprint, from `pose` on the arc (v, w), touches one of `points`
  /// (standing) or a mover (its constant velocity from now); +inf within the horizon. All in
  /// one frame (the costmap's).
  double time_to_contact(double x, double y, double yaw, double v, double w,
                         const std::vector<Eigen::Vector2d>& points,
                         const std::vector<MovingObstacle>& moving) const;

  /// The first time the footprint touches one of `points` or a mover while the robot brakes
  /// from (v, w) to a stop; +inf when it stands first.
  double braking_contact(double x, double y, double yaw, double v, double w,
                         const std::vector<Eigen::Vector2d>& points,
                         const std::vector<MovingObstacle>& moving) const;

  /// The verdict on the command (v, w) of a robot at (x, y, yaw).
  SafetyVerdict check(double x, double y, double yaw, double v, double w,
                      const std::vector<Eigen::Vector2d>& points,
                      const std::vector<MovingObstacle>& moving) const;

 private:
  bool inside(const Eigen::Vector2d& p) const;     // in base_link
  double distance_out(const Eigen::Vector2d& p) const;  // to the footprint, 0 inside
  SafetyConfig config_;
  std::vector<Eigen::Vector2d> polygon_;  // padded; empty for a disc
  double radius_{0.0};                    // the disc's, or the polygon's circumscribed
};

}  // namespace veer::dwa
