// The pieces that `veer scenario run`, its fleet form and `veer scenario soak` share: the
// world, parameter and stack files of a run, the components of the stack with the runner's
// settings, the goal message, the trajectory and the outcome keys of result.json.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <geometry_msgs/msg/pose_stamped.hpp>
#include <nlohmann/json.hpp>
#include <veer_sim_components/simulator.hpp>

#include "veer_runtime/container.hpp"
#include "veer_runtime/launch_description.hpp"
#include "veer_runtime/tf_buffer.hpp"
#include "veer_sim/simulation.hpp"

namespace veer::cli {

/// The files of one run, checked: a bad world is a ConfigError with its line and key, a
/// missing parameter file one naming it.
struct StackFiles {
  sim::World world;
  std::string world_path;                // absolute
  std::vector<std::string> param_files;  // absolute; the profile's set when none was given
  std::string stack;                     // the launch file
};
StackFiles stack_files(const std::string& world, const std::vector<std::string>& params,
                       const std::string& stack);

/// The stack's components, resolved (the launch file's `world` argument is the world).
/// A stack holds components only: an executable is a ConfigError.
std::vector<ComponentDescription> stack_components(const StackFiles& files);

constexpr const char* kSimulatorClass = "veer_sim::Simulator";
constexpr const char* kSlamClass = "veer_slam::Slam";

/// Whether the stack has a component of this class.
bool stack_has(const StackFiles& files, const std::string& plugin);

/// A parameter file (YAML) that sets the stack's `map_server` component's yaml_filename to
/// `map_yaml` (scenario_amcl_slam_map.launch.yaml takes its map from it).
std::string map_server_params(const std::string& map_yaml);

/// How the runner loads one component. For a robot of a fleet (`robot` set) the component
/// goes into the robot's namespace, its parameter-file sections are those of its plain name
/// (`dwa_controller:`), its absolute robot topics are remapped into the namespace (/tf,
/// /tf_static, /scan, /map, /odom, /cmd_vel, /goal_pose, /initialpose), and the parameters
/// that name another component of the stack (the costmaps) name the robot's own.
struct SpecSettings {
  bool lockstep{true};
  std::optional<int64_t> seed;
  const sim::RobotEntry* robot{nullptr};
  bool oracle{false};  ///< the controller takes the simulator's true movers and their paths
};
ComponentSpec scenario_spec(const ComponentDescription& c, const StackFiles& files,
                            const SpecSettings& settings);

/// A context on sim time (at zero), with DDS or in-process only (ROS_DOMAIN_ID etc. from the
/// environment).
std::shared_ptr<Context> sim_time_context(bool dds);

/// Loads every component of the stack into `container` (one robot: run, soak) and returns
/// its simulator; a stack without one, or with two, is a ConfigError.
veer_sim::Simulator& load_stack(const StackFiles& files, Container& container,
                                const SpecSettings& settings);

/// A goal message in `frame`; a heading only when the goal checks one.
geometry_msgs::msg::PoseStamped goal_message(const sim::Goal& goal, const std::string& frame);

/// One row of trajectory.csv.
struct Row {
  double t, x, y, yaw, x_est, y_est, yaw_est, v_cmd, w_cmd, v, w;
  bool from_tf;  // The estimate came from tf map -> base_link (not written to the csv).
};

/// Records robot `index` of the simulator at `record_hz`: ground truth, the stack's estimate
/// (tf map -> base_link from `tf` when something publishes map -> odom, else odometry from
/// the start), the command received and the velocities reached.
class TrajectoryRecorder {
 public:
  TrajectoryRecorder(const veer_sim::Simulator& simulator, size_t index, const TransformBuffer& tf,
                     double record_hz);
  void record_if_due();
  /// The last row, unless it was recorded at the current time already.
  void finish();
  const std::vector<Row>& rows() const { return rows_; }
  bool estimate_from_tf() const { return estimate_from_tf_; }

 private:
  void record();
  const veer_sim::Simulator& simulator_;
  size_t index_;
  const TransformBuffer& tf_;
  int64_t period_ns_;
  int64_t next_ns_{0};
  std::vector<Row> rows_;
  bool estimate_from_tf_{false};
};

std::string trajectory_csv(const std::vector<Row>& rows);

/// The outcome keys of result.json for one robot: outcome, reason, time_to_goal_s,
/// path_length_m, min_clearance_m, collisions, mean/max_speed_mps, barn_score, sim_time_s.
nlohmann::json outcome_json(const sim::Simulation& s, const sim::World& world);
/// What the robot touched when the run ended in a collision (null otherwise): "with"
/// (moving, static, robot), the mover's index, the robot's speed and how fast it drove
/// towards what it touched.
nlohmann::json collision_json(const sim::Simulation& s, const sim::World& world);

/// The localization keys (localization_rmse_m, ..., kidnap_recovery_s) of the rows.
void localization_json(const std::vector<Row>& rows, const std::optional<double>& kidnap_t,
                       nlohmann::json& result);

/// What the report draws, for one robot.
nlohmann::json world_json(const sim::Simulation& s, double end_time);

void write_text(const std::string& path, const std::string& text);

/// The value, or null.
nlohmann::json optional_json(const std::optional<double>& v);

/// VmRSS and VmHWM of this process from /proc/self/status, in KiB (0 when unreadable).
struct Memory {
  int64_t rss_kb{0}, hwm_kb{0};
};
Memory process_memory();
/// CPU seconds (user + system) of this process (getrusage), and of the calling thread.
double process_cpu_s();
double thread_cpu_s();

}  // namespace veer::cli
