// veer_sim::Simulator: the 2D world simulator as a component. It owns one Simulation (the
// library, no DDS) and publishes what each physics step makes due.
//
// Topics (names relative, so they follow the namespace and remappings):
//   subscribes cmd_vel            geometry_msgs/Twist (TwistStamped with cmd_vel_stamped), default QoS
//              navigation/status  veer_msgs/NavigationStatus: ABORTED ends the run as aborted
//              sim/teleport       geometry_msgs/PoseStamped in the map frame: kidnaps the robot
//                                 there (odometry does not see it); refused with a warning
//                                 into an obstacle, outside the world or in another frame
//   publishes  clock              rosgraph_msgs/Clock, best effort keep last 1, every step
//              odom               nav_msgs/Odometry (odom -> base_link), default QoS
//              tf                 odom -> base_link (and map -> odom with fake_localization)
//              tf_static          base_link -> laser, transient local
//              scan               sensor_msgs/LaserScan, sensor data QoS
//              sim/ground_truth   nav_msgs/Odometry in the map frame, default QoS
//              sim/obstacles      visualization_msgs/MarkerArray for RViz, default QoS
//              sim/status         veer_msgs/SimulationStatus, transient local, on change and 1 Hz
//              map                nav_msgs/OccupancyGrid of the static obstacles and walls (not
//                                 the moving ones), transient local, once: with publish_map
//
// Parameters: see declare_parameters() in simulator.cpp, one line each; params/robot_paper.yaml
// and params/robot_barn.yaml hold the two robots.
//
// A fleet world (`robots:`, docs/simulator.md) holds several robots in one world: each is a
// Simulation of its own that sees the others (laser) and collides with them, and has its own
// topics under its name, the Nav2 way: robot1/cmd_vel, robot1/odom, robot1/scan, robot1/tf,
// robot1/tf_static, robot1/map, robot1/sim/status, ... (/clock stays one).
//
// Time: the simulator is the source of sim time. It sets the process's time source and
// publishes /clock; the other components run with use_sim_time. With lockstep: false a wall
// timer steps the world at physics_rate_hz * real_time_factor, and once the run has its
// outcome (reported once, on sim/status and in the log) the world goes on
// (Simulation::go_on): /clock, tf, odom, scan and sim/status go on and the robot follows
// cmd_vel, so the stack can end its goal (a collided robot stands). With
// lockstep: true nothing moves until the scenario runner calls step(), which does nothing
// after the outcome.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <geometry_msgs/msg/pose_stamped.hpp>
#include <geometry_msgs/msg/twist.hpp>
#include <geometry_msgs/msg/twist_stamped.hpp>
#include <nav_msgs/msg/occupancy_grid.hpp>
#include <nav_msgs/msg/odometry.hpp>
#include <rosgraph_msgs/msg/clock.hpp>
#include <sensor_msgs/msg/laser_scan.hpp>
#include <veer_msgs/msg/moving_obstacle_array.hpp>
#include <veer_msgs/msg/navigation_status.hpp>
#include <veer_msgs/msg/simulation_status.hpp>
#include <visualization_msgs/msg/marker_array.hpp>

#include "veer_runtime/component.hpp"
#include "veer_runtime/tf.hpp"
#include "veer_sim/simulation.hpp"

namespace veer_sim {

class Simulator : public veer::Component {
 public:
  /// Throws veer::ConfigError for bad parameters and veer::Error for a bad world file (with
  /// the world file's line and key).
  explicit Simulator(const veer::ComponentOptions& options);

  /// One physics step and everything it makes due (the lockstep runner's call). Returns
  /// false once the run has ended (every robot's, in a fleet).
  bool step();

  /// The first robot's (the only one's, outside a fleet).
  const veer::sim::Simulation& simulation() const { return *robots_.front().sim; }
  /// Robots: 1, or the fleet's; their names ("" outside a fleet) and simulations.
  size_t robot_count() const { return robots_.size(); }
  bool fleet() const { return fleet_; }
  const std::string& robot_name(size_t i) const { return robots_.at(i).name; }
  const veer::sim::Simulation& simulation(size_t i) const { return *robots_.at(i).sim; }
  /// Sim time of the world (a fleet's keeps running when some robots are done).
  int64_t time_ns() const { return time_ns_; }
  /// Kidnaps the robot to `pose` in the map frame (what sim/teleport does): false, with a
  /// warning logged and the reason in *why, when the simulation refuses it.
  bool teleport(const veer::sim::Pose2D& pose, std::string* why = nullptr);
  /// The next goal of robot `i` (veer scenario soak): see Simulation::set_goal.
  bool set_goal(size_t i, const veer::sim::Goal& goal, double time_limit_s,
                std::string* why = nullptr);
  /// Robot `i` after a collision, set down at `pose` (veer scenario soak): Simulation::recover.
  bool recover(size_t i, const veer::sim::Pose2D& pose, std::string* why = nullptr);
  bool lockstep() const { return lockstep_; }
  /// The last cmd_vel as received, before the base clips it (zero before the first).
  double received_v(size_t i = 0) const { return robots_.at(i).received_v; }
  double received_w(size_t i = 0) const { return robots_.at(i).received_w; }
  /// The frames it publishes.
  const std::string& map_frame() const { return map_frame_; }
  const std::string& odom_frame() const { return odom_frame_; }
  const std::string& base_frame() const { return base_frame_; }

