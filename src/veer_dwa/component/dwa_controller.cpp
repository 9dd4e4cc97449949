// veer_dwa::DwaController: the paper's DWA as a component. Each control cycle it reads the
// robot's velocity from odometry and its pose from tf, takes the look-ahead point on the
// global plan (or the goal, when no plan came), builds the distance field of the local
// costmap (in-process, from veer_costmap's registry), runs the DWA search and publishes the
// best command.
//
// Within xy_goal_tolerance of a goal that has a heading it turns in place to that heading.
// With use_navigator it takes its goal from the navigator's status and drives only while the
// state is CONTROLLING (a zero command when it leaves it, and when the status goes stale).
//
// Topics:
//   subscribes odom (nav_msgs/Odometry), scan (sensor_msgs/LaserScan, sensor data QoS, only
//              for its age), plan (nav_msgs/Path), goal_pose (geometry_msgs/PoseStamped;
//              without use_navigator), navigation/status (veer_msgs/NavigationStatus; with
//              use_navigator), tf
//   publishes  cmd_vel (geometry_msgs/Twist, or TwistStamped with cmd_vel_stamped),
//              local_plan (nav_msgs/Path, the chosen arc), dwa/trajectories
//              (visualization_msgs/MarkerArray, every trajectories_every_n cycles),
//              dwa/diagnostics (veer_msgs/DwaDiagnostics, every cycle), dwa/tracks
//              (veer_msgs/MovingObstacleArray) and dwa/track_markers (MarkerArray): the moving
//              obstacles tracked from the scans (points on the static map, when one comes on
//              map, are not tracked)
// Parameters: declared in declare_parameters(), one line each.
//
// Lifecycle: a managed node (veer_runtime/lifecycle.hpp; autostart). Only while active does
// it run its control cycle; deactivating it sends a zero command at once.
//
// Safety: no odometry, scan, pose or costmap newer than input_timeout_s means a zero command
// and a stop_reason that says which; a non-finite odometry value is ignored with a warning.
// Odometry is judged by its header stamp as well as by its arrival: odometry that keeps
// coming with a stamp that has not advanced for input_timeout_s (a frozen driver, a stuck
// stamp) or whose stamp is older than input_timeout_s on the node's clock stops the robot
// too. A stamp of zero (a driver that sets none) is timed by its arrival, with one warning;
// so is a stamp more than input_timeout_s ahead of the clock (a warning when that begins).
//
// dwa/diagnostics says what the controller did in its `state` (the navigator reads it,
// veer_navigator/controller_report.hpp): STATE_INPUT_STOP for a stop on a missing, stale or
// invalid input (everything above, before the search), STATE_BLOCKED for a stop with nothing
// admissible (the search's, or the final turn that would touch an obstacle), STATE_EVADING
// for an evasion; stop_reason says why in words, for people.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include <geometry_msgs/msg/pose_stamped.hpp>
#include <nav_msgs/msg/odometry.hpp>
#include <nav_msgs/msg/path.hpp>
#include <sensor_msgs/msg/laser_scan.hpp>
#include <nav_msgs/msg/occupancy_grid.hpp>
#include <veer_msgs/msg/dwa_diagnostics.hpp>
#include <veer_msgs/msg/moving_obstacle_array.hpp>
#include <veer_msgs/msg/navigation_status.hpp>
#include <visualization_msgs/msg/marker_array.hpp>

#include "veer_core/footprint_checker.hpp"
#include "veer_costmap/costmap_registry.hpp"
#include "veer_dwa/dwa.hpp"
#include "veer_dwa/prediction.hpp"
#include "veer_dwa/safety.hpp"
#include "veer_dwa/spacetime.hpp"
#include "veer_dwa/tracker.hpp"
#include "veer_runtime/cmd_vel.hpp"
#include "veer_runtime/component.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/lifecycle.hpp"
#include "veer_runtime/tf.hpp"

namespace veer_dwa {

using veer::FloatingPointRange;
using veer::IntegerRange;

namespace {

constexpr double kPi = 3.14159265358979323846;

geometry_msgs::msg::PoseStamped pose_msg(veer::Time t, const std::string& frame,
                                         const veer::dwa::Pose2& p) {
  geometry_msgs::msg::PoseStamped m;
  veer::set_header(m.header(), t, frame);
  m.pose().position().x(p.x);
  m.pose().position().y(p.y);
  m.pose().orientation().z(std::sin(0.5 * p.yaw));
  m.pose().orientation().w(std::cos(0.5 * p.yaw));
  return m;
}

}  // namespace

class DwaController : public veer::Component {
 public:
  explicit DwaController(const veer::ComponentOptions& options) : veer::Component(options) {
    declare_parameters();
    auto& n = node();
    listener_ = std::make_unique<veer::TransformListener>(n, tf_);
    cmd_ = std::make_unique<veer::CmdVelPublisher>(n, "cmd_vel", stamped_, base_frame_);
    local_plan_pub_ = n.create_publisher<nav_msgs::msg::Path>("local_plan", veer::qos::default_profile());
    markers_pub_ = n.create_publisher<visualization_msgs::msg::MarkerArray>(
        "dwa/trajectories", veer::qos::default_profile());
    diag_pub_ = n.create_publisher<veer_msgs::msg::DwaDiagnostics>("dwa/diagnostics",
                                                                   veer::qos::default_profile());
    odom_sub_ = n.create_subscription<nav_msgs::msg::Odometry>(
        "odom", veer::qos::default_profile(), [this](const nav_msgs::msg::Odometry& m) { on_odom(m); });
    scan_sub_ = n.create_subscription<sensor_msgs::msg::LaserScan>(
        "scan", veer::qos::sensor_data(),
        [this](const sensor_msgs::msg::LaserScan& m) { on_scan(m); });
    map_sub_ = n.create_subscription<nav_msgs::msg::OccupancyGrid>(
        "map", veer::qos::map(), [this](const nav_msgs::msg::OccupancyGrid& m) { on_map(m); });
    tracks_pub_ = n.create_publisher<veer_msgs::msg::MovingObstacleArray>("dwa/tracks",
                                                                          veer::qos::default_profile());
    track_markers_pub_ = n.create_publisher<visualization_msgs::msg::MarkerArray>(
        "dwa/track_markers", veer::qos::default_profile());
    plan_sub_ = n.create_subscription<nav_msgs::msg::Path>(
        "plan", veer::qos::default_profile(), [this](const nav_msgs::msg::Path& m) { on_plan(m); });
    if (!movers_topic_.empty()) {
      movers_sub_ = n.create_subscription<veer_msgs::msg::MovingObstacleArray>(
          movers_topic_, veer::qos::sensor_data(),
          [this](const veer_msgs::msg::MovingObstacleArray& m) { on_movers(m); });
    }
    if (use_navigator_) {
      nav_sub_ = n.create_subscription<veer_msgs::msg::NavigationStatus>(
          "navigation/status", veer::qos::default_profile(),
          [this](const veer_msgs::msg::NavigationStatus& m) { on_navigation_status(m); });
    } else {
      goal_sub_ = n.create_subscription<geometry_msgs::msg::PoseStamped>(
          "goal_pose", veer::qos::default_profile(),
          [this](const geometry_msgs::msg::PoseStamped& m) { on_goal(m); });
    }
    timer_ = n.create_timer(veer::Duration::from_seconds(config_.control_period), [this] { cycle(); });
    veer::LifecycleCallbacks callbacks;
    callbacks.on_deactivate = [this] {
      if (commanded_) send(0.0, 0.0);
      return veer::CallbackReturn::Success;
    };
    lifecycle_ = std::make_unique<veer::Lifecycle>(n, callbacks);
    lifecycle_->start_if_autostart();
  }

  // Shutdown (SIGINT, SIGTERM, unload): a controller that commanded the base leaves it a zero
  // command, so the robot does not coast on the last one until the base's own timeout.
  ~DwaController() override {
    if (!commanded_) return;
    try {
      send(0.0, 0.0);
    } catch (...) {
    }
  }

