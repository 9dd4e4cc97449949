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
// Time: the simulator is the source of sim time. It sets the process's time source and
// publishes /clock; the other components run with use_sim_time. With lockstep: false a wall
// timer steps the world at physics_rate_hz * real_time_factor; with lockstep: true nothing
// moves until the scenario runner calls step().
#pragma once

#include <memory>
#include <string>

#include <geometry_msgs/msg/pose_stamped.hpp>
#include <geometry_msgs/msg/twist.hpp>
#include <geometry_msgs/msg/twist_stamped.hpp>
#include <nav_msgs/msg/occupancy_grid.hpp>
#include <nav_msgs/msg/odometry.hpp>
#include <rosgraph_msgs/msg/clock.hpp>
#include <sensor_msgs/msg/laser_scan.hpp>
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
  /// false once the run has ended.
  bool step();

  const veer::sim::Simulation& simulation() const { return *sim_; }
  /// Kidnaps the robot to `pose` in the map frame (what sim/teleport does): false, with a
  /// warning logged and the reason in *why, when the simulation refuses it.
  bool teleport(const veer::sim::Pose2D& pose, std::string* why = nullptr);
  bool lockstep() const { return lockstep_; }
  /// The last cmd_vel as received, before the base clips it (zero before the first).
  double received_v() const { return received_v_; }
  double received_w() const { return received_w_; }
  /// The frames it publishes.
  const std::string& map_frame() const { return map_frame_; }
  const std::string& odom_frame() const { return odom_frame_; }
  const std::string& base_frame() const { return base_frame_; }

 private:
  void declare_parameters();
  void on_command(double v, double w);
  void on_teleport(const geometry_msgs::msg::PoseStamped& m);
  void publish_due(const veer::sim::StepEvents& events);
  void publish_clock();
  void publish_odometry();
  void publish_scan();
  void publish_static_transforms();
  void publish_obstacles();
  void publish_status();
  void publish_map();
  void on_wall_tick();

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

  std::unique_ptr<veer::sim::Simulation> sim_;
  veer::sim::SimulationConfig config_;

  std::shared_ptr<veer::Publisher<rosgraph_msgs::msg::Clock>> clock_pub_;
  std::shared_ptr<veer::Publisher<nav_msgs::msg::Odometry>> odom_pub_;
  std::shared_ptr<veer::Publisher<nav_msgs::msg::Odometry>> truth_pub_;
  std::shared_ptr<veer::Publisher<sensor_msgs::msg::LaserScan>> scan_pub_;
  std::shared_ptr<veer::Publisher<visualization_msgs::msg::MarkerArray>> obstacles_pub_;
  std::shared_ptr<veer::Publisher<veer_msgs::msg::SimulationStatus>> status_pub_;
  std::shared_ptr<veer::Publisher<nav_msgs::msg::OccupancyGrid>> map_pub_;
  std::unique_ptr<veer::TransformBroadcaster> tf_;
  std::unique_ptr<veer::StaticTransformBroadcaster> tf_static_;
  std::shared_ptr<veer::Subscription<geometry_msgs::msg::Twist>> cmd_sub_;
  std::shared_ptr<veer::Subscription<geometry_msgs::msg::TwistStamped>> cmd_stamped_sub_;
  std::shared_ptr<veer::Subscription<veer_msgs::msg::NavigationStatus>> nav_status_sub_;
  std::shared_ptr<veer::Subscription<geometry_msgs::msg::PoseStamped>> teleport_sub_;
  std::shared_ptr<veer::Timer> wall_timer_;

  double received_v_{0.0};
  double received_w_{0.0};
  double next_obstacles_t_{0.0};
  double next_status_t_{0.0};
  veer::sim::Outcome last_outcome_{veer::sim::Outcome::Running};
  // Realtime pacing: the steady time at which sim time was zero, in sim-time units.
  veer::Time wall_start_{};
  int64_t wall_steps_{0};
};

}  // namespace veer_sim
