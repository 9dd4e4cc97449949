// The navigator's state machine, without DDS: from an accepted goal to a plan, to the local
// controller following it, to the goal check; with a progress checker and the recoveries run
// in order when the robot gets stuck (clear the local costmap, rotate in place, back up,
// replan), then an abort that says why.
//
// The component feeds it events (a goal, a plan, a planner failure, the controller's cycle
// reports) and calls step() at its rate with the robot's pose; step() says what to do: ask
// the planner, clear the local costmap, drive a recovery motion, publish the status. Time is
// whatever clock the caller uses, in seconds; nothing here reads a clock.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "veer_core/pose2d.hpp"
#include "veer_navigator/controller_report.hpp"

namespace veer::nav {

using Pose2D = veer::core::Pose2D;

/// The navigator's states, as veer_msgs/NavigationStatus numbers them.
enum class State { kIdle = 0, kPlanning, kControlling, kRecovering, kSucceeded, kAborted, kStopped };
const char* to_string(State s);
/// True while a goal is pursued (planning, controlling, recovering).
bool is_active(State s);

/// The recoveries, in the order a configuration lists them.
enum class Recovery { kClearLocalCostmap, kRotate, kBackUp, kReplan };
const char* to_string(Recovery r);
/// "clear_local_costmap", "rotate", "back_up" or "replan"; anything else throws
/// std::invalid_argument naming the value and the choices.
Recovery parse_recovery(const std::string& name);

/// A goal in the global frame; no yaw means any heading will do.
struct Goal {
  double x{0.0};
  double y{0.0};
  std::optional<double> yaw;
};

struct NavigatorConfig {
  double xy_goal_tolerance{0.25};   ///< m, the goal check's distance
  double yaw_goal_tolerance{0.25};  ///< rad, the goal check's heading (goals with a yaw)
  double progress_radius{0.5};      ///< m the robot must move ...
  double progress_time{10.0};       ///< ... within this many seconds (Nav2's progress checker)
  double controller_patience{3.0};  ///< s with no admissible velocity before a recovery
  double plan_timeout{15.0};        ///< s to wait for the planner's first plan of a request
  /// s the controller may stand stopped on its inputs (a sensor fault: no odometry, a stale
  /// pose, ...) before the goal is aborted; the progress check waits meanwhile.
  double input_fault_timeout{30.0};
  /// s after which the controller's last report no longer counts (a controller that went
  /// silent says nothing about why it stands).
  double controller_report_timeout{2.0};
  std::vector<Recovery> recoveries{Recovery::kClearLocalCostmap, Recovery::kRotate,
                                   Recovery::kBackUp, Recovery::kReplan};
  double rotate_angle{1.57};      ///< rad turned in place by the rotate recovery
  double rotate_speed{0.5};       ///< rad/s of that turn
  double back_up_distance{0.3};   ///< m driven backwards by the back-up recovery
  double back_up_speed{0.1};      ///< m/s of that drive (a positive number)
  double recovery_timeout{10.0};  ///< s a motion recovery may take at most
  double collision_lookahead{0.5};  ///< s ahead a recovery motion checks for obstacles
  /// m: a recovery motion goes on while the pose collision_lookahead ahead keeps this
  /// clearance, or at least gains clearance (a robot squeezed against an obstacle may move
  /// away from it, never into it).
  double recovery_clearance{0.05};

  /// Empty when the configuration is usable, else the first bad field and why.
  std::string validate() const;
};

/// A velocity command of a recovery motion (base_link, m/s and rad/s).
struct Command {
  double v{0.0};
  double w{0.0};
};

/// What step() asks the component to do this tick.
struct StepOutput {
  /// While a recovery motion drives: its command; a zero command when it ends.
  std::optional<Command> cmd;
  /// Ask the planner for a fresh plan (the navigator has just entered kPlanning).
  bool request_plan{false};
  /// Clear the local costmap's obstacles.
  bool clear_local_costmap{false};
  /// The state or the reason changed since the last step: publish the status now.
  bool changed{false};
};

/// Clearance (m) of the robot's footprint at that pose (global frame) from the nearest
/// obstacle: negative when it overlaps one.
using ClearanceCheck = std::function<double(const Pose2D&)>;

/// Nav2's simple progress checker: the robot must leave a circle of `radius` around the pose
/// where it last made progress within `time` seconds.
class ProgressChecker {
 public:
  ProgressChecker(double radius, double time) : radius_(radius), time_(time) {}
  /// Forgets the last progress: the next check() starts a new circle.
  void reset() { baseline_.reset(); }
  /// False when the robot has stayed in the circle longer than `time`.
  bool check(const Pose2D& pose, double now);
  /// Seconds since the last progress (0 before the first check).
  double stalled_for(double now) const { return baseline_ ? now - baseline_time_ : 0.0; }