 private:
  void declare_parameters() {
    auto& p = node().parameters();
    auto& c = config_;
    const auto pos = [](double hi) { return FloatingPointRange{1e-6, hi}; };
    const double rate = p.declare<double>("controller_frequency", 20.0, "Control cycles a second (Hz).",
                                          FloatingPointRange{1.0, 1000.0});
    c.control_period = 1.0 / rate;
    const std::string planner = p.declare<std::string>(
        "planner", "spacetime",
        "The local planner: spacetime (control sequences checked in time against the movers' "
        "predicted paths) or dwa (the paper's DWA, eq. 1-4).");
    if (planner == "spacetime") {
      c.planner = veer::dwa::DwaConfig::Planner::kSpaceTime;
    } else if (planner == "dwa") {
      c.planner = veer::dwa::DwaConfig::Planner::kDwa;
    } else {
      throw veer::ConfigError(node().fqn() + ": parameter 'planner' is '" + planner +
                              "'; it must be 'spacetime' or 'dwa'");
    }
    c.reaction_time = p.declare<double>(
        "reaction_time", 0.0,
        "Eq. 1 brakes this late: the command holds until the next cycle (s; 0 is the paper's eq. 1).",
        FloatingPointRange{0.0, 10.0});
    c.alpha = p.declare<double>("alpha", 0.85, "Weight of the heading term (eq. 4).", FloatingPointRange{0, 100});
    c.beta = p.declare<double>("beta", 0.15, "Weight of the dist term.", FloatingPointRange{0, 100});
    c.gamma = p.declare<double>("gamma", 0.1, "Weight of the velocity term.", FloatingPointRange{0, 100});
    c.delta = p.declare<double>("delta", c.delta,
                                "Space-time planner: weight of the progress towards the plan's point "
                                "prediction_time ahead at top speed.",
                                FloatingPointRange{0, 100});
    c.epsilon = p.declare<double>("epsilon", c.epsilon,
                                  "Space-time planner: weight of the time to the goal.",
                                  FloatingPointRange{0, 100});
    c.clearance_cap = p.declare<double>(
        "clearance_cap", c.clearance_cap,
        "Space-time planner: the clearance term (least room to obstacles and movers) saturates here (m).",
        pos(100));
    c.max_v = p.declare<double>("max_v", 0.6, "Top forward speed (m/s).", pos(100));
    c.min_v = p.declare<double>("min_v", 0.0, "Top reverse speed as a value <= 0 (m/s).",
                                FloatingPointRange{-100, 0});
    c.max_w = p.declare<double>("max_w", 1.0, "Top turn rate (rad/s).", pos(100));
    c.acc_v = p.declare<double>("acc_v", 0.3, "Acceleration limit (m/s^2).", pos(100));
    c.dec_v = p.declare<double>("dec_v", 0.3, "Braking limit, also of eq. 1 (m/s^2).", pos(100));
    c.acc_w = p.declare<double>("acc_w", 1.0, "Angular acceleration limit (rad/s^2).", pos(100));
    c.v_samples = static_cast<int>(p.declare<int64_t>("v_samples", 21, "Samples of v in the window.",
                                                      IntegerRange{1, 1000}));
    c.w_samples = static_cast<int>(p.declare<int64_t>("w_samples", 41, "Samples of w in the window.",
                                                      IntegerRange{1, 1000}));
    c.first_v_samples = static_cast<int>(p.declare<int64_t>(
        "first_v_samples", c.first_v_samples,
        "Space-time planner: samples of v in the window for the sequences' first command.",
        IntegerRange{1, 1000}));
    c.first_w_samples = static_cast<int>(p.declare<int64_t>(
        "first_w_samples", c.first_w_samples,
        "Space-time planner: samples of w in the window for the sequences' first command.",
        IntegerRange{1, 1000}));
    c.second_v_samples = static_cast<int>(p.declare<int64_t>(
        "second_v_samples", c.second_v_samples,
        "Space-time planner: samples of v over [min(min_v, 0), max_v] for the targets after the "
        "commit time.",
        IntegerRange{1, 1000}));
    c.second_w_samples = static_cast<int>(p.declare<int64_t>(
        "second_w_samples", c.second_w_samples,
        "Space-time planner: samples of w over [-max_w, max_w] for the targets after the commit "
        "time.",
        IntegerRange{1, 1000}));
    c.sim_time = p.declare<double>("sim_time", 2.0, "Rollout horizon (s).", pos(60));
    c.sim_dt = p.declare<double>("sim_dt", 0.05, "Rollout step (s).", pos(10));
    c.dist_cap = p.declare<double>("dist_cap", 3.0,
                                   "How far along the curvature dist looks; the term saturates (m).",
                                   pos(100));
    c.prediction_time = p.declare<double>("prediction_time", c.prediction_time,
                                          "How far ahead moving obstacles are predicted: the "
                                          "space-time planner's horizon (s).",
                                          FloatingPointRange{0.0, 60.0});
    c.moving_safety_time = p.declare<double>(
        "moving_safety_time", 1.5,
        "Arcs meeting a predicted mover sooner than this are inadmissible (s).",
        FloatingPointRange{0.0, 60.0});
    c.predict_moving_obstacles =
        p.declare<bool>("predict_moving_obstacles", c.predict_moving_obstacles,
                        "Check the candidates against moving obstacles' predicted positions.");
    c.moving_continuations = p.declare<bool>(
        "moving_continuations", c.moving_continuations,
        "With prediction: an arc is admissible only if holding, braking or speeding up along it "
        "keeps clear of the movers for prediction_time.");
    c.moving_growth = p.declare<double>(
        "moving_growth", c.moving_growth,
        "With prediction: each mover's radius also grows by this times the time ahead (m/s).",
        FloatingPointRange{0.0, 10.0});
    c.moving_growth_cap = p.declare<double>(
        "moving_growth_cap", c.moving_growth_cap,
        "With prediction: the growth stops at this (m).", FloatingPointRange{0.0, 10.0});
    c.moving_buffer = p.declare<double>(
        "moving_buffer", c.moving_buffer,
        "Space-time planner: the room kept from every mover when some sequence can keep it (m).",
        FloatingPointRange{0.0, 10.0});
    c.max_mover_speed = p.declare<double>(
        "max_mover_speed", c.max_mover_speed,
        "A mover reported faster than this is bad input and is dropped (m/s).", pos(1000));
    c.max_mover_radius = p.declare<double>(
        "max_mover_radius", c.max_mover_radius,
        "A mover reported larger than this is bad input and is dropped (m).", pos(1000));
    c.moving_turn_back = p.declare<bool>(
        "moving_turn_back", c.moving_turn_back,
        "With prediction: a mover predicted into a wall or post turns back there the way it "
        "came.");
    c.moving_turn_back_clearance = p.declare<double>(
        "moving_turn_back_clearance", c.moving_turn_back_clearance,
        "With moving_turn_back: how far short of the wall or post a mover turns back (m).",
        FloatingPointRange{0.0, 10.0});
    c.disc_padding = p.declare<double>(
        "disc_padding", c.disc_padding,
        "Added to each disc of the footprint's cover in the arcs' checks: room for the "
        "costmap's cells (m).",
        FloatingPointRange{0.0, 1.0});
    c.moving_margin = p.declare<double>(
        "moving_margin", c.moving_margin,
        "With prediction: added to each mover's radius when arcs are checked against it (m).",
        FloatingPointRange{0.0, 10.0});
    mask_lag_ = p.declare<double>(
        "moving_mask_lag", mask_lag_,
        "With prediction: the costmap cells a mover swept over this long are not static (s).",
        FloatingPointRange{0.0, 10.0});
    mask_margin_ = p.declare<double>(
        "moving_mask_margin", mask_margin_,
        "With prediction: and those within this of its disc (m).", FloatingPointRange{0.0, 10.0});
    lookahead_ = p.declare<double>("lookahead", 1.0, "Look-ahead distance on the global plan (m).",
                                   pos(100));
    xy_tolerance_ = p.declare<double>("xy_goal_tolerance", 0.2, "Stops within this of the goal (m).",
                                      pos(100));
    yaw_tolerance_ = p.declare<double>(
        "yaw_goal_tolerance", 0.15,
        "Then turns to the goal's heading, when it has one, within this (rad).", pos(7));
    use_navigator_ = p.declare<bool>(
        "use_navigator", false,
        "Take the goal from navigation/status and drive only while it says CONTROLLING.");
    navigator_timeout_s_ = p.declare<double>(
        "navigator_timeout_s", 1.0, "With use_navigator: a status older than this stops the robot (s).",
        pos(60));
    input_timeout_s_ = p.declare<double>("input_timeout_s", 0.5,
                                         "Inputs older than this stop the robot (s).", pos(60));
    costmap_name_ = p.declare<std::string>("costmap", "/local_costmap",
                                           "The local costmap component to read in-process.");
    base_frame_ = p.declare<std::string>("robot_base_frame", "base_link", "The robot's frame.");
    markers_every_ = static_cast<int>(p.declare<int64_t>(
        "trajectories_every_n", 5, "Publish dwa/trajectories every N cycles (0: never).",
        IntegerRange{0, 100000}));
    stamped_ = p.declare<bool>("cmd_vel_stamped", false, "Publish TwistStamped on cmd_vel.");
    track_ = p.declare<bool>("track_moving_obstacles", true,
                             "Track moving obstacles from the scans (needed for prediction).");
    movers_topic_ = p.declare<std::string>(
        "moving_obstacles_topic", "",
        "With prediction: take the moving obstacles from this veer_msgs/MovingObstacleArray "
        "topic (an external tracker, or the simulator's sim/moving_obstacles) instead of the "
        "tracker's.");
    tracker_config_.cluster_gap = p.declare<double>("tracker.cluster_gap", 0.15,
                                                    "Gap between beams' points that splits clusters (m).", pos(10));
    tracker_config_.max_cluster_radius = p.declare<double>(
        "tracker.max_cluster_radius", 0.6, "Larger clusters are not tracked (m).", pos(100));
    tracker_config_.gate = p.declare<double>("tracker.gate", 0.6, "Association gate (m).", pos(100));
    tracker_config_.lifetime = p.declare<double>("tracker.lifetime", 1.0,
                                                 "A track unseen this long is dropped (s).", pos(100));
    tracker_config_.blind_lifetime = p.declare<double>(
        "tracker.blind_lifetime", tracker_config_.blind_lifetime,
        "A track predicted inside the laser's blind zone (within its range_min) is kept this long "
        "unseen (s).",
        pos(100));
    tracker_config_.min_radius = p.declare<double>(
        "tracker.min_radius", tracker_config_.min_radius, "No mover is tracked as smaller (m).",
        FloatingPointRange{0.0, 10.0});
    tracker_config_.moving_speed = p.declare<double>(
        "tracker.moving_speed", 0.08, "Slower tracks count as standing (m/s).",
        FloatingPointRange{0.0, 100.0});
    tracker_config_.process_noise = p.declare<double>(
        "tracker.process_noise", tracker_config_.process_noise,
        "White acceleration of the tracks' steady constant-velocity model (m/s^2).", pos(100));
    tracker_config_.maneuver_noise = p.declare<double>(
        "tracker.maneuver_noise", tracker_config_.maneuver_noise,
        "White acceleration of the tracks' manoeuvring model, which follows a start, stop or turn "
        "within a few scans; 0 tracks with the steady model alone (m/s^2).",
        FloatingPointRange{0.0, 100.0});
    tracker_config_.maneuver_rate = p.declare<double>(
        "tracker.maneuver_rate", tracker_config_.maneuver_rate,
        "How often a mover is taken to switch between steady motion and a manoeuvre (1/s).",
        FloatingPointRange{0.0, 100.0});
    tracker_config_.measurement_noise = p.declare<double>(
        "tracker.measurement_noise", tracker_config_.measurement_noise,
        "Standard deviation of a cluster's centroid (m).", pos(100));
    tracker_config_.confirm_hits = static_cast<int>(p.declare<int64_t>(
        "tracker.confirm_hits", 3, "Updates before a track counts.", IntegerRange{1, 1000}));
    tracker_config_.split_merged = p.declare<bool>(
        "tracker.split_merged", tracker_config_.split_merged,
        "Cut a cluster that two confirmed tracks share into one for each.");
    safety_.enabled = p.declare<bool>(
        "safety.enabled", safety_.enabled,
        "The safety layer after the planner: stop a command that cannot be braked before it "
        "touches a scan return or a mover.");
    safety_.time_before_collision = p.declare<double>(
        "safety.time_before_collision", safety_.time_before_collision,
        "The safety layer also slows a command so that contact along its arc held is at least "
        "this far ahead (s; 0: not checked).",
        FloatingPointRange{0.0, 10.0});
    safety_.horizon = p.declare<double>("safety.horizon", safety_.horizon,
                                        "How far ahead the safety layer follows the command (s).", pos(10));
    safety_.padding = p.declare<double>("safety.padding", safety_.padding,
                                        "Added to the footprint in the safety layer's check (m).",
                                        FloatingPointRange{0.0, 1.0});
    safety_.stop_below = p.declare<double>(
        "safety.stop_below", safety_.stop_below,
        "A slow-down factor below this stops the robot instead.", FloatingPointRange{0.0, 1.0});
    try {
      c.validate();
      safety_.validate();
      tracker_ = std::make_unique<veer::dwa::Tracker>(tracker_config_);
    } catch (const std::invalid_argument& e) {
      throw veer::ConfigError(node().fqn() + ": " + e.what());
    }
    if (c.predict_moving_obstacles && !track_) {
      throw veer::ConfigError(node().fqn() +
                              ": 'predict_moving_obstacles' needs 'track_moving_obstacles'");
    }
  }

