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
#include <nlohmann/json.hpp>
#include <veer_msgs/msg/navigation_status.hpp>
#include <veer_sim_components/simulator.hpp>

#include "cli_common.hpp"
#include "scenario.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/tf.hpp"
#include "veer_sim/motion.hpp"
#include "veer_sim/world_loader.hpp"

namespace veer::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using sim::Outcome;

constexpr const char* kDefaultStack = "scenario_nav.launch.yaml";
constexpr const char* kSimulatorClass = "veer_sim::Simulator";
// Localization components that the runner starts at the world's start pose.
constexpr const char* kAmclClass = "veer_localization::Amcl";
constexpr const char* kSlamClass = "veer_slam::Slam";

// One row of trajectory.csv.
struct Row {
  double t, x, y, yaw, x_est, y_est, yaw_est, v_cmd, w_cmd, v, w;
  bool from_tf;  // The estimate came from tf map -> base_link (not written to the csv).
};

double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

// Localization error of the rows whose estimate came from tf: RMS and max of the position
// and heading errors; for a kidnapped robot, how long after the teleport the error fell under
// kRecoveredXy and kRecoveredYaw for good.
void localization_error(const std::vector<Row>& rows, const std::optional<double>& kidnap_t,
                        json& result) {
  double sum_xy = 0.0, sum_yaw = 0.0, max_xy = 0.0, max_yaw = 0.0;
  size_t n = 0;
  for (const Row& r : rows) {
    if (!r.from_tf) continue;
    const double e = std::hypot(r.x_est - r.x, r.y_est - r.y);
    const double ey = std::abs(wrap(r.yaw_est - r.yaw));
    sum_xy += e * e;
    sum_yaw += ey * ey;
    max_xy = std::max(max_xy, e);
    max_yaw = std::max(max_yaw, ey);
    ++n;
  }
  auto value = [n](double v) { return n > 0 ? json(v) : json(nullptr); };
  result["localization_rmse_m"] = value(std::sqrt(sum_xy / std::max<size_t>(n, 1)));
  result["localization_max_m"] = value(max_xy);
  result["localization_rmse_yaw_rad"] = value(std::sqrt(sum_yaw / std::max<size_t>(n, 1)));
  result["localization_max_yaw_rad"] = value(max_yaw);
  result["localization_samples"] = n;
  if (!kidnap_t) {
    result["kidnap_recovery_s"] = nullptr;
    return;
  }
  // The first row after the teleport from which every later row is within the bounds.
  std::optional<double> recovered_at;
  bool any_after = false;
  for (const Row& r : rows) {
    if (r.t < *kidnap_t) continue;
    any_after = true;
    const bool ok = r.from_tf && std::hypot(r.x_est - r.x, r.y_est - r.y) < kRecoveredXy &&
                    std::abs(wrap(r.yaw_est - r.yaw)) < kRecoveredYaw;
    if (!ok) {
      recovered_at.reset();
    } else if (!recovered_at) {
      recovered_at = r.t;
    }
  }
  result["kidnap_recovery_s"] =
      any_after && recovered_at ? json(*recovered_at - *kidnap_t) : json(nullptr);
}

json shape_json(const sim::Shape& shape) {
  if (const auto* c = std::get_if<sim::Circle>(&shape)) {
    return {{"type", "circle"}, {"x", c->center.x()}, {"y", c->center.y()}, {"radius", c->radius}};
  }
  json points = json::array();
  for (const auto& p : std::get<sim::Polygon>(shape).points) points.push_back({p.x(), p.y()});
  return {{"type", "polygon"}, {"points", points}};
}

json optional_json(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw Error("cannot write " + path.string());
}

// The world as the report draws it: shapes, moving obstacles' tracks, start, goal, footprint.
json world_json(const sim::Simulation& s, double end_time) {
  const sim::World& w = s.world();
  json j;
  j["name"] = w.name;
  j["bounds"] = w.bounds ? json{{"xmin", w.bounds->xmin}, {"ymin", w.bounds->ymin},
                                {"xmax", w.bounds->xmax}, {"ymax", w.bounds->ymax}}
                         : json(nullptr);
  j["static_obstacles"] = json::array();
  for (const auto& shape : s.index().static_shapes()) j["static_obstacles"].push_back(shape_json(shape));
  j["dynamic_obstacles"] = json::array();
  for (const auto& d : w.dynamic_obstacles) {
    json o = d.shape == sim::DynamicObstacle::Shape::Circle
                 ? json{{"type", "circle"}, {"radius", d.radius}}
                 : json{{"type", "rectangle"}, {"width", d.width}, {"height", d.height}};
    json track = json::array();
    const int n = static_cast<int>(std::floor(end_time / 0.1 + 1e-9));
    for (int i = 0; i <= n; ++i) {
      const Eigen::Vector2d c = sim::dynamic_obstacle_center(d, 0.1 * i);
      track.push_back({0.1 * i, c.x(), c.y()});
    }
    o["track"] = track;
    j["dynamic_obstacles"].push_back(o);
  }
  j["start"] = {{"x", w.start.x}, {"y", w.start.y}, {"yaw", w.start.yaw}};
  j["goal"] = {{"x", w.goal.x}, {"y", w.goal.y}, {"yaw", optional_json(w.goal.yaw)},
               {"xy_tolerance", w.goal.xy_tolerance}};
  json footprint = json::array();
  for (const auto& p : s.config().robot.footprint_at(sim::Pose2D{}).points)
    footprint.push_back({p.x(), p.y()});
  j["footprint"] = footprint;
  if (s.outcome() == Outcome::Collided) {
    const auto& p = s.ground_truth();
    j["collision"] = {{"t", s.outcome_time()}, {"x", p.x}, {"y", p.y}, {"yaw", p.yaw}};
  } else {
    j["collision"] = nullptr;
  }
  return j;
}

