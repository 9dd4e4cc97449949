#include "costmap.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "veer_costmap/cost_translation.hpp"
#include "veer_costmap/costmap_registry.hpp"
#include "veer_costmap/laser_scan.hpp"
#include "veer_costmap/occupancy_map.hpp"
#include "veer_runtime/error.hpp"

namespace veer_costmap {
namespace {

using veer::FloatingPointRange;
using veer::IntegerRange;
namespace cm = veer::costmap;

constexpr auto kWarningPeriod = std::chrono::seconds(5);

// Declares a read-only parameter: set at start from files or the command line.
template <class T>
T declare(veer::Parameters& p, const std::string& name, const T& default_value,
          const std::string& description,
          std::optional<typename veer::ParameterRangeOf<T>::type> range = std::nullopt) {
  veer::ParameterDescriptor d;
  d.name = name;
  d.type = veer::ParameterTypeOf<T>::value;
  d.description = description;
  d.read_only = true;
  if constexpr (std::is_same_v<typename veer::ParameterRangeOf<T>::type, FloatingPointRange>) {
    d.floating_point_range = range;
  } else if constexpr (std::is_same_v<typename veer::ParameterRangeOf<T>::type, IntegerRange>) {
    d.integer_range = range;
  }
  return p.declare(d, veer::ParameterValue(default_value)).template get<T>();
}

FloatingPointRange range(double from, double to) { return FloatingPointRange{from, to}; }

// A float field as the decimal it was meant to be (0.05f -> 0.05, not 0.0500000007).
double decimal(float v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.7g", static_cast<double>(v));
  return std::strtod(text, nullptr);
}

std::string seconds_text(veer::Time t) {
  std::ostringstream s;
  s.precision(3);
  s << std::fixed << t.seconds() << " s";
  return s.str();
}

}  // namespace

Costmap::Costmap(const veer::ComponentOptions& options) : veer::Component(options) {
  // Every parameter is declared in declare_parameters(); the topics follow.
  cm::CostmapConfig config = declare_parameters();
  try {
    costmap_ = std::make_unique<cm::LayeredCostmap>(config);
  } catch (const std::invalid_argument& e) {
    throw veer::ConfigError("node '" + node().fqn() + "': " + e.what());
  }
  footprint_ = std::make_shared<const veer::core::Footprint>(config.footprint);

  tf_listener_ = std::make_unique<veer::TransformListener>(node(), tf_buffer_);
  scan_sub_ = node().create_subscription<sensor_msgs::msg::LaserScan>(
      scan_topic_, veer::qos::sensor_data(),
      [this](const sensor_msgs::msg::LaserScan& m) { on_scan(m); });
  map_sub_ = node().create_subscription<nav_msgs::msg::OccupancyGrid>(
      map_topic_, veer::qos::map(), [this](const nav_msgs::msg::OccupancyGrid& m) { on_map(m); });
  costmap_pub_ =
      node().create_publisher<nav_msgs::msg::OccupancyGrid>(costmap_topic_, veer::qos::map());
  clear_service_ = node().create_service<nav2_msgs::srv::ClearEntireCostmap>(
      "~/clear_entirely_" + node().name(),
      [this](const nav2_msgs::srv::ClearEntireCostmap_Request&,
             nav2_msgs::srv::ClearEntireCostmap_Response&) { clear_entirely(); });
  // The same on a topic, for the navigator's clear recovery: topics, unlike services, run
  // in lockstep and without DDS.
  // It keeps, with clear_keeps_blind_zone, what the laser cannot see again: a recovery that
  // forgets a post beside the robot would let it drive into the post.
  clear_sub_ = node().create_subscription<std_msgs::msg::Empty>(
      "~/clear", veer::qos::default_profile(), [this](const std_msgs::msg::Empty&) { clear_for_recovery(); });
  update_timer_ = node().create_timer(veer::Duration::from_seconds(1.0 / update_hz_),
                                      [this] { on_update_timer(); });
  publish_timer_ = node().create_timer(veer::Duration::from_seconds(1.0 / publish_hz_),
                                       [this] { on_publish_timer(); });

  apply_update();
  VEER_INFO(node().logger(),
            (config.rolling_window ? "rolling window " : "global costmap ")
                << costmap_->geometry().size_x << " x " << costmap_->geometry().size_y
                << " cells of " << costmap_->geometry().resolution << " m in '"
                << config.global_frame << "', publishing on " << costmap_pub_->topic());
  veer::LifecycleCallbacks callbacks;
  callbacks.on_activate = [this] {
    published_once_ = false;  // publish at the next tick
    return veer::CallbackReturn::Success;
  };
  lifecycle_ = std::make_unique<veer::Lifecycle>(node(), callbacks);
  lifecycle_->start_if_autostart();
}

Costmap::~Costmap() { cm::CostmapRegistry::instance().remove(node().fqn()); }

cm::CostmapConfig Costmap::declare_parameters() {
  auto& p = node().parameters();
  cm::CostmapConfig c;
  c.rolling_window = declare<bool>(p, "rolling_window", c.rolling_window,
                                   "A window centred on the robot (local) instead of the map.");
  c.width = declare<double>(p, "width", c.width, "Size along x (m); global: until a map comes.",
                            range(0.005, 1e4));
  c.height = declare<double>(p, "height", c.height, "Size along y (m).", range(0.005, 1e4));
  c.resolution = declare<double>(p, "resolution", c.resolution,
                                 "Cell size (m); global: the static map's wins.",
                                 range(0.005, 10.0));
  c.origin_x = declare<double>(p, "origin_x", c.origin_x,
                               "Global without a map: x of the lower-left corner (m).",
                               range(-1e6, 1e6));
  c.origin_y = declare<double>(p, "origin_y", c.origin_y,
                               "Global without a map: y of the lower-left corner (m).",
                               range(-1e6, 1e6));
  c.global_frame = declare<std::string>(p, "global_frame", c.global_frame,
                                        "Frame of the grid: map (global) or odom (local).");
  robot_base_frame_ = declare<std::string>(p, "robot_base_frame", "base_link",
                                           "The robot's frame; the rolling window follows it.");
  transform_tolerance_s_ =
      declare<double>(p, "transform_tolerance", 0.3,
                      "Largest gap between a scan's stamp and the tf used for it (s).",
                      range(0.0, 10.0));
  scan_topic_ = declare<std::string>(p, "scan_topic", "/scan", "Laser scans to insert.");
  map_topic_ = declare<std::string>(p, "map_topic", "/map", "The static map (transient local).");
  costmap_topic_ =
      declare<std::string>(p, "costmap_topic", "~/costmap", "Where the costmap is published.");
  update_hz_ = declare<double>(p, "update_frequency", 5.0,
                               "Updates a second besides those after scans (Hz).",
                               range(0.1, 1000.0));
  update_on_scan_ = declare<bool>(p, "update_on_scan", true,
                                  "Also update right after each scan (the scan rate).");
  clear_keeps_blind_zone_ =
      declare<bool>(p, "clear_keeps_blind_zone", true,
                    "~/clear keeps the cells within the last scan's range_min of its laser.");
  publish_hz_ = declare<double>(p, "publish_frequency", 2.0,
                                "Most publications of the costmap a second (Hz).",
                                range(0.1, 1000.0));

  const auto polygon = declare<std::vector<double>>(
      p, "footprint", {}, "Polygon [x0, y0, x1, y1, ...] in base_link (m); empty: a disc.",
      range(-100.0, 100.0));
  const double radius = declare<double>(p, "footprint_radius", 0.3,
                                        "Radius of the disc footprint when no polygon (m).",
                                        range(0.0, 100.0));
  const double padding = declare<double>(p, "footprint_padding", 0.01,
                                         "Added around the footprint (m).", range(0.0, 10.0));
  try {
    c.footprint = polygon.empty() ? veer::core::Footprint::circle(radius, padding)
                                  : veer::core::Footprint::polygon_from_flat(polygon, padding);
  } catch (const std::invalid_argument& e) {
    throw veer::ConfigError("", 0, "footprint",
                            std::string(e.what()) + " (node '" + node().fqn() + "')");
  }

  cm::ObstacleLayerConfig& o = c.obstacle;
  o.enabled = declare<bool>(p, "obstacle_layer.enabled", o.enabled, "Insert laser scans.");
  o.hit_probability = declare<double>(p, "obstacle_layer.hit_probability", o.hit_probability,
                                      "Occupancy a beam's end point adds (> 0.5).",
                                      range(0.5, 1.0));
  o.miss_probability = declare<double>(p, "obstacle_layer.miss_probability", o.miss_probability,
                                       "Occupancy a beam passing through adds (< 0.5).",
                                       range(0.0, 0.5));
  o.clamping_min = declare<double>(p, "obstacle_layer.clamping_min", o.clamping_min,
                                   "Lowest occupancy probability a cell keeps.", range(0.0, 0.5));
  o.clamping_max = declare<double>(p, "obstacle_layer.clamping_max", o.clamping_max,
                                   "Highest occupancy probability a cell keeps.", range(0.5, 1.0));
  o.occupancy_threshold = declare<double>(p, "obstacle_layer.occupancy_threshold",
                                          o.occupancy_threshold,
                                          "Cells above this probability are obstacles.",
                                          range(0.0, 1.0));
  o.obstacle_max_range = declare<double>(p, "obstacle_layer.obstacle_max_range",
                                         o.obstacle_max_range,
                                         "Farthest end point marked as an obstacle (m).",
                                         range(0.0, 1000.0));
  o.raytrace_max_range = declare<double>(p, "obstacle_layer.raytrace_max_range",
                                         o.raytrace_max_range,
                                         "Farthest free space cleared along a beam (m).",
                                         range(0.0, 1000.0));
  o.min_obstacle_height = declare<double>(p, "obstacle_layer.min_obstacle_height",
                                          o.min_obstacle_height,
                                          "Lowest octree cells projected to 2D (m).",
                                          range(-100.0, 100.0));
  o.max_obstacle_height = declare<double>(p, "obstacle_layer.max_obstacle_height",
                                          o.max_obstacle_height,
                                          "Highest octree cells projected to 2D (m).",
                                          range(-100.0, 100.0));
  use_tf_sensor_height_ = declare<bool>(p, "obstacle_layer.use_tf_sensor_height", true,
                                        "Insert at the laser frame's height from tf.");
  sensor_height_ = declare<double>(p, "obstacle_layer.sensor_height", 0.2,
                                   "Height of the scans when not from tf (m).",
                                   range(-100.0, 100.0));

  cm::InflationConfig& i = c.inflation;
  i.enabled = declare<bool>(p, "inflation_layer.enabled", i.enabled, "Inflate obstacles.");
  i.inflation_radius = declare<double>(p, "inflation_layer.inflation_radius", i.inflation_radius,
                                       "How far from obstacles costs reach (m).",
                                       range(0.0, 100.0));
  i.cost_scaling_factor = declare<double>(p, "inflation_layer.cost_scaling_factor",
                                          i.cost_scaling_factor,
                                          "Exponential decay rate of the cost (1/m).",
                                          range(0.0, 1000.0));

  cm::StaticLayerConfig& s = c.static_layer;
  s.enabled = declare<bool>(p, "static_layer.enabled", s.enabled, "Use the static map.");
  s.track_unknown_space = declare<bool>(p, "static_layer.track_unknown_space",
                                        s.track_unknown_space,
                                        "Unknown map cells stay unknown; false: free.");
  s.lethal_threshold = static_cast<int>(
      declare<int64_t>(p, "static_layer.lethal_threshold", s.lethal_threshold,
                       "Map values from here up (0..100) are obstacles.", IntegerRange{1, 100}));
  return c;
}

std::optional<veer::StampedTransform> Costmap::lookup(const std::string& frame, veer::Time stamp,
                                                      std::string& why,
                                                      std::string& kind) const {
  const std::string& target = costmap_->config().global_frame;
  try {
    return tf_buffer_.lookup(target, frame, stamp);
  } catch (const veer::TransformError& e) {
    if (e.kind() != veer::TransformError::Kind::Extrapolation) {
      kind = "frame";
      why = "no transform from '" + frame + "' to '" + target + "': " + e.what();
      return std::nullopt;
    }
  }
  try {
    veer::StampedTransform newest = tf_buffer_.lookup(target, frame, veer::Time{});
    const double gap = std::abs((stamp - newest.stamp).seconds());
    if (gap <= transform_tolerance_s_) return newest;
    std::ostringstream s;
    s << "stamp " << seconds_text(stamp) << " is " << gap << " s from the newest transform from '"
      << frame << "' to '" << target << "' (" << seconds_text(newest.stamp)
      << "), more than transform_tolerance " << transform_tolerance_s_ << " s";
    kind = "stamp";
    why = s.str();
  } catch (const veer::TransformError& e) {
    kind = "frame";
    why = "no transform from '" + frame + "' to '" + target + "': " + e.what();
  }
  return std::nullopt;
}

void Costmap::on_scan(const sensor_msgs::msg::LaserScan& msg) {
  if (!costmap_->config().obstacle.enabled || !lifecycle_->is_active()) return;
  const std::string& topic = scan_sub_->topic();
  cm::LaserScan scan;
  scan.angle_min = msg.angle_min();
  scan.angle_max = msg.angle_max();
  scan.angle_increment = msg.angle_increment();
  scan.range_min = msg.range_min();
  scan.range_max = msg.range_max();
  scan.ranges = msg.ranges();
  const std::string bad = cm::check_scan(scan);
  if (!bad.empty()) {
    warn_throttled("scan-shape", "rejected scan on " + topic + ": " + bad);
    return;
  }
  const veer::Time stamp =
      veer::Time::from_msg(msg.header().stamp().sec(), msg.header().stamp().nanosec());
  std::string why, kind;
  const auto sensor = lookup(msg.header().frame_id(), stamp, why, kind);
  if (!sensor) {
    warn_throttled("scan-" + kind, "rejected scan on " + topic + ": " + why);
    return;
  }
  Eigen::Isometry3d global_from_sensor = sensor->transform;
  if (!use_tf_sensor_height_) global_from_sensor.translation().z() = sensor_height_;
  recentre(stamp);
  try {
    costmap_->insert_scan(scan, global_from_sensor);
  } catch (const std::invalid_argument& e) {
    warn_throttled("scan-insert", "rejected scan on " + topic + ": " + e.what());
    return;
  }
  blind_zone_ = BlindZone{global_from_sensor.translation().head<2>(), scan.range_min};
  cm::CostmapRegistry::instance().observed(node().fqn(), stamp.ns);
  if (update_on_scan_) apply_update();
}

void Costmap::on_map(const nav_msgs::msg::OccupancyGrid& msg) {
  if (!costmap_->config().static_layer.enabled) return;
  const std::string& topic = map_sub_->topic();
  const std::string& global_frame = costmap_->config().global_frame;
  if (msg.header().frame_id() != global_frame) {
    warn_throttled("map", "rejected map on " + topic + ": frame '" + msg.header().frame_id() +
                              "' is not the costmap's global frame '" + global_frame + "'");
    return;
  }
  cm::OccupancyMap map;
  map.width = msg.info().width();
  map.height = msg.info().height();
  map.resolution = decimal(msg.info().resolution());
  map.origin = {msg.info().origin().position().x(), msg.info().origin().position().y()};
  map.data = msg.data();
  try {
    costmap_->set_static_map(std::move(map));
  } catch (const std::invalid_argument& e) {
    warn_throttled("map", "rejected map on " + topic + ": " + e.what());
    return;
  }
  VEER_INFO(node().logger(), "static map " << msg.info().width() << " x " << msg.info().height()
                                           << " at " << msg.info().resolution() << " m");
  apply_update();
}

void Costmap::recentre(veer::Time stamp) {
  if (!costmap_->config().rolling_window) return;
  std::string why, kind;
  const auto base = lookup(robot_base_frame_, stamp, why, kind);
  if (!base) {
    warn_throttled("robot", "cannot place the rolling window: " + why);
    return;
  }
  costmap_->update_origin(base->transform.translation().x(), base->transform.translation().y());
}

void Costmap::on_update_timer() {
  if (!lifecycle_->is_active()) return;
  recentre(veer::Time{});
  apply_update();
}

void Costmap::apply_update() {
  costmap_->update();
  if (offered_version_ == costmap_->version() && offered_version_ != 0) return;
  offered_version_ = costmap_->version();
  cm::CostmapRegistry::instance().publish(node().fqn(), cm::share_view(costmap_->snapshot()),
                                          footprint_);
}

void Costmap::on_publish_timer() {
  if (!lifecycle_->is_active()) return;
  if (published_once_ && published_version_ == costmap_->version()) return;
  publish_grid();
}

void Costmap::publish_grid() {
  const veer::core::GridGeometry& g = costmap_->geometry();
  nav_msgs::msg::OccupancyGrid msg;
  const veer::Time now = node().now();
  msg.header().stamp().sec(now.sec());
  msg.header().stamp().nanosec(now.nanosec());
  msg.header().frame_id(costmap_->config().global_frame);
  msg.info().map_load_time(msg.header().stamp());
  msg.info().resolution(static_cast<float>(g.resolution));
  msg.info().width(static_cast<uint32_t>(g.size_x));
  msg.info().height(static_cast<uint32_t>(g.size_y));
  msg.info().origin().position().x(g.origin.x());
  msg.info().origin().position().y(g.origin.y());
  msg.info().origin().position().z(0.0);
  msg.info().origin().orientation().w(1.0);
  cm::to_occupancy_values(costmap_->costs().data(), costmap_->costs().size(), msg.data());
  costmap_pub_->publish(msg);
  published_version_ = costmap_->version();
  published_once_ = true;
}

void Costmap::clear_entirely() {
  VEER_INFO(node().logger(), "clearing every obstacle");
  costmap_->clear_obstacles();
  apply_update();
  if (lifecycle_->is_active()) publish_grid();
}

void Costmap::clear_for_recovery() {
  if (!clear_keeps_blind_zone_ || !blind_zone_ || !(blind_zone_->range_min > 0.0)) {
    clear_entirely();
    return;
  }
  // Every cell any part of which is nearer the laser than range_min.
  const double radius = blind_zone_->range_min + 0.5 * std::sqrt(2.0) * costmap_->geometry().resolution;
  VEER_INFO(node().logger(), "clearing every obstacle but those within "
                                 << blind_zone_->range_min
                                 << " m of the laser (its range_min: it cannot see them again)");
  costmap_->clear_obstacles_except_within(blind_zone_->sensor, radius);
  apply_update();
  if (lifecycle_->is_active()) publish_grid();
}

void Costmap::warn_throttled(const std::string& kind, const std::string& text) {
  const auto now = std::chrono::steady_clock::now();
  auto it = last_warning_.find(kind);
  if (it != last_warning_.end() && now - it->second < kWarningPeriod) return;
  last_warning_[kind] = now;
  VEER_WARN(node().logger(), text);
}

}  // namespace veer_costmap

VEER_REGISTER_COMPONENT(veer_costmap::Costmap)