  void on_map(const nav_msgs::msg::OccupancyGrid& m) {
    const auto& info = m.info();
    // Below 1 mm a cell is no map (as the costmap's check_map says).
    if (!(info.resolution() >= 0.001f) ||
        m.data().size() != static_cast<size_t>(info.width()) * info.height()) {
      warn("map: ignoring a map with a bad resolution (below 1 mm) or size");
      return;
    }
    map_ = m;
    // The map's walls (not its posts) as a distance field, for the movers' turn back.
    std::vector<bool> occupied(m.data().size());
    for (size_t i = 0; i < occupied.size(); ++i) occupied[i] = m.data()[i] >= 65;
    wall_cells_ = veer::dwa::walls_of(occupied, static_cast<int>(info.width()),
                                      static_cast<int>(info.height()), info.resolution(), kWallExtent);
    veer::core::GridGeometry g;
    g.size_x = static_cast<int>(info.width());
    g.size_y = static_cast<int>(info.height());
    g.resolution = info.resolution();
    g.origin = {info.origin().position().x(), info.origin().position().y()};
    wall_field_.update(veer::core::CostmapView(g, m.header().frame_id(), wall_cells_.data()),
                       config_.max_v * config_.prediction_time + 1.0);
    have_walls_ = true;
  }

  // Whether a point of the frame that `to_map` takes to the map's lies on the static map
  // (on_static_map); empty without a transform.
  std::function<bool(const Eigen::Vector2d&)> static_map_test(
      const std::optional<veer::StampedTransform>& to_map) const {
    if (!to_map) return {};
    return [this, tr = *to_map](const Eigen::Vector2d& p) {
      const Eigen::Vector3d q = tr.transform * Eigen::Vector3d(p.x(), p.y(), 0.0);
      return on_static_map({q.x(), q.y()});
    };
  }

  // True when the point (in the map's frame) lies on an occupied cell of the static map, or
  // next to one.
  bool on_static_map(const Eigen::Vector2d& p) const {
    const auto& info = map_->info();
    const double res = info.resolution();
    const double fx = std::floor((p.x() - info.origin().position().x()) / res);
    const double fy = std::floor((p.y() - info.origin().position().y()) / res);
    const int w = static_cast<int>(info.width()), h = static_cast<int>(info.height());
    const int r = std::max(1, static_cast<int>(std::ceil(0.1 / res)));
    // More than r cells off the map (or not a number): no static cell near it. Checked before
    // the conversion to int, which is undefined for a value out of int's range.
    if (!(fx >= -r && fy >= -r && fx < w + r && fy < h + r)) return false;
    const int mx = static_cast<int>(fx), my = static_cast<int>(fy);
    for (int y = my - r; y <= my + r; ++y) {
      for (int x = mx - r; x <= mx + r; ++x) {
        if (x < 0 || y < 0 || x >= w || y >= h) continue;
        if (map_->data()[static_cast<size_t>(y) * w + x] >= 65) return true;
      }
    }
    return false;
  }

