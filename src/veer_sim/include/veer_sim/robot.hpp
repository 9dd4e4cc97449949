// A differential-drive base: velocity commands, acceleration limits, a command timeout
// and exact integration of the pose along circular arcs.
#pragma once

#include "veer_sim/robot_config.hpp"
#include "veer_sim/world.hpp"

namespace veer::sim {

/// The pose reached by driving from `pose` at constant v (m/s) and w (rad/s) for dt
/// seconds: exactly along the circular arc, or along a straight line when |w| is tiny.
Pose2D integrate_arc(const Pose2D& pose, double v, double w, double dt);

/// A two-wheeled base that follows velocity commands within its limits.
class DiffDriveRobot {
 public:
  /// Throws std::invalid_argument when the config does not validate.
  explicit DiffDriveRobot(RobotConfig config, Pose2D start = {});

  /// Puts the robot at `pose` moving at v, w, as if commanded so at time t.
  void reset(const Pose2D& pose, double v, double w, double t);

  /// Sets the target velocities at time t, clipped to the limits as a motor controller
  /// would. A non-finite value leaves the previous command in place and returns false.
  bool set_command(double v, double w, double t);

  /// Advances by dt seconds; t is the time at the start of the step. The velocities move
  /// towards the target by at most the acceleration limits times dt (the deceleration limit
  /// while |v| falls); once t - last_command_time > cmd_timeout_s the target is zero. The
  /// pose then follows the arc of the new velocities for the whole step.
  void step(double dt, double t);

  const Pose2D& pose() const { return pose_; }
  double v() const { return v_; }
  double w() const { return w_; }
  double command_v() const { return cmd_v_; }
  double command_w() const { return cmd_w_; }
  double last_command_time() const { return last_cmd_t_; }
  const RobotConfig& config() const { return config_; }

  /// The footprint at the current pose.
  Polygon footprint() const { return config_.footprint_at(pose_); }

 private:
  RobotConfig config_;
  Pose2D pose_;
  double v_{0.0};
  double w_{0.0};
  double cmd_v_{0.0};
  double cmd_w_{0.0};
  double last_cmd_t_{0.0};
};

}  // namespace veer::sim
