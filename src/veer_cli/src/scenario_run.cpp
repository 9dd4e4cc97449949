// veer scenario run: one world, one outcome, the result files.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include <geometry_msgs/msg/pose_stamped.hpp>
#include <nav_msgs/msg/occupancy_grid.hpp>
#include <nlohmann/json.hpp>
#include <veer_msgs/msg/dwa_diagnostics.hpp>
#include <veer_msgs/msg/navigation_status.hpp>
#include <veer_sim_components/simulator.hpp>

#include "cli_common.hpp"
#include "scenario.hpp"
#include "scenario_stack.hpp"
#include "veer_localization/map_io.hpp"
#include "veer_localization/ros_conversions.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/tf.hpp"
#include "veer_sim/motion.hpp"
#include "veer_sim/world_loader.hpp"

namespace veer::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using sim::Outcome;

// Renders report.png and report.svg with the matplotlib script; a failure is a warning.
void render_report(const fs::path& out_dir, bool quiet) {
  const char* env_python = std::getenv("VEER_PYTHON");
  const std::string python = env_python ? env_python : "/usr/bin/python3";
  const fs::path script = fs::path(veer_share_dir()) / "scripts" / "scenario_report.py";
  const pid_t pid = fork();
  if (pid == 0) {
    execl(python.c_str(), python.c_str(), script.c_str(), out_dir.c_str(),
          static_cast<char*>(nullptr));
    std::perror(("veer scenario: cannot run " + python).c_str());
    _exit(127);
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::cerr << "veer scenario: warning: the report was not drawn (" << script.string() << ")"
              << std::endl;
  } else if (!quiet) {
    std::cerr << "veer scenario: report " << (out_dir / "report.png").string() << std::endl;
  }
}

// Writes SLAM's last map as DIR/map.pgm + map.yaml (map_server format, as `veer map save`)
// and DIR/map_params.yaml that points scenario_amcl_slam_map.launch.yaml at it; the keys of
// result.json's "saved_map".
json save_slam_map(const nav_msgs::msg::OccupancyGrid& grid, const fs::path& out_dir) {
  const fs::path base = fs::absolute(out_dir / "map").lexically_normal();
  try {
    localization::save_map(localization::ros::from_grid_msg(grid), base.string());
  } catch (const std::exception& e) {
    throw Error("cannot save SLAM's map to " + base.string() + ".pgm: " + e.what());
  }
  const std::string yaml = base.string() + ".yaml";
  const std::string params = (out_dir / "map_params.yaml").string();
  write_text(params, map_server_params(yaml));
  return {{"yaml", yaml},
          {"params", params},
          {"width", grid.info().width()},
          {"height", grid.info().height()},
          {"resolution", grid.info().resolution()},
          {"stamp_s", grid.header().stamp().sec() + 1e-9 * grid.header().stamp().nanosec()}};
}

}  // namespace

std::string veer_share_dir() { return find_package_share("veer"); }

Kidnap parse_kidnap(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    size_t used = 0;
    double x = 0.0;
    try {
      x = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
    if (used == 0 || used != item.size() || !std::isfinite(x)) {
      throw std::invalid_argument("'" + item + "' is not a number (expected T,X,Y,YAW)");
    }
    v.push_back(x);
  }
  if (v.size() != 4) {
    throw std::invalid_argument("expected 4 numbers T,X,Y,YAW, got " + std::to_string(v.size()));
  }
  if (v[0] < 0.0) throw std::invalid_argument("the time T must not be negative");
  return Kidnap{v[0], v[1], v[2], v[3]};
}