  void on_scan(const sensor_msgs::msg::LaserScan& m) {
    // A scan without one reading in range is no scan (the robot stops on input_timeout_s as
    // for a silent laser, saying why) when it is all NaN (a blind laser), or all +inf or out
    // of range while the laser should see something: some of the returns of the last scan
    // that had any are still in its field of view and range. All +inf with nothing that
    // should be seen is what REP 117 says it is, no return within range (open space: a BARN
    // robot past the last post sees nothing within 30 m); the robot drives on.
    std::size_t inf = 0, nan = 0, valid = 0;
    for (const float r : m.ranges()) {
      if (std::isnan(r))
        ++nan;
      else if (std::isinf(r))
        ++inf;
      else if (r >= m.range_min() && r <= m.range_max())
        ++valid;
    }
    if (valid == 0) {
      const std::string all = "its " + std::to_string(m.ranges().size()) + " readings are all ";
      if (inf == 0) {
        scan_problem_ = all + (nan == m.ranges().size() ? "NaN" : "NaN or out of range");
        return;
      }
      const std::size_t unseen = returns_in_view(m);
      if (unseen > 0) {
        scan_problem_ = all + "+inf or out of range, while " + std::to_string(unseen) +
                        " returns of the last scan with any are in its view and range";
        return;
      }
      scan_problem_.clear();
      last_scan_ = node().now();
      return;
    }
    scan_problem_.clear();
    last_scan_ = node().now();
    const bool fresh = remember_returns(m);
    if (!track_) return;
    const auto view = veer::costmap::CostmapRegistry::instance().find(costmap_name_);
    if (!view) return;
    const std::string& frame = view->frame_id();
    const size_t n = m.ranges().size();
    const double expected = m.angle_increment() != 0.0f
                                ? std::round((m.angle_max() - m.angle_min()) / m.angle_increment()) + 1
                                : 1;
    if (n == 0 || static_cast<double>(n) != expected) {
      warn("scan: ignoring a scan whose ranges do not match its angles");
      return;
    }
    if (!fresh || returns_frame_ != frame) {
      warn("scan: no transform for tracking from '" + m.header().frame_id() + "' to '" + frame + "'");
      return;
    }
    std::optional<veer::StampedTransform> to_map;
    try {
      if (map_) to_map = tf_.lookup(map_->header().frame_id(), frame, veer::Time{0});
    } catch (const veer::TransformError& e) {
      warn(std::string("scan: no transform for tracking: ") + e.what());
      return;
    }
    // The scan's returns in the costmap's frame, as remember_returns() just made them.
    const std::vector<Eigen::Vector2d>& points = returns_;
    const double t = veer::Time::from_msg(m.header().stamp().sec(), m.header().stamp().nanosec()).seconds();
    tracker_->update(t, points, static_map_test(to_map), returns_origin_, m.range_min());
    tracks_frame_ = frame;
    tracks_time_ = t;
    publish_tracks(m.header().stamp().sec(), m.header().stamp().nanosec());
  }

  // The returns of a scan, kept in the local costmap's frame (odom, `returns_frame_`): what
  // a later scan of only +inf is checked against, and what the tracker clusters. False (and
  // the last returns kept) without a costmap or a transform.
  bool remember_returns(const sensor_msgs::msg::LaserScan& m) {
    const auto view = veer::costmap::CostmapRegistry::instance().find(costmap_name_);
    if (!view) return false;
    veer::StampedTransform laser;
    try {
      laser = tf_.lookup(view->frame_id(), m.header().frame_id(), veer::Time{0});
    } catch (const veer::TransformError&) {
      return false;  // the stop on a missing pose says why
    }
    returns_frame_ = view->frame_id();
    returns_origin_ = laser.transform.translation().head<2>();
    returns_.clear();
    for (size_t i = 0; i < m.ranges().size(); ++i) {
      const float r = m.ranges()[i];
      if (!std::isfinite(r) || r < m.range_min() || r > m.range_max()) continue;
      const double a = m.angle_min() + static_cast<double>(i) * m.angle_increment();
      const Eigen::Vector3d q = laser.transform * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.0);
      returns_.emplace_back(q.x(), q.y());
    }
    return true;
  }

  // How many remembered returns the laser of `m` should see now: within its angles and
  // between range_min and 90 % of range_max (an object at the edge of the range may drop
  // out); 0 when fewer than kMinUnseen do, so that a few stray returns do not stop the robot.
  std::size_t returns_in_view(const sensor_msgs::msg::LaserScan& m) const {
    constexpr std::size_t kMinUnseen = 5;
    if (returns_.size() < kMinUnseen) return 0;
    veer::StampedTransform laser;
    try {
      laser = tf_.lookup(m.header().frame_id(), returns_frame_, veer::Time{0});
    } catch (const veer::TransformError&) {
      return returns_.size();  // nothing says the laser sees nothing: not trusted
    }
    const double lo = std::min(m.angle_min(), m.angle_max()), hi = std::max(m.angle_min(), m.angle_max());
    const double far = 0.9 * m.range_max();
    std::size_t n = 0;
    for (const Eigen::Vector2d& p : returns_) {
      const Eigen::Vector3d q = laser.transform * Eigen::Vector3d(p.x(), p.y(), 0.0);
      const double d = std::hypot(q.x(), q.y()), a = std::atan2(q.y(), q.x());
      if (d >= m.range_min() && d <= far && a >= lo && a <= hi) ++n;
    }
    return n >= kMinUnseen ? n : 0;
  }

  void publish_tracks(int32_t sec, uint32_t nanosec) {
    veer_msgs::msg::MovingObstacleArray array;
    array.header().stamp().sec(sec);
    array.header().stamp().nanosec(nanosec);
    array.header().frame_id(tracks_frame_);
    visualization_msgs::msg::MarkerArray markers;
    namespace K = visualization_msgs::msg::Marker_Constants;
    {
      visualization_msgs::msg::Marker clear;
      clear.action(K::DELETEALL);
      markers.markers().push_back(clear);
    }
    for (const auto& tr : tracker_->moving(tracks_time_)) {
      veer_msgs::msg::MovingObstacle o;
      o.id(tr.id);
      o.position().x(tr.position.x());
      o.position().y(tr.position.y());
      o.velocity().x(tr.velocity.x());
      o.velocity().y(tr.velocity.y());
      o.radius(tr.radius);
      o.hits(static_cast<uint32_t>(tr.hits));
      array.obstacles().push_back(o);
      visualization_msgs::msg::Marker m;
      m.header(array.header());
      m.ns("tracks");
      m.id(static_cast<int32_t>(tr.id));
      m.type(K::ARROW);
      m.action(K::ADD);
      geometry_msgs::msg::Point a, b;
      a.x(tr.position.x());
      a.y(tr.position.y());
      b.x(tr.position.x() + tr.velocity.x());
      b.y(tr.position.y() + tr.velocity.y());
      m.points({a, b});
      m.scale().x(0.05);
      m.scale().y(0.1);
      m.color().r(1.0f);
      m.color().g(0.5f);
      m.color().a(1.0f);
      m.pose().orientation().w(1.0);
      markers.markers().push_back(m);
    }
    tracks_pub_->publish(array);
    track_markers_pub_->publish(markers);
  }

  void on_odom(const nav_msgs::msg::Odometry& m) {
    const double v = m.twist().twist().linear().x(), w = m.twist().twist().angular().z();
    if (!std::isfinite(v) || !std::isfinite(w)) {
      warn("odom: ignoring a non-finite velocity");
      return;
    }
    odom_v_ = v;
    odom_w_ = w;
    const veer::Time now = node().now();
    last_odom_ = now;
    const veer::Time stamp = veer::Time::from_msg(m.header().stamp().sec(), m.header().stamp().nanosec());
    if (stamp == veer::Time{0}) {
      // No stamp at all: only its arrival says how fresh it is.
      if (!warned_unstamped_odom_) {
        warned_unstamped_odom_ = true;
        VEER_WARN(node().logger(), "odometry on '" << odom_sub_->topic()
                                                   << "' has no stamp (0): timing it by its arrival");
      }
      odom_stamp_ = odom_advanced_ = now;
      odom_raw_stamp_.reset();
      return;
    }
    // A stamp that moves on is a driver that works, whatever the clocks say.
    if (!odom_raw_stamp_ || stamp != *odom_raw_stamp_) odom_advanced_ = now;
    odom_raw_stamp_ = stamp;
    const bool ahead = (stamp - now).seconds() > input_timeout_s_;
    if (ahead && !odom_stamp_ahead_) {
      VEER_WARN(node().logger(), "odometry on '" << odom_sub_->topic() << "' is stamped "
                                                 << (stamp - now).seconds()
                                                 << " s ahead of the clock: timing it by its "
                                                    "arrival while it is more than input_timeout_s ("
                                                 << input_timeout_s_ << " s) ahead");
    } else if (!ahead && odom_stamp_ahead_) {
      VEER_INFO(node().logger(), "odometry on '" << odom_sub_->topic()
                                                 << "' is stamped in step with the clock again");
    }
    odom_stamp_ahead_ = ahead;
    odom_stamp_ = ahead ? now : stamp;
  }