 private:
  // One robot: its simulation, topics and bookkeeping.
  struct Robot {
    std::string name;    // "" outside a fleet
    std::string prefix;  // "" or "NAME/", before every topic name
    std::unique_ptr<veer::sim::Simulation> sim;
    std::shared_ptr<veer::Publisher<nav_msgs::msg::Odometry>> odom_pub, truth_pub;
    std::shared_ptr<veer::Publisher<sensor_msgs::msg::LaserScan>> scan_pub;
    std::shared_ptr<veer::Publisher<visualization_msgs::msg::MarkerArray>> obstacles_pub;
    std::shared_ptr<veer::Publisher<veer_msgs::msg::MovingObstacleArray>> moving_pub;
    std::shared_ptr<veer::Publisher<veer_msgs::msg::SimulationStatus>> status_pub;
    std::shared_ptr<veer::Publisher<nav_msgs::msg::OccupancyGrid>> map_pub;
    std::unique_ptr<veer::TransformBroadcaster> tf;
    std::unique_ptr<veer::StaticTransformBroadcaster> tf_static;
    std::shared_ptr<veer::Subscription<geometry_msgs::msg::Twist>> cmd_sub;
    std::shared_ptr<veer::Subscription<geometry_msgs::msg::TwistStamped>> cmd_stamped_sub;
    std::shared_ptr<veer::Subscription<veer_msgs::msg::NavigationStatus>> nav_status_sub;
    std::shared_ptr<veer::Subscription<geometry_msgs::msg::PoseStamped>> teleport_sub;
    double received_v{0.0};
    double received_w{0.0};
    double next_obstacles_t{0.0};
    double next_status_t{0.0};
    veer::sim::Outcome last_outcome{veer::sim::Outcome::Running};
  };

  void declare_parameters();
  void create_endpoints(Robot& r);
  void share_footprints();
  void on_command(Robot& r, double v, double w);
  void on_navigation_status(Robot& r, const veer_msgs::msg::NavigationStatus& m);
  void on_teleport(Robot& r, const geometry_msgs::msg::PoseStamped& m);
  bool teleport(Robot& r, const veer::sim::Pose2D& pose, std::string* why);
  void publish_due(Robot& r, const veer::sim::StepEvents& events);
  // What is due after a step of robot r: its data, obstacles and status.
  void publish_step(Robot& r, const veer::sim::StepEvents& events);
  void publish_clock();
  void publish_odometry(Robot& r);
  void publish_scan(Robot& r);
  void publish_static_transforms(Robot& r);
  void publish_obstacles(Robot& r);
  void publish_moving_obstacles(Robot& r);
  void publish_status(Robot& r);
  void publish_map(Robot& r);
  void on_wall_tick();
  // Whether some robot's run has no outcome yet.
  bool running() const;
  // A live step after every outcome: time and the world go on (Simulation::go_on).
  void go_on();

  // Parameters.
  std::string world_file_;
  bool lockstep_{false};
  double real_time_factor_{1.0};
  bool fake_localization_{false};
  std::string map_frame_, odom_frame_, base_frame_, laser_frame_;
  double laser_z_{0.0};
  double obstacles_period_s_{0.5};
  bool publish_map_{false};
  double map_resolution_{0.05};
  bool stamped_{false};

  veer::sim::SimulationConfig config_;
  bool fleet_{false};
  std::vector<Robot> robots_;
  int64_t time_ns_{0};
  int64_t steps_{0};

  std::shared_ptr<veer::Publisher<rosgraph_msgs::msg::Clock>> clock_pub_;
  std::shared_ptr<veer::Timer> wall_timer_;

  // Realtime pacing: the steady time at which sim time was zero, in sim-time units.
  veer::Time wall_start_{};
  int64_t wall_steps_{0};
};

}  // namespace veer_sim