int run_scenario(const ScenarioOptions& o) {
  const auto wall_start = std::chrono::steady_clock::now();
  // The world first: a bad file is an error before anything starts.
  const StackFiles files = stack_files(o.world, o.params, o.stack);
  if (!files.world.robots.empty()) return run_fleet(o, files);
  const sim::World& world = files.world;
  const std::string& world_path = files.world_path;
  const std::vector<std::string>& param_files = files.param_files;
  const std::string& stack = files.stack;
  const fs::path out_dir = o.out_dir.empty() ? fs::path("veer_runs") / world.name : fs::path(o.out_dir);
  fs::create_directories(out_dir);

  // One process, one context, one executor on sim time.
  auto context = sim_time_context(o.dds.value_or(o.realtime));
  Container container(context);
  veer_sim::Simulator* simulator = &load_stack(files, container, {!o.realtime, o.seed, nullptr, o.oracle});
  const sim::Simulation& s = simulator->simulation();

  // The runner's own node: sends the goal, reads the estimated pose from tf.
  NodeOptions nopts;
  nopts.name = "scenario_runner";
  nopts.parameter_services = false;
  Node node(context, nopts);
  TransformBuffer tf_buffer;
  TransformListener tf_listener(node, tf_buffer);
  auto goal_pub = node.create_publisher<geometry_msgs::msg::PoseStamped>("/goal_pose",
                                                                         qos::default_profile());
  auto teleport_pub = node.create_publisher<geometry_msgs::msg::PoseStamped>(
      "/sim/teleport", qos::default_profile());
  // The navigator's last word, when the stack has one.
  std::optional<veer_msgs::msg::NavigationStatus> nav_status;
  auto nav_sub = node.create_subscription<veer_msgs::msg::NavigationStatus>(
      "/navigation/status", qos::default_profile(),
      [&nav_status](const veer_msgs::msg::NavigationStatus& m) { nav_status = m; });
  // The controller's every cycle: how often it evaded, and how often the safety layer after
  // it slowed or stopped the robot.
  struct ControllerCounts {
    int64_t cycles{0}, evading{0}, blocked{0}, safety_slowed{0}, safety_stopped{0}, movers_rejected{0};
  } counts;
  auto diag_sub = node.create_subscription<veer_msgs::msg::DwaDiagnostics>(
      "/dwa/diagnostics", qos::default_profile(), [&counts](const veer_msgs::msg::DwaDiagnostics& m) {
        namespace D = veer_msgs::msg::DwaDiagnostics_Constants;
        ++counts.cycles;
        counts.evading += m.state() == D::STATE_EVADING;
        counts.blocked += m.state() == D::STATE_BLOCKED;
        counts.safety_slowed += m.safety_action() == D::SAFETY_SLOWED;
        counts.safety_stopped += m.safety_action() == D::SAFETY_STOPPED;
        counts.movers_rejected += m.movers_rejected();
      });
  // SLAM's map, kept to be saved at the end (a run of a SLAM stack maps the world for a later
  // run of AMCL on that map).
  std::optional<nav_msgs::msg::OccupancyGrid> slam_map;
  std::shared_ptr<Subscription<nav_msgs::msg::OccupancyGrid>> map_sub;
  if (stack_has(files, kSlamClass)) {
    map_sub = node.create_subscription<nav_msgs::msg::OccupancyGrid>(
        "/map", qos::map(), [&slam_map](const nav_msgs::msg::OccupancyGrid& m) { slam_map = m; });
  }
  Executor& executor = context->executor();
  executor.spin_until_idle();
  goal_pub->publish(goal_message(world.goal, simulator->map_frame()));
  executor.spin_until_idle();

  TrajectoryRecorder recorder(*simulator, 0, tf_buffer, o.record_hz);
  recorder.record_if_due();

  // The scheduled kidnapping: sent on sim/teleport at the first step at or past its time.
  bool kidnap_sent = false;
  auto kidnap_if_due = [&] {
    if (!o.kidnap || kidnap_sent || s.time() + 1e-9 < o.kidnap->t || s.finished()) return;
    kidnap_sent = true;
    const int before = s.teleports();
    geometry_msgs::msg::PoseStamped m;
    m.header().frame_id(simulator->map_frame());
    m.pose().position().x(o.kidnap->x);
    m.pose().position().y(o.kidnap->y);
    m.pose().orientation().z(std::sin(0.5 * o.kidnap->yaw));
    m.pose().orientation().w(std::cos(0.5 * o.kidnap->yaw));
    teleport_pub->publish(m);
    if (!o.realtime) {
      executor.spin_until_idle();
      if (s.teleports() == before) {
        throw Error("--kidnap: the simulator refused the teleport to (" +
                    std::to_string(o.kidnap->x) + ", " + std::to_string(o.kidnap->y) +
                    ") at " + std::to_string(s.time()) + " s (its warning says why)");
      }
    }
  };

  bool interrupted = false;
  if (!o.realtime) {
    while (true) {
      const bool running = simulator->step();
      executor.spin_until_idle();
      if (!running || s.finished()) break;
      kidnap_if_due();
      recorder.record_if_due();
    }
  } else {
    Executor::install_signal_handlers();
    while (!s.finished()) {
      if (Executor::interrupted()) {
        interrupted = true;
        break;
      }
      executor.spin_once(std::chrono::milliseconds(10));
      kidnap_if_due();
      recorder.record_if_due();
    }
  }
  recorder.finish();
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  // The outcome and the files.
  const std::string outcome =
      interrupted ? "aborted" : sim::to_string(s.finished() ? s.outcome() : Outcome::Aborted);
  const std::string reason = interrupted ? "interrupted (Ctrl-C)" : s.outcome_reason();
  json result = outcome_json(s, world);
  result["outcome"] = outcome;
  result["reason"] = reason;
  result["seed"] = s.config().seed;
  result["parameter_files"] = param_files;
  result["world"] = world_path;
  result["world_name"] = world.name;
  result["robot_profile"] = world.robot_profile;
  result["reference_path_length"] = optional_json(world.reference_path_length);
  result["stack"] = stack;
  result["mode"] = o.realtime ? "realtime" : "lockstep";
  result["wall_time_s"] = wall_s;
  result["oracle"] = o.oracle;
  result["controller"] = {{"cycles", counts.cycles},
                          {"evading_cycles", counts.evading},
                          {"blocked_cycles", counts.blocked},
                          {"safety_slowed_cycles", counts.safety_slowed},
                          {"safety_stopped_cycles", counts.safety_stopped},
                          {"movers_rejected", counts.movers_rejected}};
  if (nav_status) {
    static const char* const kStates[] = {"idle",      "planning", "controlling", "recovering",
                                          "succeeded", "aborted",  "stopped",     "rejected"};
    const uint8_t st = nav_status->state();
    result["navigation"] = {{"state", st < 8 ? kStates[st] : "unknown"},
                            {"reason", nav_status->reason()},
                            {"recoveries", nav_status->recoveries()},
                            {"distance_remaining_m", nav_status->distance_remaining()}};
  } else {
    result["navigation"] = nullptr;
  }
  result["estimated_pose"] =
      recorder.estimate_from_tf() ? "tf map -> base_link" : "odometry from the start";
  localization_json(recorder.rows(), s.last_teleport_time(), result);
  if (o.kidnap) {
    result["kidnap"] = {{"t", o.kidnap->t},
                        {"x", o.kidnap->x},
                        {"y", o.kidnap->y},
                        {"yaw", o.kidnap->yaw},
                        {"teleported_at_s", optional_json(s.last_teleport_time())},
                        {"recovered_xy_m", kRecoveredXy},
                        {"recovered_yaw_rad", kRecoveredYaw}};
  } else {
    result["kidnap"] = nullptr;
  }
  result["saved_map"] = slam_map ? save_slam_map(*slam_map, out_dir) : json(nullptr);
  write_text((out_dir / "result.json").string(), result.dump(2) + "\n");
  write_text((out_dir / "trajectory.csv").string(), trajectory_csv(recorder.rows()));
  write_text((out_dir / "world.json").string(), world_json(s, s.time()).dump() + "\n");
  if (!o.quiet) {
    std::cerr << "veer scenario: " << world.name << ": " << outcome << " at " << s.time()
              << " s sim time (" << wall_s << " s wall): " << reason << std::endl;
  }
  if (o.report) render_report(out_dir, o.quiet);
  return outcome == "succeeded" ? 0 : 3;
}

}  // namespace veer::cli