  void on_plan(const nav_msgs::msg::Path& m) {
    plan_.clear();
    for (const auto& ps : m.poses()) {
      const auto& q = ps.pose().position();
      if (!std::isfinite(q.x()) || !std::isfinite(q.y())) {
        warn("plan: ignoring a plan with a non-finite pose");
        plan_.clear();
        return;
      }
      plan_.emplace_back(q.x(), q.y());
    }
    plan_frame_ = m.header().frame_id();
    if (!plan_.empty()) {
      goal_ = plan_.back();
      goal_frame_ = plan_frame_;
      reached_ = false;
    }
  }

  void on_goal(const geometry_msgs::msg::PoseStamped& m) {
    const auto& q = m.pose().position();
    if (!std::isfinite(q.x()) || !std::isfinite(q.y())) {
      warn("goal_pose: ignoring a goal with a non-finite position");
      return;
    }
    set_goal(m);
    plan_.clear();
  }

  void set_goal(const geometry_msgs::msg::PoseStamped& m) {
    const auto& q = m.pose().position();
    const auto& o = m.pose().orientation();
    goal_ = Eigen::Vector2d(q.x(), q.y());
    goal_frame_ = m.header().frame_id().empty() ? "map" : m.header().frame_id();
    goal_yaw_.reset();
    // All zeros: any heading will do.
    if (o.x() != 0.0 || o.y() != 0.0 || o.z() != 0.0 || o.w() != 0.0) {
      goal_yaw_ = std::atan2(2.0 * (o.w() * o.z() + o.x() * o.y()),
                             1.0 - 2.0 * (o.y() * o.y() + o.z() * o.z()));
    }
    reached_ = false;
    turning_ = false;
  }

  // The navigator's orders. REJECTED concerns a refused new goal and changes nothing.
  void on_navigation_status(const veer_msgs::msg::NavigationStatus& m) {
    namespace C = veer_msgs::msg::NavigationStatus_Constants;
    if (m.state() == C::REJECTED) return;
    last_nav_ = node().now();
    const bool drive = m.state() == C::CONTROLLING;
    if (drive) {
      const auto& g = m.goal().pose().position();
      if (!nav_goal_ || nav_goal_->pose().position().x() != g.x() ||
          nav_goal_->pose().position().y() != g.y() ||
          nav_goal_->header().frame_id() != m.goal().header().frame_id() ||
          nav_goal_->header().stamp().sec() != m.goal().header().stamp().sec() ||
          nav_goal_->header().stamp().nanosec() != m.goal().header().stamp().nanosec()) {
        nav_goal_ = m.goal();
        set_goal(m.goal());
      }
    } else if (driving_) {
      send(0.0, 0.0);  // the navigator took over (recovery) or the goal is over
      goal_.reset();
      nav_goal_.reset();
      plan_.clear();
    }
    driving_ = drive;
  }

  // The look-ahead point in the plan's frame: the first plan pose at least `lookahead` from
  // the robot, after the plan pose nearest to it; the plan's end when none is that far.
  size_t nearest_plan_index(const Eigen::Vector2d& robot) const {
    size_t nearest = 0;
    double best = 1e300;
    for (size_t i = 0; i < plan_.size(); ++i) {
      const double d = (plan_[i] - robot).squaredNorm();
      if (d < best) {
        best = d;
        nearest = i;
      }
    }
    return nearest;
  }

  // The plan's point `ahead` metres along it from its point nearest the robot (its last
  // point when the plan is shorter).
  Eigen::Vector2d plan_point_ahead(const Eigen::Vector2d& robot, double ahead) const {
    size_t i = nearest_plan_index(robot);
    double along = (plan_[i] - robot).norm();
    for (; i + 1 < plan_.size(); ++i) {
      const double step = (plan_[i + 1] - plan_[i]).norm();
      if (along + step >= ahead) {
        const double u = step > 0.0 ? (ahead - along) / step : 0.0;
        return plan_[i] + u * (plan_[i + 1] - plan_[i]);
      }
      along += step;
    }
    return plan_.back();
  }

  Eigen::Vector2d lookahead_point(const Eigen::Vector2d& robot) const {
    for (size_t i = nearest_plan_index(robot); i < plan_.size(); ++i) {
      if ((plan_[i] - robot).norm() >= lookahead_) return plan_[i];
    }
    return plan_.back();
  }

  // A stop before the search, on a missing, stale or invalid input (STATE_INPUT_STOP on
  // dwa/diagnostics). `blocked`: a stop for want of an admissible velocity instead
  // (STATE_BLOCKED).
  void stop(const std::string& why, bool blocked = false) {
    send(0.0, 0.0);
    veer::dwa::DwaResult r;
    if (blocked) r.candidates = 1;
    DiagnosticsExtra extra;
    extra.state = blocked ? veer_msgs::msg::DwaDiagnostics_Constants::STATE_BLOCKED
                          : veer_msgs::msg::DwaDiagnostics_Constants::STATE_INPUT_STOP;
    publish_diagnostics(r, 0.0, why, extra);
    warn("stopping: " + why);
  }

