// The safety layer after the local planner, as Nav2's collision monitor's approach model: it
// never plans, it only slows or stops a command. Each cycle it follows the command's arc
// (v, w held) for `horizon` seconds and finds the first time the footprint (grown by
// `padding`) would touch a return of the raw scan (standing still) or a tracked mover (at
// constant velocity). A contact sooner than `time_before_collision` slows the command, v and w
// by one factor (the curve kept), so that at the slower speed the contact is that far ahead;
// a factor below `stop_below` stops the robot.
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
  bool enabled{true};
  double time_before_collision{0.5};  ///< s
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
  double time_to_contact{std::numeric_limits<double>::infinity()};  ///< at the command's speed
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
