// One simulated run: the world, the robot, its odometry and laser, the moving obstacles, and
// the run's outcome (world-format.md, "Outcome of a run"). Plain C++, no DDS: the Simulator
// component publishes what step() says is due, and the lockstep runner drives step() itself.
//
// Time is counted in whole nanoseconds of sim time, so that a run is the same on every
// machine: step k ends at k * step_ns. Randomness comes from the seed alone, one stream for
// the laser and one for the odometry, so that a change to one does not move the other.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "veer_sim/laser.hpp"
#include "veer_sim/obstacle_index.hpp"
#include "veer_sim/odometry.hpp"
#include "veer_sim/robot.hpp"
#include "veer_sim/world.hpp"

namespace veer::sim {

enum class Outcome { Running, Succeeded, Collided, TimedOut, Aborted };

/// "running", "succeeded", "collided", "timed_out", "aborted": the names of result.json.
const char* to_string(Outcome outcome);

struct SimulationConfig {
  RobotConfig robot{RobotConfig::paper()};
  LaserConfig laser{LaserConfig::sick_nav245()};
  OdometryNoise odometry{};
  double physics_rate_hz{100.0};   // Physics steps per second of sim time.
  double odometry_rate_hz{50.0};   // /odom and odom->base_link.
  uint64_t seed{0};
  double index_cell_size{0.5};     // Cell of the obstacle grid (metres).

  /// Throws std::invalid_argument naming the first bad field (the robot's and the laser's
  /// own checks included); the rates of the laser and the odometry may not exceed the
  /// physics rate.
  void validate() const;
};

/// What became due at the end of a step.
struct StepEvents {
  bool odometry{false};
  bool scan{false};
};

/// The BARN benchmark's score of one run (world-format.md): success * OT / clip(T, 2 OT, 8 OT)
/// with OT = reference_path_length / 2.0 m/s; nullopt for a world without a reference length.
std::optional<double> barn_score(const World& world, Outcome outcome, double time_s);

class Simulation {
 public:
  /// Throws std::invalid_argument on a bad config.
  Simulation(World world, SimulationConfig config);

  /// Sim time of the current state.
  int64_t time_ns() const { return t_ns_; }
  double time() const { return static_cast<double>(t_ns_) * 1e-9; }
  int64_t step_ns() const { return step_ns_; }

  /// A velocity command at the current time, clipped to the robot's limits. A non-finite
  /// value is ignored and returns false. Ignored once the run is over (but after go_on(),
  /// unless the robot collided).
  bool set_command(double v, double w);

  /// What is due now without stepping: call once before the first step for the data of
  /// time zero. Each item is reported once.
  StepEvents poll_due();

  /// Advances one physics step: the moving obstacles move, the robot follows its command
  /// within its limits, odometry integrates, then collision, goal and time limit are
  /// checked, in that order. Returns what is due at the new time. Once the outcome is
  /// decided the world stands still and step() does nothing.
  StepEvents step();

  /// The two halves of step() for a fleet (several Simulations in one world): advance()
  /// moves the obstacles, the robot and the odometry; then set_other_robots() with every
  /// robot's new footprint checks the outcome, and poll_due() says what is due.
  void advance();

  /// After the outcome (a live run's way on): time goes on to `t_ns` (never back) and the
  /// world with it: the moving obstacles move, and the robot follows its commands within its
  /// limits (set_command takes them again) with odometry integrating, so that a live stack
  /// can end its own goal (turn to its heading, stop); after a collision the robot stands,
  /// at rest. The outcome, its time and the run's figures (path length, clearances, speeds)
  /// stay as they were; nothing is checked. Returns what is due at the new time. Does nothing
  /// while the run is running.
  StepEvents go_on(int64_t t_ns);

  /// The other robots of a fleet world, as moving shapes: the laser sees them, the footprint
  /// collides with them ("the footprint touched robot NAME"). Replaces the previous ones and
  /// checks clearance and the outcome at once. `names` names each footprint.
  void set_other_robots(std::vector<Polygon> footprints, std::vector<std::string> names);

  /// A new goal (a soak's next one): the outcome is running again, with `time_limit_s` of sim
  /// time from now to reach it. False (and the reason in *why) after a collision (the robot
  /// is wrecked), for a goal that is not finite or a limit that is not positive.
  bool set_goal(const Goal& goal, double time_limit_s, std::string* why = nullptr);
  /// A soak's way on after a collision: the robot is picked up and set down at `pose`, at
  /// rest, as teleport() does, and the run is running again. False (and why) unless the run
  /// ended in a collision, or when teleport() refuses the pose.
  bool recover(const Pose2D& pose, std::string* why = nullptr);
  /// Goals set with set_goal so far.
  int goals_set() const { return goals_set_; }