  void cycle() {
    if (!lifecycle_->is_active()) return;
    if (use_navigator_ && !driving_) return;
    if (!goal_ || reached_) return;
    const veer::Time now = node().now();
    const auto age = [&](const std::optional<veer::Time>& t) {
      return t ? (now - *t).seconds() : 1e300;
    };
    if (use_navigator_ && age(last_nav_) > navigator_timeout_s_) {
      return stop("no navigation status for " + std::to_string(navigator_timeout_s_) + " s");
    }
    if (age(last_odom_) > input_timeout_s_) return stop("no odometry for " + std::to_string(input_timeout_s_) + " s");
    if (age(odom_advanced_) > input_timeout_s_) {
      return stop("odometry on '" + odom_sub_->topic() + "' is frozen: its stamp has not advanced for " +
                  std::to_string(input_timeout_s_) + " s");
    }
    if (age(odom_stamp_) > input_timeout_s_) {
      return stop("odometry on '" + odom_sub_->topic() + "' is stale: its stamp is more than " +
                  std::to_string(input_timeout_s_) + " s behind the clock");
    }
    if (age(last_scan_) > input_timeout_s_) {
      return stop(scan_problem_.empty()
                      ? "no scan for " + std::to_string(input_timeout_s_) + " s"
                      : "no valid scan for " + std::to_string(input_timeout_s_) + " s: " + scan_problem_);
    }
    const auto view = veer::costmap::CostmapRegistry::instance().find(costmap_name_);
    if (!view || view->empty()) return stop("no local costmap '" + costmap_name_ + "'");
    // A costmap fed by sensors is only as fresh as its newest scan.
    if (const auto seen = veer::costmap::CostmapRegistry::instance().last_observation(costmap_name_)) {
      if (age(veer::Time{*seen}) > input_timeout_s_) {
        return stop("the local costmap '" + costmap_name_ + "' has had no scan for " +
                    std::to_string(input_timeout_s_) + " s");
      }
    }
    if (!dwa_) {
      // The footprint is the costmap's (padding included), so both agree on the robot.
      const auto footprint = veer::costmap::CostmapRegistry::instance().find_footprint(costmap_name_);
      if (!footprint) return stop("the local costmap '" + costmap_name_ + "' has no footprint");
      dwa_ = std::make_unique<veer::dwa::Dwa>(config_, *footprint);
      if (config_.planner == veer::dwa::DwaConfig::Planner::kSpaceTime) {
        spacetime_ = std::make_unique<veer::dwa::SpaceTimePlanner>(config_, *footprint);
      }
      safety_.dec_v = config_.dec_v;
      safety_.dec_w = config_.acc_w;
      monitor_ = std::make_unique<veer::dwa::CollisionMonitor>(safety_, *footprint);
      footprint_ = footprint;
    }
    const std::string& frame = view->frame_id();
    veer::StampedTransform robot, goal_tf;
    try {
      robot = tf_.lookup(frame, base_frame_, veer::Time{0});
      goal_tf = tf_.lookup(frame, goal_frame_, veer::Time{0});
    } catch (const veer::TransformError& e) {
      return stop(std::string("no transform: ") + e.what());
    }
    if ((now - robot.stamp).seconds() > input_timeout_s_) return stop("the robot's pose is stale");
    // The goal's frame (map) reaches the costmap's (odom) through the localization: when that
    // link stops coming (AMCL or SLAM gone), the plan and goal drift off the world. A chain
    // that is all static has stamp 0 and never goes stale.
    if (goal_tf.stamp != veer::Time{0} && (now - goal_tf.stamp).seconds() > input_timeout_s_) {
      return stop("the transform from '" + goal_frame_ + "' to '" + frame +
                  "' is stale (no localization for " + std::to_string(input_timeout_s_) + " s)");
    }
    const veer::dwa::Pose2 pose{robot.transform.translation().x(), robot.transform.translation().y(),
                                veer::yaw_of(robot.transform)};
    // The goal and the look-ahead point in the costmap's frame.
    const Eigen::Vector3d goal3 = goal_tf.transform * Eigen::Vector3d(goal_->x(), goal_->y(), 0.0);
    const Eigen::Vector2d goal(goal3.x(), goal3.y());
    const double to_goal = (goal - Eigen::Vector2d(pose.x, pose.y)).norm();
    if (to_goal <= xy_tolerance_ || turning_) {
      const double goal_yaw = goal_yaw_ ? *goal_yaw_ + veer::yaw_of(goal_tf.transform) : 0.0;
      if (goal_yaw_ && turn_to(*view, pose, goal_yaw)) return;
      reached_ = true;
      send(0.0, 0.0);
      VEER_INFO(node().logger(), "goal reached (" << to_goal << " m)");
      return;
    }
    Eigen::Vector2d target = goal;
    // The space-time planner's progress point: on the plan as far ahead as the robot could
    // drive over the horizon (the goal without a plan).
    Eigen::Vector2d progress_point = goal;
    if (!plan_.empty()) {
      try {
        const auto plan_tf = tf_.lookup(frame, plan_frame_, veer::Time{0});
        const Eigen::Isometry3d inv = plan_tf.transform.inverse();
        const Eigen::Vector3d r = inv * Eigen::Vector3d(pose.x, pose.y, 0.0);
        const Eigen::Vector2d la = lookahead_point({r.x(), r.y()});
        const Eigen::Vector3d t3 = plan_tf.transform * Eigen::Vector3d(la.x(), la.y(), 0.0);
        target = {t3.x(), t3.y()};
        const Eigen::Vector2d pp =
            plan_point_ahead({r.x(), r.y()}, config_.max_v * config_.prediction_time);
        const Eigen::Vector3d p3 = plan_tf.transform * Eigen::Vector3d(pp.x(), pp.y(), 0.0);
        progress_point = {p3.x(), p3.y()};
      } catch (const veer::TransformError& e) {
        return stop(std::string("no transform for the plan: ") + e.what());
      }
    }
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<veer::dwa::MovingObstacle> moving;
    if (config_.predict_moving_obstacles && !movers_topic_.empty()) {
      external_movers(frame, now, moving);
    } else if (config_.predict_moving_obstacles && tracks_frame_ == frame) {
      for (const auto& tr : tracker_->moving(now.seconds())) {
        veer::dwa::MovingObstacle m;
        m.position = tr.position;
        m.velocity = tr.velocity;
        m.radius = tr.radius;
        moving.push_back(m);
      }
    }
    std::string rejected_why;
    const int rejected = veer::dwa::drop_bad_movers(
        moving, veer::dwa::MoverLimits{config_.max_mover_speed, config_.max_mover_radius}, &rejected_why);
    if (rejected > 0) warn("moving obstacles: dropped " + std::to_string(rejected) + " as bad input (" + rejected_why + ")");
    // With prediction the movers are checked where they will be, not in the cells the
    // costmap holds for them now; but a cell the static map holds (when there is one) stays,
    // though a mover passes beside it.
    std::optional<veer::StampedTransform> costmap_to_map;
    if (map_ && !moving.empty()) {
      try {
        costmap_to_map = tf_.lookup(map_->header().frame_id(), frame, veer::Time{0});
      } catch (const veer::TransformError&) {
        // No transform to the map: the movers' cells are freed as without one.
      }
    }
    const auto on_static_map = static_map_test(costmap_to_map);
    const veer::core::CostmapView static_view = veer::dwa::without_moving_obstacles(
        *view, moving, mask_lag_, mask_margin_, masked_, on_static_map);
    field_.update(static_view, dwa_->field_max_distance(view->resolution()));
    if (config_.moving_turn_back && have_walls_ && costmap_to_map) {
      // Movers turn back at the static map's walls: each mover in the map's frame, its turn
      // time found against the walls' field.
      std::vector<veer::dwa::MovingObstacle> in_map = moving;
      const Eigen::Isometry3d& T = costmap_to_map->transform;
      for (auto& m : in_map) {
        m.position = (T * Eigen::Vector3d(m.position.x(), m.position.y(), 0.0)).head<2>();
        m.velocity = (T.linear() * Eigen::Vector3d(m.velocity.x(), m.velocity.y(), 0.0)).head<2>();
      }
      veer::dwa::turn_back_at_obstacles(in_map, wall_field_, config_.prediction_time, config_.sim_dt,
                                        config_.moving_turn_back_clearance);
      for (size_t i = 0; i < moving.size(); ++i) moving[i].turn_back = in_map[i].turn_back;
    } else if (config_.moving_turn_back && !have_walls_) {
      // No map: the local costmap's obstacles turn them back.
      veer::dwa::turn_back_at_obstacles(moving, field_, config_.prediction_time, config_.sim_dt,
                                        config_.moving_turn_back_clearance, on_static_map);
    }
    // Slow down so as to stop at the goal.
    const double v_goal = std::sqrt(2.0 * config_.dec_v * std::max(0.0, to_goal - 0.5 * xy_tolerance_));
    const bool want_markers = markers_every_ > 0 && (cycles_ % markers_every_) == 0;
    std::vector<veer::dwa::Candidate> all;
    std::vector<std::pair<veer::dwa::ControlSequence, veer::dwa::Rollout>> all_sequences;
    veer::dwa::DwaResult r;
    if (spacetime_) {
      const veer::dwa::ConstantVelocityModel model(config_.moving_growth, config_.moving_growth_cap);
      const veer::dwa::Prediction prediction =
          veer::dwa::predict(moving, model, config_.sim_dt, spacetime_->steps(), config_.moving_margin,
                             config_.moving_buffer);
      veer::dwa::PlanTargets targets;
      targets.target = target;
      targets.progress_point = progress_point;
      targets.goal = goal;
      targets.goal_tolerance = xy_tolerance_;
      r = spacetime_->compute(pose, odom_v_, odom_w_, targets, field_, prediction, v_goal,
                              want_markers ? &all_sequences : nullptr);
    } else {
      r = dwa_->compute(pose, odom_v_, odom_w_, target, field_, moving, v_goal,
                        want_markers ? &all : nullptr);
    }
    // The safety layer, on the raw scan's returns and the movers.
    static const std::vector<Eigen::Vector2d> kNoReturns;
    const veer::dwa::SafetyVerdict verdict = monitor_->check(
        pose.x, pose.y, pose.yaw, r.v, r.w, returns_frame_ == frame ? returns_ : kNoReturns, moving);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ++cycles_;
    VEER_DEBUG(node().logger(), "cycle " << cycles_ << ": at (" << pose.x << ", " << pose.y
                                         << ", " << pose.yaw << ") target (" << target.x() << ", "
                                         << target.y() << ") v0 " << odom_v_ << " v_goal " << v_goal
                                         << ", " << moving.size()
                                         << " moving; -> v " << r.v << " w " << r.w << ", "
                                         << r.admissible << "/" << r.candidates
                                         << " admissible, dist " << r.best.dist << " heading "
                                         << r.best.heading << " score " << r.best.score
                                         << " mover_t " << r.best.mover_collision_time
                                         << " escape_t " << r.best.escape_time << " via "
                                         << static_cast<int>(r.best.continuation) << " level "
                                         << r.level << " " << r.profile);
    for (const auto& m : moving) {
      VEER_DEBUG(node().logger(), "  mover at (" << m.position.x() << ", " << m.position.y()
                                                 << ") v (" << m.velocity.x() << ", "
                                                 << m.velocity.y() << ") r " << m.radius
                                                 << " turns back in " << m.turn_back << " s");
    }
    send(verdict.v, verdict.w);
    DiagnosticsExtra extra;
    extra.state = r.found ? veer_msgs::msg::DwaDiagnostics_Constants::STATE_DRIVING
                          : (r.evading ? veer_msgs::msg::DwaDiagnostics_Constants::STATE_EVADING
                                       : veer_msgs::msg::DwaDiagnostics_Constants::STATE_BLOCKED);
    extra.movers = static_cast<uint32_t>(moving.size());
    extra.movers_rejected = static_cast<uint32_t>(rejected);
    extra.verdict = verdict;
    publish_diagnostics(r, ms, r.stop_reason, extra);
    publish_local_plan(now, frame, pose, r);
    if (want_markers) {
      if (spacetime_) {
        for (const auto& [q, roll] : all_sequences) {
          veer::dwa::Candidate k;
          k.v = q.v1;
          k.w = q.w1;
          k.admissible = roll.admissible;
          k.score = roll.score;
          all.push_back(k);
          sequence_of_.push_back(q);
        }
      }
      publish_markers(now, frame, pose, all, moving);
      sequence_of_.clear();
    }
  }

