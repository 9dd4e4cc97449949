// The parts of the scenario commands that run, fleet and soak share (scenario_stack.hpp).
#include "scenario_stack.hpp"

#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "cli_common.hpp"
#include "scenario.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/names.hpp"
#include "veer_runtime/parameter_file.hpp"
#include "veer_runtime/tf.hpp"
#include "veer_sim/motion.hpp"
#include "veer_sim/world_loader.hpp"

namespace veer::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using sim::Outcome;

constexpr const char* kDefaultStack = "scenario_nav.launch.yaml";
// Localization components that the runner starts at the world's start pose.
constexpr const char* kAmclClass = "veer_localization::Amcl";
constexpr const char* kControllerClass = "veer_dwa::DwaController";

// A robot's topics that the single-robot stack names absolutely; in a fleet each goes into
// the robot's namespace (Nav2's multi-robot launch remaps /tf and /tf_static the same way).
const char* const kRobotTopics[] = {"/tf",   "/tf_static", "/scan",      "/map",
                                    "/odom", "/cmd_vel",   "/goal_pose", "/initialpose"};

// Parameters that name another component of the stack, with their defaults: the costmap
// registry is keyed by the costmap's node name, so in a fleet they must name the robot's own.
const std::map<std::string, std::vector<std::pair<std::string, std::string>>>
    kComponentNameParameters = {
        {"veer_planner::Planner", {{"costmap", "/global_costmap"}}},
        {"veer_dwa::DwaController", {{"costmap", "/local_costmap"}}},
        {"veer_navigator::Navigator",
         {{"global_costmap", "/global_costmap"}, {"local_costmap", "/local_costmap"}}},
};

double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

json shape_json(const sim::Shape& shape) {
  if (const auto* c = std::get_if<sim::Circle>(&shape)) {
    return {{"type", "circle"}, {"x", c->center.x()}, {"y", c->center.y()}, {"radius", c->radius}};
  }
  json points = json::array();
  for (const auto& p : std::get<sim::Polygon>(shape).points) points.push_back({p.x(), p.y()});
  return {{"type", "polygon"}, {"points", points}};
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

int64_t status_kb(const std::string& text, const char* key) {
  const auto pos = text.find(key);
  if (pos == std::string::npos) return 0;
  return std::strtoll(text.c_str() + pos + std::strlen(key), nullptr, 10);
}

}  // namespace

StackFiles stack_files(const std::string& world, const std::vector<std::string>& params,
                       const std::string& stack) {
  StackFiles f;
  try {
    f.world = sim::load_world(world);
  } catch (const sim::WorldError& e) {
    throw ConfigError(e.file(), e.line(), e.key(), e.reason());
  }
  f.world_path = fs::absolute(world).lexically_normal().string();
  f.param_files = params;
  if (f.param_files.empty()) f.param_files.push_back(robot_params_for(f.world.robot_profile));
  for (auto& p : f.param_files) {
    if (!fs::exists(p)) throw ConfigError(p, 0, "", "parameter file not found");
    p = fs::absolute(p).lexically_normal().string();
  }
  f.stack = stack.empty()
                ? (fs::path(veer_share_dir()) / "launch-scripts" / kDefaultStack).string()
                : stack;
  return f;
}

std::vector<ComponentDescription> stack_components(const StackFiles& files) {
  const auto desc = load_launch_file(files.stack, {{"world", files.world_path}}, find_package_share);
  std::vector<ComponentDescription> out;
  for (const auto& process : desc.processes) {
    if (process.kind == ProcessKind::Executable) {
      throw ConfigError(process.file, process.line, "executable",
                        "a scenario stack holds components only (it runs in one process)");
    }
    out.insert(out.end(), process.components.begin(), process.components.end());
  }
  return out;
}

bool stack_has(const StackFiles& files, const std::string& plugin) {
  const auto components = stack_components(files);
  return std::any_of(components.begin(), components.end(),
                     [&plugin](const ComponentDescription& c) { return c.plugin == plugin; });
}

std::string map_server_params(const std::string& map_yaml) {
  json quoted = map_yaml;  // a JSON string is a YAML flow scalar
  return "# The saved map for scenario_amcl_slam_map.launch.yaml (veer scenario run --params).\n"
         "map_server:\n  ros__parameters:\n    yaml_filename: " +
         quoted.dump() + "\n";
}