  /// A laser scan at the current time (draws noise from the laser's stream).
  Scan scan();

  /// Kidnaps the robot: puts its true pose at `pose` (map frame), at rest, as if picked up
  /// and set down. Odometry does not see the jump and keeps integrating from where it was,
  /// as a real robot's wheels do; the jump is not counted in the path length. Refused (false,
  /// and the reason in *why when given) for a non-finite pose, a centre outside the world's
  /// bounds, a footprint that touches an obstacle, a wall or a moving obstacle now, or a run
  /// that is over. The outcome is checked at once (a teleport onto the goal succeeds).
  bool teleport(const Pose2D& pose, std::string* why = nullptr);
  /// Teleports so far, and the sim time of the last one (nullopt before the first).
  int teleports() const { return teleports_; }
  std::optional<double> last_teleport_time() const { return last_teleport_t_; }

  /// Ends the run as aborted (the navigation stack gave up), unless it already ended.
  void abort(const std::string& reason);

  bool finished() const { return outcome_ != Outcome::Running; }
  Outcome outcome() const { return outcome_; }
  /// Why the run ended, in words ("footprint touched obstacle 3 (line 12)").
  const std::string& outcome_reason() const { return outcome_reason_; }
  /// Sim time at which the outcome was decided.
  double outcome_time() const { return outcome_time_; }

  const World& world() const { return world_; }
  const SimulationConfig& config() const { return config_; }
  const DiffDriveRobot& robot() const { return robot_; }
  const OdometryModel& odometry() const { return odometry_; }
  const LaserModel& laser() const { return laser_; }
  const ObstacleIndex& index() const { return index_; }
  const Pose2D& ground_truth() const { return robot_.pose(); }

  /// The footprint's distance to the nearest obstacle or wall now, and its minimum so far.
  double clearance() const { return clearance_; }
  double min_clearance() const { return min_clearance_; }
  /// The ground-truth path length so far.
  double path_length() const { return path_length_; }
  /// The mean of |v| over the run so far (the time integral over the time stepped while
  /// running, which go_on() does not add to), and the largest |v| so far (ground truth, m/s).
  double mean_speed() const {
    return run_ns_ > 0 ? abs_v_integral_ / (static_cast<double>(run_ns_) * 1e-9) : 0.0;
  }
  double max_speed() const { return max_speed_; }
  /// Distance from the robot's centre to the goal.
  double distance_to_goal() const;
  /// The collisions so far (a collision ends the run, so 0 or 1).
  int collisions() const { return collisions_; }
  /// What the robot touched when the run ended in a collision.
  const std::optional<ObstacleIndex::Contact>& collision_contact() const { return collision_contact_; }

 private:
  void check_outcome();
  // The moving shapes of now: the world's moving obstacles, then the other robots.
  void place_moving_shapes();
  // The moving shapes, clearance and outcome of now.
  void refresh();
  std::string describe_contact(const ObstacleIndex::Contact& c) const;
  void finish(Outcome outcome, const std::string& reason);
  bool due(int64_t& next_ns, int64_t& count, double rate_hz);

  World world_;
  SimulationConfig config_;
  ObstacleIndex index_;
  DiffDriveRobot robot_;
  OdometryModel odometry_;
  LaserModel laser_;
  std::mt19937_64 laser_rng_;
  std::mt19937_64 odometry_rng_;
  int64_t t_ns_{0};
  int64_t step_ns_{0};
  int64_t steps_{0};
  int64_t run_ns_{0};  // time stepped by advance()
  bool going_on_{false};  // go_on() has run
  int64_t next_odom_ns_{0}, odom_count_{0};
  int64_t next_scan_ns_{0}, scan_count_{0};
  Outcome outcome_{Outcome::Running};
  std::string outcome_reason_;
  double outcome_time_{0.0};
  double clearance_{0.0};
  double min_clearance_{0.0};
  double path_length_{0.0};
  double abs_v_integral_{0.0};
  double max_speed_{0.0};
  int collisions_{0};
  std::optional<ObstacleIndex::Contact> collision_contact_;
  int teleports_{0};
  std::optional<double> last_teleport_t_;
  double deadline_s_{0.0};  // The time limit of the current goal (sim time).
  int goals_set_{0};
  std::vector<Polygon> others_;
  std::vector<std::string> other_names_;
};

}  // namespace veer::sim