  // Turns in place towards `yaw` within the window (braking any forward speed first); false
  // once the heading is within yaw_goal_tolerance. A turn that would touch an obstacle stops.
  bool turn_to(const veer::core::CostmapView& view, const veer::dwa::Pose2& pose, double yaw) {
    double err = std::remainder(yaw - pose.yaw, 2.0 * kPi);
    if (std::abs(err) <= yaw_tolerance_) {
      turning_ = false;
      return false;
    }
    turning_ = true;
    const double dt = config_.control_period;
    const double v = std::max(0.0, odom_v_ - config_.dec_v * dt);
    // Fast enough to get there, slow enough to stop there: w^2 <= 2 a_w |err|.
    const double w_stop = std::sqrt(2.0 * config_.acc_w * std::abs(err));
    double w = std::copysign(std::min({config_.max_w, w_stop, 2.0 * std::abs(err)}), err);
    w = std::clamp(w, odom_w_ - config_.acc_w * dt, odom_w_ + config_.acc_w * dt);
    const veer::core::FootprintChecker checker(view, *footprint_);
    if (checker.collides(pose.x, pose.y, pose.yaw + w * 5.0 * dt) &&
        !checker.collides(pose.x, pose.y, pose.yaw)) {
      stop("turning to the goal's heading would touch an obstacle", /*blocked=*/true);
      return true;
    }
    send(v, w);
    veer::dwa::DwaResult r;
    r.v = v;
    r.w = w;
    DiagnosticsExtra extra;
    extra.state = veer_msgs::msg::DwaDiagnostics_Constants::STATE_TURNING_AT_GOAL;
    publish_diagnostics(r, 0.0, "", extra);
    return true;
  }

  void send(double v, double w) {
    cmd_->publish(v, w);
    commanded_ = true;
  }


  // What dwa/diagnostics says beside the search's result.
  struct DiagnosticsExtra {
    uint8_t state{veer_msgs::msg::DwaDiagnostics_Constants::STATE_DRIVING};
    uint32_t movers{0}, movers_rejected{0};
    veer::dwa::SafetyVerdict verdict{};
  };

  void publish_diagnostics(const veer::dwa::DwaResult& r, double ms, const std::string& reason,
                           const DiagnosticsExtra& extra) {
    veer_msgs::msg::DwaDiagnostics d;
    veer::set_header(d.header(), node().now(), base_frame_);
    d.candidates(static_cast<uint32_t>(r.candidates));
    d.admissible(static_cast<uint32_t>(r.admissible));
    d.best_score(r.best.score);
    d.best_heading(r.best.heading);
    d.best_dist(r.best.dist);
    d.best_velocity(r.best.v);
    d.v_cmd(r.v);
    d.w_cmd(r.w);
    d.compute_time_ms(ms);
    d.stop_reason(reason);
    d.state(extra.state);
    d.movers(extra.movers);
    d.movers_rejected(extra.movers_rejected);
    d.safety_action(static_cast<uint8_t>(extra.verdict.action));
    d.safety_scale(extra.verdict.scale);
    d.safety_time_to_contact_s(std::isfinite(extra.verdict.time_to_contact) ? extra.verdict.time_to_contact : -1.0);
    diag_pub_->publish(d);
  }

  void publish_local_plan(veer::Time now, const std::string& frame, const veer::dwa::Pose2& pose,
                          const veer::dwa::DwaResult& r) {
    nav_msgs::msg::Path path;
    veer::set_header(path.header(), now, frame);
    const auto poses = r.path.empty() ? dwa_->rollout(pose, r.v, r.w) : r.path;
    for (const auto& p : poses) path.poses().push_back(pose_msg(now, frame, p));
    local_plan_pub_->publish(path);
  }

  void publish_markers(veer::Time now, const std::string& frame, const veer::dwa::Pose2& pose,
                       const std::vector<veer::dwa::Candidate>& all,
                       const std::vector<veer::dwa::MovingObstacle>& moving) {
    namespace K = visualization_msgs::msg::Marker_Constants;
    visualization_msgs::msg::MarkerArray array;
    double best = 0.0;
    for (const auto& c : all) best = std::max(best, c.score);
    // Every candidate as one line list: green for the best scores, red for inadmissible.
    visualization_msgs::msg::Marker m;
    veer::set_header(m.header(), now, frame);
    m.ns("dwa");
    m.id(0);
    m.type(K::LINE_LIST);
    m.action(K::ADD);
    m.pose().orientation().w(1.0);
    m.scale().x(0.005);
    const size_t stride = std::max<size_t>(1, all.size() / 400);  // at most ~400 lines
    for (size_t i = 0; i < all.size(); i += stride) {
      const auto& c = all[i];
      std_msgs::msg::ColorRGBA color;
      const float s = c.admissible && best > 0.0 ? static_cast<float>(c.score / best) : 0.0f;
      color.r(c.admissible ? 1.0f - s : 1.0f);
      color.g(c.admissible ? s : 0.0f);
      color.a(0.8f);
      const auto poses = sequence_of_.empty()
                             ? dwa_->rollout(pose, c.v, c.w)
                             : spacetime_->trajectory(pose, odom_v_, odom_w_, sequence_of_[i]);
      for (size_t k = 1; k < poses.size(); ++k) {
        geometry_msgs::msg::Point a, b;
        a.x(poses[k - 1].x);
        a.y(poses[k - 1].y);
        b.x(poses[k].x);
        b.y(poses[k].y);
        m.points().push_back(a);
        m.points().push_back(b);
        m.colors().push_back(color);
        m.colors().push_back(color);
      }
    }
    array.markers().push_back(m);
    // The movers' centres as the search predicted them, over prediction_time (their turns
    // back at the walls included): ns "dwa_movers", one line strip each, and a delete of
    // the strips of movers gone since.
    int id = 0;
    for (const auto& mv : moving) {
      visualization_msgs::msg::Marker strip;
      veer::set_header(strip.header(), now, frame);
      strip.ns("dwa_movers");
      strip.id(id++);
      strip.type(K::LINE_STRIP);
      strip.action(K::ADD);
      strip.pose().orientation().w(1.0);
      strip.scale().x(0.02);
      strip.color().r(1.0f);
      strip.color().g(0.5f);
      strip.color().a(0.9f);
      const double dt = config_.sim_dt;
      const int steps = std::max(1, static_cast<int>(std::floor(config_.prediction_time / dt + 1e-9)));
      for (int k = 0; k <= steps; ++k) {
        const Eigen::Vector2d p = mv.at(k * dt);
        geometry_msgs::msg::Point q;
        q.x(p.x());
        q.y(p.y());
        strip.points().push_back(q);
      }
      array.markers().push_back(strip);
    }
    for (int gone = id; gone < mover_markers_; ++gone) {
      visualization_msgs::msg::Marker del;
      veer::set_header(del.header(), now, frame);
      del.ns("dwa_movers");
      del.id(gone);
      del.action(K::DELETE);
      array.markers().push_back(del);
    }
    mover_markers_ = id;
    markers_pub_->publish(array);
  }