std::string csv(const std::vector<Row>& rows) {
  std::string out = "t,x,y,yaw,x_est,y_est,yaw_est,v_cmd,w_cmd,v,w\n";
  char line[512];
  for (const Row& r : rows) {
    std::snprintf(line, sizeof(line), "%.3f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n",
                  r.t, r.x, r.y, r.yaw, r.x_est, r.y_est, r.yaw_est, r.v_cmd, r.w_cmd, r.v, r.w);
    out += line;
  }
  return out;
}

// The robot set that drives a world of this profile.
std::string robot_params_for(const std::string& profile) {
  const fs::path p = fs::path(veer_share_dir()) / "params" / ("robot_" + profile + ".yaml");
  if (!fs::exists(p)) {
    throw Error("no parameter set for robot profile '" + profile + "' (looked for " + p.string() +
                ")");
  }
  return p.string();
}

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
  sim::World world;
  try {
    world = sim::load_world(o.world);
  } catch (const sim::WorldError& e) {
    throw ConfigError(e.file(), e.line(), e.key(), e.reason());
  }
  const std::string world_path = fs::absolute(o.world).lexically_normal().string();
  std::vector<std::string> param_files = o.params;
  if (param_files.empty()) param_files.push_back(robot_params_for(world.robot_profile));
  for (auto& f : param_files) {
    if (!fs::exists(f)) throw ConfigError(f, 0, "", "parameter file not found");
    f = fs::absolute(f).lexically_normal().string();
  }
  const std::string stack =
      o.stack.empty() ? (fs::path(veer_share_dir()) / "launch-scripts" / kDefaultStack).string()
                      : o.stack;
  const fs::path out_dir = o.out_dir.empty() ? fs::path("veer_runs") / world.name : fs::path(o.out_dir);
  fs::create_directories(out_dir);

  // One process, one context, one executor on sim time.
  ContextOptions copts = ContextOptions::from_environment();
  copts.dds_enabled = o.dds.value_or(o.realtime);
  auto context = Context::create(copts);
  context->time_source()->set_active(true);
  context->time_source()->set_sim_time(Time{0});

  const auto desc = load_launch_file(stack, {{"world", world_path}}, find_package_share);
  Container container(context);
  veer_sim::Simulator* simulator = nullptr;
  for (const auto& process : desc.processes) {
    if (process.kind == ProcessKind::Executable) {
      throw ConfigError(process.file, process.line, "executable",
                        "a scenario stack holds components only (it runs in one process)");
    }
    for (const auto& c : process.components) {
      ComponentSpec spec = to_spec(c);
      spec.parameter_files.insert(spec.parameter_files.end(), param_files.begin(),
                                  param_files.end());
      auto set = [&](const std::string& name, ParameterValue value) {
        spec.parameters[name] = ParameterOverride{std::move(value), "<veer scenario>", 0, name,
                                                  false, ""};
      };
      set("use_sim_time", ParameterValue(true));
      if ((c.plugin == kAmclClass || c.plugin == kSlamClass) &&
          spec.parameters.count("set_initial_pose") == 0) {
        // Localization starts from the world's start pose (a known start), unless the stack
        // says otherwise (set_initial_pose: false for AMCL's global localization).
        set("set_initial_pose", ParameterValue(true));
        set("initial_pose.x", ParameterValue(world.start.x));
        set("initial_pose.y", ParameterValue(world.start.y));
        set("initial_pose.yaw", ParameterValue(world.start.yaw));
      }
      if (c.plugin == kSimulatorClass) {
        set("world_file", ParameterValue(world_path));
        set("lockstep", ParameterValue(!o.realtime));
        if (o.seed) set("seed", ParameterValue(*o.seed));
      }
      Component& loaded = container.load(spec);
      if (c.plugin == kSimulatorClass) {
        if (simulator != nullptr) throw ConfigError(c.file, c.line, "plugin", "a second simulator");
        simulator = dynamic_cast<veer_sim::Simulator*>(&loaded);
      }
    }
  }
  container.check_wildcard_parameters();
  if (simulator == nullptr) {
    throw ConfigError(stack, 0, "", "the stack has no veer_sim::Simulator component");
  }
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
  Executor& executor = context->executor();
  executor.spin_until_idle();
  {
    geometry_msgs::msg::PoseStamped goal;
    goal.header().frame_id(simulator->map_frame());
    goal.pose().position().x(world.goal.x);
    goal.pose().position().y(world.goal.y);
    // A heading only when the world checks one; all zeros means any heading will do.
    if (world.goal.yaw && world.goal.yaw_tolerance) {
      goal.pose().orientation().z(std::sin(0.5 * *world.goal.yaw));
      goal.pose().orientation().w(std::cos(0.5 * *world.goal.yaw));
    }
    goal_pub->publish(goal);
  }
  executor.spin_until_idle();

  std::vector<Row> rows;
  bool estimate_from_tf = false;
  auto record = [&] {
    const sim::Pose2D& truth = s.ground_truth();
    Row r{s.time(), truth.x, truth.y, truth.yaw, 0, 0, 0, simulator->received_v(),
          simulator->received_w(), s.robot().v(), s.robot().w(), false};
    // The stack's estimate: map -> base_link from tf when something publishes map -> odom,
    // else the odometry from the start pose.
    std::string why;
    if (tf_buffer.can_transform(simulator->map_frame(), simulator->base_frame(), Time{0}, &why)) {
      const auto t = tf_buffer.lookup(simulator->map_frame(), simulator->base_frame(), Time{0});
      r.x_est = t.transform.translation().x();
      r.y_est = t.transform.translation().y();
      r.yaw_est = veer::yaw_of(t.transform);
      r.from_tf = true;
      estimate_from_tf = true;
    } else {
      const sim::Pose2D& odo = s.odometry().pose();
      const double c = std::cos(world.start.yaw), sn = std::sin(world.start.yaw);
      r.x_est = world.start.x + c * odo.x - sn * odo.y;
      r.y_est = world.start.y + sn * odo.x + c * odo.y;
      r.yaw_est = std::remainder(world.start.yaw + odo.yaw, 2.0 * M_PI);
    }
    rows.push_back(r);
  };

  const auto record_period_ns = static_cast<int64_t>(std::llround(1e9 / o.record_hz));
  int64_t next_record_ns = 0;
  auto record_if_due = [&] {
    if (s.time_ns() < next_record_ns) return;
    record();
    while (next_record_ns <= s.time_ns()) next_record_ns += record_period_ns;
  };
  record_if_due();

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
      record_if_due();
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
      record_if_due();
    }
  }
  if (rows.empty() || rows.back().t < s.time()) record();
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  // The outcome and the files.
  const std::string outcome =
      interrupted ? "aborted" : sim::to_string(s.finished() ? s.outcome() : Outcome::Aborted);
  const std::string reason = interrupted ? "interrupted (Ctrl-C)" : s.outcome_reason();
  json result;
  result["outcome"] = outcome;
  result["reason"] = reason;
  result["time_to_goal_s"] =
      s.outcome() == Outcome::Succeeded ? json(s.outcome_time()) : json(nullptr);
  result["path_length_m"] = s.path_length();
  result["min_clearance_m"] = s.min_clearance();
  result["collisions"] = s.collisions();
  result["mean_speed_mps"] = s.mean_speed();
  result["max_speed_mps"] = s.max_speed();
  result["barn_score"] = optional_json(sim::barn_score(world, s.outcome(), s.outcome_time()));
  result["seed"] = s.config().seed;
  result["parameter_files"] = param_files;
  result["world"] = world_path;
  result["world_name"] = world.name;
  result["robot_profile"] = world.robot_profile;
  result["reference_path_length"] = optional_json(world.reference_path_length);
  result["stack"] = stack;
  result["mode"] = o.realtime ? "realtime" : "lockstep";
  result["sim_time_s"] = s.time();
  result["wall_time_s"] = wall_s;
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
  result["estimated_pose"] = estimate_from_tf ? "tf map -> base_link" : "odometry from the start";
  localization_error(rows, s.last_teleport_time(), result);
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
  write_text(out_dir / "result.json", result.dump(2) + "\n");
  write_text(out_dir / "trajectory.csv", csv(rows));
  write_text(out_dir / "world.json", world_json(s, s.time()).dump() + "\n");
  if (!o.quiet) {
    std::cerr << "veer scenario: " << world.name << ": " << outcome << " at " << s.time()
              << " s sim time (" << wall_s << " s wall): " << reason << std::endl;
  }
  if (o.report) render_report(out_dir, o.quiet);
  return outcome == "succeeded" ? 0 : 3;
}

}  // namespace veer::cli