ComponentSpec scenario_spec(const ComponentDescription& c, const StackFiles& files,
                            const SpecSettings& settings) {
  ComponentSpec spec = to_spec(c);
  const sim::RobotEntry* robot = settings.robot;
  if (robot == nullptr) {
    spec.parameter_files.insert(spec.parameter_files.end(), files.param_files.begin(),
                                files.param_files.end());
  } else {
    // The sections of the component's plain name apply, then its launch-file values.
    std::vector<ParameterOverrides> layers;
    const std::string plain = names::node_fqn(spec.ns, spec.name);
    for (const auto& path : spec.parameter_files) layers.push_back(ParameterFile::load(path).for_node(plain));
    for (const auto& path : files.param_files) layers.push_back(ParameterFile::load(path).for_node(plain));
    layers.push_back(spec.parameters);
    spec.parameters = merge(layers);
    spec.parameter_files.clear();
    spec.ns = names::normalize_namespace(spec.ns == "/" ? robot->name : spec.ns + "/" + robot->name);
    for (const char* topic : kRobotTopics) spec.remaps.push_back(names::Remap{topic, topic + 1});
    const auto named = kComponentNameParameters.find(c.plugin);
    if (named != kComponentNameParameters.end()) {
      for (const auto& [key, fallback] : named->second) {
        const auto it = spec.parameters.find(key);
        std::string value = fallback;
        if (it != spec.parameters.end() && it->second.value.type() == ParameterType::String) {
          value = it->second.value.as_string();
        }
        if (!value.empty() && value[0] == '/') value = spec.ns + value;
        spec.parameters[key] = ParameterOverride{ParameterValue(value), "<veer scenario>", 0, key,
                                                 false, ""};
      }
    }
  }
  auto set = [&](const std::string& name, ParameterValue value) {
    spec.parameters[name] = ParameterOverride{std::move(value), "<veer scenario>", 0, name, false, ""};
  };
  set("use_sim_time", ParameterValue(true));
  const sim::Pose2D& start = robot ? robot->start : files.world.start;
  if ((c.plugin == kAmclClass || c.plugin == kSlamClass) &&
      spec.parameters.count("set_initial_pose") == 0) {
    // Localization starts from the world's start pose (a known start), unless the stack
    // says otherwise (set_initial_pose: false for AMCL's global localization).
    set("set_initial_pose", ParameterValue(true));
    set("initial_pose.x", ParameterValue(start.x));
    set("initial_pose.y", ParameterValue(start.y));
    set("initial_pose.yaw", ParameterValue(start.yaw));
  }
  if (settings.oracle && c.plugin == kControllerClass) {
    set("moving_obstacles_topic", ParameterValue(std::string(robot ? "sim/moving_obstacles" : "/sim/moving_obstacles")));
  }
  if (c.plugin == kSimulatorClass) {
    set("world_file", ParameterValue(files.world_path));
    set("lockstep", ParameterValue(settings.lockstep));
    if (settings.seed) set("seed", ParameterValue(*settings.seed));
  }
  return spec;
}

std::shared_ptr<Context> sim_time_context(bool dds) {
  ContextOptions copts = ContextOptions::from_environment();
  copts.dds_enabled = dds;
  auto context = Context::create(copts);
  context->time_source()->set_active(true);
  context->time_source()->set_sim_time(Time{0});
  return context;
}

veer_sim::Simulator& load_stack(const StackFiles& files, Container& container,
                                const SpecSettings& settings) {
  veer_sim::Simulator* simulator = nullptr;
  for (const auto& c : stack_components(files)) {
    Component& loaded = container.load(scenario_spec(c, files, settings));
    if (c.plugin == kSimulatorClass) {
      if (simulator != nullptr) throw ConfigError(c.file, c.line, "plugin", "a second simulator");
      simulator = dynamic_cast<veer_sim::Simulator*>(&loaded);
    }
  }
  container.check_wildcard_parameters();
  if (simulator == nullptr) {
    throw ConfigError(files.stack, 0, "", "the stack has no veer_sim::Simulator component");
  }
  return *simulator;
}

geometry_msgs::msg::PoseStamped goal_message(const sim::Goal& g, const std::string& frame) {
  geometry_msgs::msg::PoseStamped goal;
  goal.header().frame_id(frame);
  goal.pose().position().x(g.x);
  goal.pose().position().y(g.y);
  // A heading only when the world checks one; all zeros means any heading will do.
  if (g.yaw && g.yaw_tolerance) {
    goal.pose().orientation().z(std::sin(0.5 * *g.yaw));
    goal.pose().orientation().w(std::cos(0.5 * *g.yaw));
  }
  return goal;
}

TrajectoryRecorder::TrajectoryRecorder(const veer_sim::Simulator& simulator, size_t index,
                                       const TransformBuffer& tf, double record_hz)
    : simulator_(simulator),
      index_(index),
      tf_(tf),
      period_ns_(static_cast<int64_t>(std::llround(1e9 / record_hz))) {}