  void warn(const std::string& what) {
    const veer::Time now = veer::Clock::steady_now();
    if (last_warn_ && (now - *last_warn_).seconds() < 1.0 && what == last_warning_) return;
    last_warn_ = now;
    last_warning_ = what;
    VEER_WARN(node().logger(), what);
  }

  // Parameters.
  veer::dwa::DwaConfig config_;
  veer::dwa::SafetyConfig safety_;
  double lookahead_{1.0}, xy_tolerance_{0.2}, yaw_tolerance_{0.15}, input_timeout_s_{0.5};
  bool use_navigator_{false};
  double navigator_timeout_s_{1.0};
  std::string costmap_name_, base_frame_;
  int markers_every_{5};
  int mover_markers_{0};  // the dwa_movers strips last published
  bool stamped_{false};

  // State.
  std::unique_ptr<veer::dwa::Dwa> dwa_;
  std::unique_ptr<veer::dwa::SpaceTimePlanner> spacetime_;
  std::unique_ptr<veer::dwa::CollisionMonitor> monitor_;
  std::shared_ptr<const veer::core::Footprint> footprint_;
  veer::dwa::DistanceField field_;
  double mask_lag_{0.5}, mask_margin_{0.1};
  std::vector<uint8_t> masked_;  // the local costmap without the movers' cells
  // The static map's walls (regions at least kWallExtent across), for the movers' turn back.
  static constexpr double kWallExtent = 1.5;
  std::vector<uint8_t> wall_cells_;
  veer::dwa::DistanceField wall_field_;
  bool have_walls_{false};
  // The sequences behind the candidates of a dwa/trajectories message (space-time planner).
  std::vector<veer::dwa::ControlSequence> sequence_of_;
  veer::TransformBuffer tf_;
  std::unique_ptr<veer::TransformListener> listener_;
  std::optional<veer::Time> last_odom_, last_scan_, last_warn_;
  // Odometry by its stamp: the stamp as it counts (arrival time for a zero stamp or one far
  // ahead of the clock), when the stamp last changed (node time), and the last nonzero stamp.
  std::optional<veer::Time> odom_stamp_, odom_advanced_, odom_raw_stamp_;
  bool warned_unstamped_odom_{false}, odom_stamp_ahead_{false};
  std::string scan_problem_;  // why the latest scan was no scan, or empty
  std::vector<Eigen::Vector2d> returns_;  // of the last scan with any, in returns_frame_
  std::string returns_frame_;
  // The last moving_obstacles_topic message, kept as it came.
  void on_movers(const veer_msgs::msg::MovingObstacleArray& m) { movers_msg_ = m; }

  // The movers of the last moving_obstacles_topic message in `frame`, predicted to `now`;
  // none when it is older than tracker.lifetime or cannot be transformed (with a warning).
  void external_movers(const std::string& frame, const veer::Time& now,
                       std::vector<veer::dwa::MovingObstacle>& out) {
    if (!movers_msg_) return;
    const auto& h = movers_msg_->header();
    const double age = now.seconds() - veer::Time::from_msg(h.stamp().sec(), h.stamp().nanosec()).seconds();
    if (age > tracker_config_.lifetime) {
      warn("moving obstacles on '" + movers_topic_ + "' are " + std::to_string(age) +
           " s old: none are predicted");
      return;
    }
    Eigen::Isometry3d to_frame = Eigen::Isometry3d::Identity();
    try {
      to_frame = tf_.lookup(frame, h.frame_id(), veer::Time{0}).transform;
    } catch (const veer::TransformError& e) {
      warn("moving obstacles on '" + movers_topic_ + "': " + e.what());
      return;
    }
    for (const auto& o : movers_msg_->obstacles()) {
      const Eigen::Vector3d v = to_frame.linear() * Eigen::Vector3d(o.velocity().x(), o.velocity().y(), 0.0);
      const Eigen::Vector3d p =
          to_frame * Eigen::Vector3d(o.position().x(), o.position().y(), 0.0) + v * std::max(0.0, age);
      if (!p.allFinite() || !v.allFinite() || !std::isfinite(o.radius()) || o.radius() < 0.0) {
        warn("moving obstacles on '" + movers_topic_ + "': ignoring one with a non-finite or "
             "negative value");
        continue;
      }
      veer::dwa::MovingObstacle known;
      known.position = (to_frame * Eigen::Vector3d(o.position().x(), o.position().y(), 0.0)).head<2>();
      known.velocity = v.head<2>();
      known.radius = o.radius();
      known.path_dt = o.path_dt();
      for (const auto& q : o.path()) {
        known.path.push_back((to_frame * Eigen::Vector3d(q.x(), q.y(), 0.0)).head<2>());
      }
      veer::dwa::MovingObstacle m;
      m.velocity = known.velocity;
      m.radius = known.radius;
      if (!known.known_future()) {
        m.position = p.head<2>();
      } else {
        // The known path from the message's time on, resampled from now (the cycle's time).
        const double from = std::max(0.0, age);
        m.position = known.at(from);
        m.path_dt = known.path_dt;
        const double end = known.path_dt * static_cast<double>(known.path.size());
        for (double t = from + known.path_dt; t <= end + 1e-9; t += known.path_dt) m.path.push_back(known.at(t));
        if (m.path.empty()) m.path_dt = 0.0;
      }
      out.push_back(std::move(m));
    }
  }

  Eigen::Vector2d returns_origin_{0.0, 0.0};  // where the laser was, in returns_frame_
  std::string movers_topic_;
  std::optional<veer_msgs::msg::MovingObstacleArray> movers_msg_;
  std::shared_ptr<veer::Subscription<veer_msgs::msg::MovingObstacleArray>> movers_sub_;
  bool commanded_{false};
  std::string last_warning_;
  bool track_{true};
  veer::dwa::TrackerConfig tracker_config_;
  std::unique_ptr<veer::dwa::Tracker> tracker_;
  std::string tracks_frame_;
  double tracks_time_{0.0};
  std::optional<nav_msgs::msg::OccupancyGrid> map_;
  std::shared_ptr<veer::Subscription<nav_msgs::msg::OccupancyGrid>> map_sub_;
  std::shared_ptr<veer::Publisher<veer_msgs::msg::MovingObstacleArray>> tracks_pub_;
  std::shared_ptr<veer::Publisher<visualization_msgs::msg::MarkerArray>> track_markers_pub_;
  double odom_v_{0.0}, odom_w_{0.0};
  std::vector<Eigen::Vector2d> plan_;
  std::string plan_frame_{"map"}, goal_frame_{"map"};
  std::optional<Eigen::Vector2d> goal_;
  std::optional<double> goal_yaw_;  // in goal_frame_
  bool reached_{false}, turning_{false}, driving_{false};
  std::optional<veer::Time> last_nav_;
  std::optional<geometry_msgs::msg::PoseStamped> nav_goal_;
  std::shared_ptr<veer::Subscription<veer_msgs::msg::NavigationStatus>> nav_sub_;
  uint64_t cycles_{0};

  std::unique_ptr<veer::CmdVelPublisher> cmd_;
  std::shared_ptr<veer::Publisher<nav_msgs::msg::Path>> local_plan_pub_;
  std::shared_ptr<veer::Publisher<visualization_msgs::msg::MarkerArray>> markers_pub_;
  std::shared_ptr<veer::Publisher<veer_msgs::msg::DwaDiagnostics>> diag_pub_;
  std::shared_ptr<veer::Subscription<nav_msgs::msg::Odometry>> odom_sub_;
  std::shared_ptr<veer::Subscription<sensor_msgs::msg::LaserScan>> scan_sub_;
  std::shared_ptr<veer::Subscription<nav_msgs::msg::Path>> plan_sub_;
  std::shared_ptr<veer::Subscription<geometry_msgs::msg::PoseStamped>> goal_sub_;
  std::shared_ptr<veer::Timer> timer_;
  std::unique_ptr<veer::Lifecycle> lifecycle_;
};

}  // namespace veer_dwa

VEER_REGISTER_COMPONENT(veer_dwa::DwaController)
