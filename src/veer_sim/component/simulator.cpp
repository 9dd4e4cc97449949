#include "simulator.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "veer_runtime/error.hpp"
#include "veer_sim/motion.hpp"
#include "veer_sim/world_loader.hpp"

namespace veer_sim {
namespace {

using veer::FloatingPointRange;
using veer::IntegerRange;
using veer::sim::Outcome;
using veer::sim::Pose2D;

constexpr double kPi = 3.14159265358979323846;
constexpr double kBig = 1e6;

void set_yaw(geometry_msgs::msg::Quaternion& q, double yaw) {
  q.x(0.0);
  q.y(0.0);
  q.z(std::sin(0.5 * yaw));
  q.w(std::cos(0.5 * yaw));
}

veer::StampedTransform planar_transform(veer::Time t, const std::string& parent,
                                        const std::string& child, double x, double y, double z,
                                        double yaw) {
  veer::StampedTransform tf;
  tf.stamp = t;
  tf.parent_frame = parent;
  tf.child_frame = child;
  tf.transform = Eigen::Translation3d(x, y, z) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  return tf;
}

void fill_odometry(nav_msgs::msg::Odometry& m, veer::Time t, const std::string& frame,
                   const std::string& child, const Pose2D& pose, double v, double w) {
  veer::set_header(m.header(), t, frame);
  m.child_frame_id(child);
  m.pose().pose().position().x(pose.x);
  m.pose().pose().position().y(pose.y);
  m.pose().pose().position().z(0.0);
  set_yaw(m.pose().pose().orientation(), pose.yaw);
  m.twist().twist().linear().x(v);
  m.twist().twist().angular().z(w);
}

uint8_t status_code(Outcome o) {
  switch (o) {
    case Outcome::Running: return veer_msgs::msg::SimulationStatus_Constants::RUNNING;
    case Outcome::Succeeded: return veer_msgs::msg::SimulationStatus_Constants::SUCCEEDED;
    case Outcome::Collided: return veer_msgs::msg::SimulationStatus_Constants::COLLIDED;
    case Outcome::TimedOut: return veer_msgs::msg::SimulationStatus_Constants::TIMED_OUT;
    case Outcome::Aborted: return veer_msgs::msg::SimulationStatus_Constants::ABORTED;
  }
  return veer_msgs::msg::SimulationStatus_Constants::RUNNING;
}

}  // namespace

Simulator::Simulator(const veer::ComponentOptions& options) : veer::Component(options) {
  declare_parameters();
  veer::sim::World world;
  try {
    world = veer::sim::load_world(world_file_);
  } catch (const veer::sim::WorldError& e) {
    throw veer::ConfigError(e.file(), e.line(), e.key(), e.reason());
  }
  fleet_ = !world.robots.empty();
  const size_t n = fleet_ ? world.robots.size() : 1;
  robots_.resize(n);
  try {
    for (size_t i = 0; i < n; ++i) {
      Robot& r = robots_[i];
      if (fleet_) {
        r.name = world.robots[i].name;
        r.prefix = r.name + "/";
        // Each robot its own seed streams, so that one robot's noise is not another's.
        veer::sim::SimulationConfig c = config_;
        c.seed = config_.seed + i;
        r.sim = std::make_unique<veer::sim::Simulation>(world.for_robot(i), c);
      } else {
        r.sim = std::make_unique<veer::sim::Simulation>(world, config_);
      }
    }
  } catch (const std::invalid_argument& e) {
    throw veer::ConfigError(node().fqn() + ": " + e.what());
  }
  share_footprints();

  // The simulator is the clock of the run.
  auto time_source = node().context().time_source();
  time_source->set_active(true);
  time_source->set_sim_time(veer::Time{0});

  clock_pub_ = node().create_publisher<rosgraph_msgs::msg::Clock>("/clock", veer::qos::clock());
  for (size_t i = 0; i < n; ++i) create_endpoints(robots_[i]);

  const auto& w = robots_.front().sim->world();
  VEER_INFO(node().logger(), "world '" << w.name << "' from " << world_file_ << ": "
                                       << w.obstacles.size() << " obstacles, "
                                       << w.dynamic_obstacles.size() << " moving, "
                                       << (fleet_ ? std::to_string(n) + " robots"
                                                  : "goal (" + std::to_string(w.goal.x) + ", " +
                                                        std::to_string(w.goal.y) + ")")
                                       << ", " << (lockstep_ ? "lockstep" : "real time"));

  publish_clock();
  for (auto& r : robots_) {
    if (publish_map_) publish_map(r);
    publish_static_transforms(r);
    publish_due(r, r.sim->poll_due());
    publish_obstacles(r);
    publish_status(r);
  }

  if (!lockstep_) {
    const double period_s = 1.0 / (config_.physics_rate_hz * real_time_factor_);
    wall_start_ = veer::Clock::steady_now();
    wall_timer_ = node().create_wall_timer(veer::Duration::from_seconds(period_s), [this] {
      on_wall_tick();
    });
  }
}

void Simulator::create_endpoints(Robot& r) {
  auto& n = node();
  const std::string& p = r.prefix;
  Robot* rp = &r;  // robots_ is sized once, before any endpoint exists.
  r.odom_pub = n.create_publisher<nav_msgs::msg::Odometry>(p + "odom", veer::qos::default_profile());
  r.truth_pub = n.create_publisher<nav_msgs::msg::Odometry>(p + "sim/ground_truth",
                                                            veer::qos::default_profile());
  r.scan_pub = n.create_publisher<sensor_msgs::msg::LaserScan>(p + "scan", veer::qos::sensor_data());
  r.obstacles_pub = n.create_publisher<visualization_msgs::msg::MarkerArray>(
      p + "sim/obstacles", veer::qos::default_profile());
  r.moving_pub = n.create_publisher<veer_msgs::msg::MovingObstacleArray>(
      p + "sim/moving_obstacles", veer::qos::sensor_data());
  r.status_pub = n.create_publisher<veer_msgs::msg::SimulationStatus>(
      p + "sim/status", veer::QoS{}.transient_local().keep_last(1));
  // Outside a fleet /tf and /tf_static; in one, each robot's own tree on NAME/tf, as Nav2's
  // namespaced robots remap them.
  r.tf = fleet_ ? std::make_unique<veer::TransformBroadcaster>(n, p + "tf")
                : std::make_unique<veer::TransformBroadcaster>(n);
  r.tf_static = fleet_ ? std::make_unique<veer::StaticTransformBroadcaster>(n, p + "tf_static")
                       : std::make_unique<veer::StaticTransformBroadcaster>(n);
  if (stamped_) {
    r.cmd_stamped_sub = n.create_subscription<geometry_msgs::msg::TwistStamped>(
        p + "cmd_vel", veer::qos::default_profile(),
        [this, rp](const geometry_msgs::msg::TwistStamped& m) {
          on_command(*rp, m.twist().linear().x(), m.twist().angular().z());
        });
  } else {
    r.cmd_sub = n.create_subscription<geometry_msgs::msg::Twist>(
        p + "cmd_vel", veer::qos::default_profile(), [this, rp](const geometry_msgs::msg::Twist& m) {
          on_command(*rp, m.linear().x(), m.angular().z());
        });
  }
  r.nav_status_sub = n.create_subscription<veer_msgs::msg::NavigationStatus>(
      p + "navigation/status", veer::qos::default_profile(),
      [this, rp](const veer_msgs::msg::NavigationStatus& m) { on_navigation_status(*rp, m); });
  r.teleport_sub = n.create_subscription<geometry_msgs::msg::PoseStamped>(
      p + "sim/teleport", veer::qos::default_profile(),
      [this, rp](const geometry_msgs::msg::PoseStamped& m) { on_teleport(*rp, m); });
  if (publish_map_) {
    r.map_pub = n.create_publisher<nav_msgs::msg::OccupancyGrid>(p + "map", veer::qos::map());
  }
}

void Simulator::share_footprints() {
  if (!fleet_) return;
  for (size_t i = 0; i < robots_.size(); ++i) {
    std::vector<veer::sim::Polygon> others;
    std::vector<std::string> names;
    for (size_t j = 0; j < robots_.size(); ++j) {
      if (j == i) continue;
      others.push_back(robots_[j].sim->robot().footprint());
      names.push_back(robots_[j].name);
    }
    robots_[i].sim->set_other_robots(std::move(others), std::move(names));
  }
}

void Simulator::on_navigation_status(Robot& r, const veer_msgs::msg::NavigationStatus& m) {
  namespace C = veer_msgs::msg::NavigationStatus_Constants;
  if (m.state() == C::REJECTED) {
    // A refused goal ends the run only when it is the world's own goal.
    const auto& g = r.sim->world().goal;
    const auto& q = m.goal().pose().position();
    if (!(std::hypot(q.x() - g.x, q.y() - g.y) <= g.xy_tolerance)) return;
    r.sim->abort("the navigator refused the world's goal: " + m.reason());
    publish_status(r);
    return;
  }
  if (m.state() != C::ABORTED) return;
  r.sim->abort(m.reason().empty() ? "the navigator aborted" : "the navigator aborted: " + m.reason());
  publish_status(r);
}

void Simulator::declare_parameters() {
  auto& p = node().parameters();
  const auto positive = [](double hi) { return FloatingPointRange{1e-9, hi}; };
  const auto non_negative = [](double hi) { return FloatingPointRange{0.0, hi}; };

  world_file_ = p.declare<std::string>("world_file", "", "World file to load (world-format.md).");
  if (world_file_.empty()) {
    throw veer::ConfigError(node().fqn() + ": parameter 'world_file' is required (a world YAML)");
  }
  lockstep_ = p.declare<bool>("lockstep", false,
                              "Step only when the scenario runner says so (no timer of its own).");
  real_time_factor_ = p.declare<double>("real_time_factor", 1.0,
                                        "Sim seconds per wall second without lockstep.",
                                        FloatingPointRange{0.01, 100.0});
  config_.physics_rate_hz = p.declare<double>("physics_rate_hz", 100.0,
                                              "Physics steps per sim second.",
                                              FloatingPointRange{1.0, 10000.0});
  config_.seed = static_cast<uint64_t>(p.declare<int64_t>(
      "seed", 0, "Seed of the laser and odometry noise.", IntegerRange{0, INT64_MAX}));
  fake_localization_ = p.declare<bool>(
      "fake_localization", false,
      "Publish map -> odom so that map -> base_link is the ground truth (no SLAM or AMCL).");
  map_frame_ = p.declare<std::string>("map_frame", "map", "The world's frame.");
  odom_frame_ = p.declare<std::string>("odom_frame", "odom", "The odometry frame.");
  base_frame_ = p.declare<std::string>("base_frame", "base_link", "The robot's frame.");
  laser_frame_ = p.declare<std::string>("laser_frame", "laser", "The laser's frame.");
  stamped_ = p.declare<bool>("cmd_vel_stamped", false, "Read cmd_vel as TwistStamped instead of Twist.");
  obstacles_period_s_ = 1.0 / p.declare<double>("obstacles_rate_hz", 2.0,
                                                 "Rate of sim/obstacles markers.", positive(100.0));
  publish_map_ = p.declare<bool>(
      "publish_map", false,
      "Publish the static obstacles and walls on map, as a map server would (no moving ones).");
  map_resolution_ = p.declare<double>("map_resolution", 0.05, "Cell size of that map (m).",
                                      FloatingPointRange{0.005, 10.0});

  // The robot: footprint and limits (defaults: the paper's robot).
  auto& r = config_.robot;
  const auto paper = veer::sim::RobotConfig::paper();
  const auto& paper_poly = std::get<veer::sim::Polygon>(paper.footprint).points;
  std::vector<double> paper_flat;
  for (const auto& pt : paper_poly) {
    paper_flat.push_back(pt.x());
    paper_flat.push_back(pt.y());
  }
  const auto flat = p.declare<std::vector<double>>(
      "robot.footprint", paper_flat,
      "Footprint polygon in base_link as [x0, y0, x1, y1, ...] (at least 3 points).");
  const double radius = p.declare<double>(
      "robot.radius", 0.0, "When positive, a round footprint of this radius (m) instead.",
      non_negative(10.0));
  if (radius > 0.0) {
    r.footprint = veer::sim::Circle{{0.0, 0.0}, radius};
  } else {
    if (flat.size() % 2 != 0 || flat.size() < 6) {
      throw veer::ConfigError(node().fqn() + ": 'robot.footprint' needs an even number of values "
                              "for at least 3 points, got " + std::to_string(flat.size()));
    }
    veer::sim::Polygon poly;
    for (size_t i = 0; i < flat.size(); i += 2) poly.points.emplace_back(flat[i], flat[i + 1]);
    r.footprint = poly;
  }
  r.max_v = p.declare<double>("robot.max_v", paper.max_v, "Top forward speed (m/s).", positive(kBig));
  r.min_v = p.declare<double>("robot.min_v", paper.min_v, "Top reverse speed, <= 0 (m/s).",
                              FloatingPointRange{-kBig, 0.0});
  r.max_w = p.declare<double>("robot.max_w", paper.max_w, "Top turn rate (rad/s).", positive(kBig));
  r.max_acc_v = p.declare<double>("robot.max_acc_v", paper.max_acc_v,
                                  "Largest rise in |v| (m/s^2).", positive(kBig));
  r.max_dec_v = p.declare<double>("robot.max_dec_v", paper.max_dec_v,
                                  "Largest fall in |v|, braking (m/s^2).", positive(kBig));
  r.max_acc_w = p.declare<double>("robot.max_acc_w", paper.max_acc_w,
                                  "Largest change in w (rad/s^2).", positive(kBig));
  r.cmd_timeout_s = p.declare<double>("robot.cmd_timeout_s", 0.5,
                                      "Without a command for this long the base brakes (s).",
                                      positive(60.0));

  // The laser (defaults: the SICK NAV245).
  auto& l = config_.laser;
  const auto nav = veer::sim::LaserConfig::sick_nav245();
  l.angle_min = p.declare<double>("laser.angle_min", nav.angle_min, "First beam (rad).",
                                  FloatingPointRange{-2 * kPi, 2 * kPi});
  l.angle_max = p.declare<double>("laser.angle_max", nav.angle_max, "Last beam (rad).",
                                  FloatingPointRange{-2 * kPi, 2 * kPi});
  l.beams = static_cast<int>(p.declare<int64_t>("laser.beams", nav.beams, "Beams per scan.",
                                                IntegerRange{1, 100000}));
  l.range_min = p.declare<double>("laser.range_min", nav.range_min, "Nearest range (m).",
                                  non_negative(kBig));
  l.range_max = p.declare<double>("laser.range_max", nav.range_max, "Farthest range (m).",
                                  positive(kBig));
  l.rate_hz = p.declare<double>("laser.rate_hz", nav.rate_hz, "Scans per second.", positive(1000.0));
  l.noise_stddev = p.declare<double>("laser.noise_stddev", nav.noise_stddev,
                                     "Gaussian range noise, one sigma (m).", non_negative(10.0));
  l.dropout_probability = p.declare<double>("laser.dropout_probability", 0.0,
                                            "Chance that a beam returns nothing (NaN).",
                                            FloatingPointRange{0.0, 1.0});
  const double lx = p.declare<double>("laser.x", 0.0, "Laser mount in base_link, x (m).",
                                      FloatingPointRange{-10.0, 10.0});
  const double ly = p.declare<double>("laser.y", 0.0, "Laser mount in base_link, y (m).",
                                      FloatingPointRange{-10.0, 10.0});
  laser_z_ = p.declare<double>("laser.z", 0.2, "Laser height above base_link (m), for tf only.",
                               FloatingPointRange{-10.0, 10.0});
  const double lyaw = p.declare<double>("laser.yaw", 0.0, "Laser mount yaw (rad).",
                                        FloatingPointRange{-2 * kPi, 2 * kPi});
  l.mount = Eigen::Vector3d(lx, ly, lyaw);

  // Odometry.
  config_.odometry_rate_hz = p.declare<double>("odometry.rate_hz", 50.0,
                                               "odom messages per second.", positive(10000.0));
  config_.odometry.v_stddev_per_mps = p.declare<double>(
      "odometry.v_noise", 0.0, "Gaussian noise on v, stddev per m/s of speed.", non_negative(1.0));
  config_.odometry.w_stddev_per_radps = p.declare<double>(
      "odometry.w_noise", 0.0, "Gaussian noise on w, stddev per rad/s.", non_negative(1.0));
  config_.odometry.slip_fraction = p.declare<double>(
      "odometry.slip", 0.0, "Systematic under-reading of translation, e.g. 0.02.",
      FloatingPointRange{0.0, 0.99});
}

void Simulator::on_command(Robot& r, double v, double w) {
  if (!std::isfinite(v) || !std::isfinite(w)) {
    VEER_WARN(node().logger(), r.prefix << "cmd_vel: ignoring a non-finite command (v " << v
                                        << ", w " << w << ")");
    return;
  }
  r.received_v = v;
  r.received_w = w;
  r.sim->set_command(v, w);
}

void Simulator::on_teleport(Robot& r, const geometry_msgs::msg::PoseStamped& m) {
  const std::string& frame = m.header().frame_id();
  if (!frame.empty() && frame != map_frame_) {
    VEER_WARN(node().logger(), r.prefix << "sim/teleport: refused: the pose is in frame '"
                                        << frame << "', expected '" << map_frame_ << "'");
    return;
  }
  const auto& q = m.pose().orientation();
  const double yaw =
      std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
  teleport(r, Pose2D{m.pose().position().x(), m.pose().position().y(), yaw}, nullptr);
}

bool Simulator::teleport(const Pose2D& pose, std::string* why) {
  return teleport(robots_.front(), pose, why);
}

bool Simulator::teleport(Robot& r, const Pose2D& pose, std::string* why) {
  std::string reason;
  if (!r.sim->teleport(pose, &reason)) {
    VEER_WARN(node().logger(), r.prefix << "sim/teleport: refused: " << reason);
    if (why) *why = reason;
    return false;
  }
  VEER_INFO(node().logger(), r.prefix << "sim/teleport: the robot was kidnapped to (" << pose.x
                                      << ", " << pose.y << ", yaw " << pose.yaw << ") at "
                                      << r.sim->time() << " s; odometry does not know");
  share_footprints();
  if (why) why->clear();
  publish_status(r);
  return true;
}

bool Simulator::set_goal(size_t i, const veer::sim::Goal& goal, double time_limit_s,
                         std::string* why) {
  Robot& r = robots_.at(i);
  std::string reason;
  if (!r.sim->set_goal(goal, time_limit_s, &reason)) {
    if (why) *why = reason;
    return false;
  }
  r.last_outcome = r.sim->outcome();
  publish_status(r);
  if (why) why->clear();
  return true;
}

bool Simulator::recover(size_t i, const Pose2D& pose, std::string* why) {
  Robot& r = robots_.at(i);
  if (!r.sim->recover(pose, why)) return false;
  r.last_outcome = r.sim->outcome();
  share_footprints();
  publish_status(r);
  return true;
}

bool Simulator::running() const {
  for (const auto& r : robots_) {
    if (!r.sim->finished()) return true;
  }
  return false;
}

bool Simulator::step() {
  if (!running()) return false;
  ++steps_;
  time_ns_ = steps_ * robots_.front().sim->step_ns();
  // Every robot moves first, then each is checked against the others where they are now.
  for (auto& r : robots_) r.sim->advance();
  if (fleet_) {
    share_footprints();
  } else {
    robots_.front().sim->set_other_robots({}, {});
  }
  node().context().time_source()->set_sim_time(veer::Time{time_ns_});
  publish_clock();
  for (auto& r : robots_) {
    const bool was_running = r.last_outcome == Outcome::Running;
    if (!was_running && r.sim->finished()) continue;  // A finished robot stands and is quiet.
    publish_step(r, r.sim->poll_due());
  }
  return running();
}

void Simulator::go_on() {
  ++steps_;
  time_ns_ = steps_ * robots_.front().sim->step_ns();
  node().context().time_source()->set_sim_time(veer::Time{time_ns_});
  publish_clock();
  for (auto& r : robots_) publish_step(r, r.sim->go_on(time_ns_));
}

void Simulator::publish_step(Robot& r, const veer::sim::StepEvents& events) {
  publish_due(r, events);
  const double t = r.sim->time();
  if (t + 1e-9 >= r.next_obstacles_t) publish_obstacles(r);
  if (r.sim->outcome() != r.last_outcome || t + 1e-9 >= r.next_status_t) publish_status(r);
}

void Simulator::on_wall_tick() {
  // Catch up with the wall clock, a few steps at most, so that a stall does not turn into a
  // burst of steps. Once every run has its outcome, time and the world go on (go_on), so that
  // the stack on sim time sees the end too and ends its goal; from the next tick on, so that whatever runs
  // on this executor sees the world as the run ended first (a realtime `veer scenario run`).
  const double elapsed = (veer::Clock::steady_now() - wall_start_).seconds() * real_time_factor_;
  const auto target = static_cast<int64_t>(elapsed * config_.physics_rate_hz);
  for (int i = 0; i < 10 && wall_steps_ < target; ++i, ++wall_steps_) {
    if (!running()) {
      go_on();
    } else if (!step()) {
      ++wall_steps_;
      return;
    }
  }
  if (wall_steps_ < target) wall_steps_ = target;  // Give up on the backlog.
}

void Simulator::publish_due(Robot& r, const veer::sim::StepEvents& events) {
  if (events.odometry) publish_odometry(r);
  if (events.scan) {
    publish_scan(r);
    publish_moving_obstacles(r);
  }
}

// The moving obstacles as they truly are, with each scan: every one's centre and velocity
// (a central difference of its motion over 10 ms) in the map frame, and the radius of the
// disc that holds it, and its true path over the next 8 s. What a perfect tracker and an
// oracle of the movers' intentions would report (docs/simulator.md); the
// controller can take it instead of its own (docs/dwa.md, moving_obstacles_topic).
// How far and how finely sim/moving_obstacles gives each mover's future: 8 s at 0.05 s.
constexpr double kFuturePathDt = 0.05;
constexpr int kFuturePathSteps = 160;

void Simulator::publish_moving_obstacles(Robot& r) {
  const double t = r.sim->time();
  veer_msgs::msg::MovingObstacleArray array;
  veer::set_header(array.header(), veer::Time{r.sim->time_ns()}, map_frame_);
  const auto& movers = r.sim->world().dynamic_obstacles;
  for (size_t i = 0; i < movers.size(); ++i) {
    const auto& o = movers[i];
    constexpr double h = 0.005;
    const Eigen::Vector2d c = veer::sim::dynamic_obstacle_center(o, t);
    const Eigen::Vector2d v = (veer::sim::dynamic_obstacle_center(o, t + h) -
                               veer::sim::dynamic_obstacle_center(o, std::max(0.0, t - h))) /
                              (t + h - std::max(0.0, t - h));
    veer_msgs::msg::MovingObstacle m;
    m.id(static_cast<uint32_t>(i));
    m.position().x(c.x());
    m.position().y(c.y());
    m.velocity().x(v.x());
    m.velocity().y(v.y());
    m.radius(o.shape == veer::sim::DynamicObstacle::Shape::Circle
                 ? o.radius
                 : 0.5 * std::hypot(o.width, o.height));
    m.hits(1);
    // Its true future, for the oracle runs (the controller's moving_obstacles_topic).
    m.path_dt(kFuturePathDt);
    for (int k = 1; k <= kFuturePathSteps; ++k) {
      const Eigen::Vector2d f = veer::sim::dynamic_obstacle_center(o, t + k * kFuturePathDt);
      geometry_msgs::msg::Point q;
      q.x(f.x());
      q.y(f.y());
      m.path().push_back(q);
    }
    array.obstacles().push_back(m);
  }
  r.moving_pub->publish(array);
}

void Simulator::publish_clock() {
  rosgraph_msgs::msg::Clock m;
  const veer::Time t{time_ns_};
  m.clock().sec(t.sec());
  m.clock().nanosec(t.nanosec());
  clock_pub_->publish(m);
}

void Simulator::publish_odometry(Robot& r) {
  const veer::Time t{r.sim->time_ns()};
  const auto& odo = r.sim->odometry();
  nav_msgs::msg::Odometry m;
  fill_odometry(m, t, odom_frame_, base_frame_, odo.pose(), odo.v(), odo.w());
  // A diagonal covariance from the noise model: small but never zero, as robot bases report.
  auto pose_cov = m.pose().covariance();
  auto twist_cov = m.twist().covariance();
  const auto& noise = config_.odometry;
  const double sv = std::max(1e-3, noise.v_stddev_per_mps * std::abs(odo.v()));
  const double sw = std::max(1e-3, noise.w_stddev_per_radps * std::abs(odo.w()));
  for (int i : {0, 7, 14, 21, 28, 35}) pose_cov[i] = 1e-3;
  for (int i : {0, 7, 14, 21, 28, 35}) twist_cov[i] = 1e-3;
  twist_cov[0] = sv * sv;
  twist_cov[35] = sw * sw;
  m.pose().covariance(pose_cov);
  m.twist().covariance(twist_cov);
  r.odom_pub->publish(m);

  std::vector<veer::StampedTransform> tfs;
  tfs.push_back(planar_transform(t, odom_frame_, base_frame_, odo.pose().x, odo.pose().y, 0.0,
                                 odo.pose().yaw));
  const Pose2D& truth = r.sim->ground_truth();
  if (fake_localization_) {
    // map -> odom = map -> base_link (truth) * (odom -> base_link)^-1.
    const Eigen::Isometry3d map_base =
        planar_transform(t, "", "", truth.x, truth.y, 0.0, truth.yaw).transform;
    veer::StampedTransform map_odom;
    map_odom.stamp = t;
    map_odom.parent_frame = map_frame_;
    map_odom.child_frame = odom_frame_;
    map_odom.transform = map_base * tfs.front().transform.inverse();
    tfs.push_back(map_odom);
  }
  r.tf->send(tfs);

  nav_msgs::msg::Odometry gt;
  fill_odometry(gt, t, map_frame_, base_frame_, truth, r.sim->robot().v(), r.sim->robot().w());
  r.truth_pub->publish(gt);
}

void Simulator::publish_scan(Robot& r) {
  const veer::Time t{r.sim->time_ns()};
  const auto scan = r.sim->scan();
  const auto& c = config_.laser;
  sensor_msgs::msg::LaserScan m;
  veer::set_header(m.header(), t, laser_frame_);
  m.angle_min(static_cast<float>(scan.angle_min));
  m.angle_max(static_cast<float>(scan.angle_min + scan.angle_increment * (c.beams - 1)));
  m.angle_increment(static_cast<float>(scan.angle_increment));
  // The simulated laser takes all its beams at once.
  m.time_increment(0.0f);
  m.scan_time(static_cast<float>(1.0 / c.rate_hz));
  m.range_min(static_cast<float>(c.range_min));
  m.range_max(static_cast<float>(c.range_max));
  m.ranges(scan.ranges);
  r.scan_pub->publish(m);
}

void Simulator::publish_static_transforms(Robot& r) {
  const auto& mount = config_.laser.mount;
  r.tf_static->send(planar_transform(veer::Time{0}, base_frame_, laser_frame_, mount.x(), mount.y(),
                                    laser_z_, mount.z()));
}

void Simulator::publish_obstacles(Robot& r) {
  r.next_obstacles_t = r.sim->time() + obstacles_period_s_;
  using visualization_msgs::msg::Marker;
  namespace K = visualization_msgs::msg::Marker_Constants;
  const veer::Time t{r.sim->time_ns()};
  visualization_msgs::msg::MarkerArray array;
  int id = 0;
  auto add_shape = [&](const veer::sim::Shape& shape, const std::string& ns, float r, float g,
                       float b) {
    Marker m;
    veer::set_header(m.header(), t, map_frame_);
    m.ns(ns);
    m.id(id++);
    m.action(K::ADD);
    m.pose().orientation().w(1.0);
    m.color().r(r);
    m.color().g(g);
    m.color().b(b);
    m.color().a(0.9f);
    if (const auto* c = std::get_if<veer::sim::Circle>(&shape)) {
      m.type(K::CYLINDER);
      m.pose().position().x(c->center.x());
      m.pose().position().y(c->center.y());
      m.pose().position().z(0.25);
      m.scale().x(2.0 * c->radius);
      m.scale().y(2.0 * c->radius);
      m.scale().z(0.5);
    } else {
      m.type(K::LINE_STRIP);
      m.scale().x(0.03);
      const auto& pts = std::get<veer::sim::Polygon>(shape).points;
      std::vector<geometry_msgs::msg::Point> line;
      for (size_t i = 0; i <= pts.size(); ++i) {
        geometry_msgs::msg::Point q;
        q.x(pts[i % pts.size()].x());
        q.y(pts[i % pts.size()].y());
        line.push_back(q);
      }
      m.points(line);
    }
    array.markers().push_back(m);
  };
  for (const auto& s : r.sim->index().static_shapes()) add_shape(s, "static", 0.5f, 0.5f, 0.5f);
  for (const auto& s : r.sim->index().moving_shapes()) add_shape(s, "moving", 0.9f, 0.4f, 0.1f);
  r.obstacles_pub->publish(array);
}

void Simulator::publish_map(Robot& r) {
  // The world's bounds, or the box of its shapes, start and goal with a margin.
  const auto& w = r.sim->world();
  veer::sim::Bounds b;
  if (w.bounds) {
    b = *w.bounds;
  } else {
    b = {std::min(w.start.x, w.goal.x), std::min(w.start.y, w.goal.y),
         std::max(w.start.x, w.goal.x), std::max(w.start.y, w.goal.y)};
    for (const auto& s : r.sim->index().static_shapes()) {
      const auto sb = veer::sim::bounding_box(s);
      b = {std::min(b.xmin, sb.xmin), std::min(b.ymin, sb.ymin), std::max(b.xmax, sb.xmax),
           std::max(b.ymax, sb.ymax)};
    }
    b = {b.xmin - 2.0, b.ymin - 2.0, b.xmax + 2.0, b.ymax + 2.0};
  }
  const double res = map_resolution_;
  const int nx = std::max(1, static_cast<int>(std::ceil((b.xmax - b.xmin) / res)));
  const int ny = std::max(1, static_cast<int>(std::ceil((b.ymax - b.ymin) / res)));
  if (static_cast<int64_t>(nx) * ny > 100'000'000) {
    throw veer::ConfigError(node().fqn() + ": 'map_resolution' " + std::to_string(res) +
                            " makes a map of " + std::to_string(nx) + " x " + std::to_string(ny) +
                            " cells; choose a coarser one");
  }
  // A cell is occupied when a static shape reaches within half a cell of its centre. The
  // margin of a millionth of a cell breaks the tie of an edge on a cell boundary (walls and
  // boxes at round coordinates) the same way on every side: with `<=` alone rounding made the
  // cell beyond such an edge occupied on some sides and not on others, which shifted the map
  // by half a cell against the world (AMCL on it was 2 cm off in x and y).
  const veer::sim::ObstacleIndex statics(r.sim->index().static_shapes(), 0.5);
  std::vector<int8_t> data(static_cast<size_t>(nx) * ny, 0);
  for (int my = 0; my < ny; ++my) {
    for (int mx = 0; mx < nx; ++mx) {
      const Eigen::Vector2d c(b.xmin + (mx + 0.5) * res, b.ymin + (my + 0.5) * res);
      if (statics.clearance(c) < 0.5 * res * (1.0 - 1e-6)) data[static_cast<size_t>(my) * nx + mx] = 100;
    }
  }
  nav_msgs::msg::OccupancyGrid m;
  veer::set_header(m.header(), veer::Time{r.sim->time_ns()}, map_frame_);
  m.info().resolution(static_cast<float>(res));
  m.info().width(static_cast<uint32_t>(nx));
  m.info().height(static_cast<uint32_t>(ny));
  m.info().origin().position().x(b.xmin);
  m.info().origin().position().y(b.ymin);
  m.info().origin().orientation().w(1.0);
  m.data(data);
  r.map_pub->publish(m);
}

void Simulator::publish_status(Robot& r) {
  r.next_status_t = r.sim->time() + 1.0;
  if (r.sim->outcome() != r.last_outcome) {
    if (r.sim->outcome() == Outcome::Succeeded) {
      VEER_INFO(node().logger(), r.prefix << "run ended at " << r.sim->time() << " s: "
                                                 << veer::sim::to_string(r.sim->outcome()) << ": "
                                                 << r.sim->outcome_reason());
    } else {
      VEER_WARN(node().logger(), r.prefix << "run ended at " << r.sim->time() << " s: "
                                                 << veer::sim::to_string(r.sim->outcome()) << ": "
                                                 << r.sim->outcome_reason());
    }
    r.last_outcome = r.sim->outcome();
  }
  veer_msgs::msg::SimulationStatus m;
  veer::set_header(m.header(), veer::Time{r.sim->time_ns()}, map_frame_);
  m.world(r.sim->world().name);
  m.outcome(status_code(r.sim->outcome()));
  m.reason(r.sim->outcome_reason());
  m.distance_to_goal(r.sim->distance_to_goal());
  m.clearance(r.sim->clearance());
  m.min_clearance(r.sim->min_clearance());
  m.path_length(r.sim->path_length());
  r.status_pub->publish(m);
}

}  // namespace veer_sim

VEER_REGISTER_COMPONENT(veer_sim::Simulator)