void TrajectoryRecorder::record() {
  const sim::Simulation& s = simulator_.simulation(index_);
  const sim::Pose2D& truth = s.ground_truth();
  Row r{s.time(), truth.x, truth.y, truth.yaw, 0, 0, 0, simulator_.received_v(index_),
        simulator_.received_w(index_), s.robot().v(), s.robot().w(), false};
  // The stack's estimate: map -> base_link from tf when something publishes map -> odom,
  // else the odometry from the start pose.
  std::string why;
  const std::string& map = simulator_.map_frame();
  const std::string& base = simulator_.base_frame();
  if (tf_.can_transform(map, base, Time{0}, &why)) {
    const auto t = tf_.lookup(map, base, Time{0});
    r.x_est = t.transform.translation().x();
    r.y_est = t.transform.translation().y();
    r.yaw_est = veer::yaw_of(t.transform);
    r.from_tf = true;
    estimate_from_tf_ = true;
  } else {
    const sim::Pose2D& odo = s.odometry().pose();
    const sim::Pose2D& start = s.world().start;
    const double c = std::cos(start.yaw), sn = std::sin(start.yaw);
    r.x_est = start.x + c * odo.x - sn * odo.y;
    r.y_est = start.y + sn * odo.x + c * odo.y;
    r.yaw_est = std::remainder(start.yaw + odo.yaw, 2.0 * M_PI);
  }
  rows_.push_back(r);
}

void TrajectoryRecorder::record_if_due() {
  const int64_t now = simulator_.simulation(index_).time_ns();
  if (now < next_ns_) return;
  record();
  while (next_ns_ <= now) next_ns_ += period_ns_;
}

void TrajectoryRecorder::finish() {
  if (rows_.empty() || rows_.back().t < simulator_.simulation(index_).time()) record();
}

std::string trajectory_csv(const std::vector<Row>& rows) {
  std::string out = "t,x,y,yaw,x_est,y_est,yaw_est,v_cmd,w_cmd,v,w\n";
  char line[512];
  for (const Row& r : rows) {
    std::snprintf(line, sizeof(line), "%.3f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n",
                  r.t, r.x, r.y, r.yaw, r.x_est, r.y_est, r.yaw_est, r.v_cmd, r.w_cmd, r.v, r.w);
    out += line;
  }
  return out;
}

json collision_json(const sim::Simulation& s, const sim::World& world) {
  const auto& c = s.collision_contact();
  if (!c) return nullptr;
  const sim::Pose2D& p = s.ground_truth();
  const double v = s.robot().v();
  json out{{"robot_speed_mps", std::abs(v)}, {"t", s.outcome_time()}};
  const bool mover = c->moving && c->index < static_cast<int>(world.dynamic_obstacles.size());
  out["with"] = mover ? "moving" : (c->moving ? "robot" : "static");
  out["index"] = c->index;
  if (mover) {
    // How fast the robot drove towards the mover: its velocity along the line to the
    // mover's centre (the planner's fault when clearly positive; a mover that ran into a
    // robot standing or backing away is not).
    const Eigen::Vector2d centre =
        sim::dynamic_obstacle_center(world.dynamic_obstacles[c->index], s.outcome_time());
    Eigen::Vector2d to(centre.x() - p.x, centre.y() - p.y);
    const double n = to.norm();
    const double along = n > 0.0 ? v * (std::cos(p.yaw) * to.x() + std::sin(p.yaw) * to.y()) / n : 0.0;
    out["approach_speed_mps"] = along;
  } else {
    out["approach_speed_mps"] = std::abs(v);
  }
  return out;
}

json outcome_json(const sim::Simulation& s, const sim::World& world) {
  json result;
  result["outcome"] = sim::to_string(s.finished() ? s.outcome() : Outcome::Aborted);
  result["reason"] = s.outcome_reason();
  result["time_to_goal_s"] =
      s.outcome() == Outcome::Succeeded ? json(s.outcome_time()) : json(nullptr);
  result["path_length_m"] = s.path_length();
  result["min_clearance_m"] = s.min_clearance();
  result["collisions"] = s.collisions();
  result["mean_speed_mps"] = s.mean_speed();
  result["max_speed_mps"] = s.max_speed();
  result["barn_score"] = optional_json(sim::barn_score(world, s.outcome(), s.outcome_time()));
  result["sim_time_s"] = s.time();
  result["collision"] = collision_json(s, world);
  return result;
}

// Localization error of the rows whose estimate came from tf: RMS and max of the position
// and heading errors; for a kidnapped robot, how long after the teleport the error fell under
// kRecoveredXy and kRecoveredYaw for good.
void localization_json(const std::vector<Row>& rows, const std::optional<double>& kidnap_t,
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

json optional_json(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw Error("cannot write " + path);
}

Memory process_memory() {
  std::ifstream in("/proc/self/status");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  return Memory{status_kb(text, "VmRSS:"), status_kb(text, "VmHWM:")};
}

double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace veer::cli