 private:
  double radius_, time_;
  std::optional<Pose2D> baseline_;
  double baseline_time_{0.0};
};

class Navigator {
 public:
  /// Throws std::invalid_argument when config.validate() finds a bad field.
  explicit Navigator(NavigatorConfig config);

  /// Starts on an accepted goal, preempting the current one: kPlanning, no recoveries used.
  void start(const Goal& goal, double now);
  /// Stops pursuing the goal (kStopped, with the reason).
  void cancel(const std::string& why, double now);
  /// Gives up on the goal (kAborted, with the reason).
  void abort(const std::string& why, double now);

  /// The planner published a plan for the current goal.
  void on_plan(double now);
  /// The planner gave up on the current goal.
  void on_plan_failed(const std::string& why, double now);
  /// One control cycle of the local controller (classify_controller_cycle() of its
  /// diagnostics). While CONTROLLING, a stop the controller reports shows in the reason
  /// ("controller stopped: no odometry for 0.5 s" on an input, "controller: no admissible
  /// velocity: ..." when blocked). A stop on an input pauses the progress check (a sensor
  /// fault is not a stuck robot: recoveries would not help) and aborts the goal after
  /// input_fault_timeout; a blocked controller counts towards controller_patience.
  void on_controller_cycle(const ControllerReport& report, double now);
  /// The same for a cycle that is blocked (no admissible velocity) or not.
  void on_controller_cycle(bool blocked, double now);

  /// Advances the state machine. `pose` is the robot in the global frame (none: unknown now);
  /// `clearance` measures the poses a recovery motion is about to reach (none: no checks).
  StepOutput step(double now, const std::optional<Pose2D>& pose, const ClearanceCheck& clearance);

  State state() const { return state_; }
  const std::string& reason() const { return reason_; }
  const std::optional<Goal>& goal() const { return goal_; }
  /// Recoveries started for the current goal.
  int recoveries() const { return recoveries_used_; }
  /// The recovery running now (kRecovering only).
  std::optional<Recovery> recovery() const;
  /// Seconds since the current goal was accepted (0 without one).
  double elapsed(double now) const { return goal_ ? now - goal_time_ : 0.0; }
  const NavigatorConfig& config() const { return config_; }

 private:
  void set_state(State s, const std::string& why);
  void enter_planning(const std::string& why, double now);
  void stuck(const std::string& why, double now);
  void finish_recovery(const std::string& how, double now, StepOutput& out);
  void step_recovery(double now, const std::optional<Pose2D>& pose,
                     const ClearanceCheck& clearance, StepOutput& out);
  // The pose a recovery motion reaches collision_lookahead from `pose` in direction `sign`.
  Pose2D ahead(const Pose2D& pose, double sign) const;
  // True when the motion from `pose` to `next` is allowed (see recovery_clearance).
  bool may_move(const ClearanceCheck& clearance, const Pose2D& pose, const Pose2D& next) const;
  bool goal_reached(const Pose2D& pose, double& distance) const;

  NavigatorConfig config_;
  State state_{State::kIdle};
  std::string reason_;
  bool changed_{false};
  bool halt_{false};  // a recovery motion ended outside step(): send a zero command
  bool request_plan_{false};
  std::optional<Goal> goal_;
  double goal_time_{0.0};
  double planning_since_{0.0};
  ProgressChecker progress_;
  std::optional<double> blocked_since_;
  // The controller's latest report and when it came; since when it has stopped on an input.
  ControllerReport controller_;
  double controller_time_{0.0};
  std::optional<double> input_fault_since_;
  int recoveries_used_{0};
  size_t next_recovery_{0};
  // The running recovery.
  Recovery recovery_{Recovery::kClearLocalCostmap};
  double recovery_since_{0.0};
  std::optional<Pose2D> recovery_start_, recovery_last_;
  double turned_{0.0};
  double turn_direction_{1.0};
};

/// Yaw error a - b wrapped to [-pi, pi].
double angle_diff(double a, double b);

}  // namespace veer::nav
