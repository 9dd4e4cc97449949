// veer_slam::Slam: Hector-style SLAM as a component. Each scan is matched against the map
// (odometry from tf as the initial guess when use_odometry); the map is published at
// map_publish_period and map -> odom on tf after every scan.
//
// Topics:
//   subscribes scan (sensor_msgs/LaserScan, sensor data), tf (odom -> base_link,
//              base_link -> the scan's frame)
//   publishes  map (nav_msgs/OccupancyGrid, reliable, transient local, depth 1),
//              tf (map -> odom)
// Parameters: declared in the constructor, one line each.
#include <cmath>
#include <memory>
#include <nav_msgs/msg/occupancy_grid.hpp>
#include <optional>
#include <sensor_msgs/msg/laser_scan.hpp>

#include "veer_localization/ros_conversions.hpp"
#include "veer_runtime/component.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/tf.hpp"
#include "veer_slam/hector_slam.hpp"

namespace veer_slam {

using veer::FloatingPointRange;
using veer::IntegerRange;
namespace conv = veer::localization::ros;
using veer::localization::Pose2D;

class Slam : public veer::Component {
 public:
  explicit Slam(const veer::ComponentOptions& options) : veer::Component(options) {
    auto& p = node().parameters();
    veer::slam::HectorSlamConfig& c = config_;
    c.resolution = p.declare<double>("resolution", 0.05, "Finest map cell (m).", FloatingPointRange{0.005, 1.0});
    c.levels = static_cast<int>(p.declare<int64_t>("map_levels", 4, "Map levels, each twice as coarse.", IntegerRange{1, 8}));
    c.map_size = p.declare<double>("map_size", 100.0, "Edge of the square map (m).", FloatingPointRange{1.0, 1000.0});
    c.laser_min_range = p.declare<double>("laser_min_range", 0.1, "Shorter beams ignored (m).", FloatingPointRange{0.0, 100.0});
    c.laser_max_range = p.declare<double>("laser_max_range", 30.0, "Longer beams ignored (m).", FloatingPointRange{0.01, 1000.0});
    c.min_valid_beams = static_cast<int>(p.declare<int64_t>("min_valid_beams", 30, "A scan with fewer usable beams is not used.", IntegerRange{3, 100000}));
    c.map_update_distance = p.declare<double>("map_update_distance_thresh", 0.25, "Map update after this travel (m).", FloatingPointRange{0.0, 100.0});
    c.map_update_angle = p.declare<double>("map_update_angle_thresh", 0.25, "... or this turn (rad).", FloatingPointRange{0.0, 6.3});
    c.iterations_per_level = static_cast<int>(p.declare<int64_t>("iterations_per_level", 30, "Gauss-Newton steps a level at most.", IntegerRange{1, 1000}));
    c.odometry_translation_weight = p.declare<double>("odometry_translation_weight", 1.0, "Pull of the odometry guess in matching (1/m).", FloatingPointRange{0.0, 1000.0});
    c.odometry_rotation_weight = p.declare<double>("odometry_rotation_weight", 0.2, "Pull of the odometry heading in matching (1/rad).", FloatingPointRange{0.0, 1000.0});
    c.max_correction_m = p.declare<double>("max_correction", 0.6, "A match further from the odometry guess is rejected (m).", FloatingPointRange{0.0, 100.0});
    c.max_correction_rad = p.declare<double>("max_correction_angle", 0.6, "... or turned more (rad).", FloatingPointRange{0.0, 6.3});
    c.max_odom_step_m = p.declare<double>("max_odom_step", 2.0, "An odometry step between scans past this is a jump (m).", FloatingPointRange{0.0, 1000.0});
    c.max_odom_step_rad = p.declare<double>("max_odom_step_angle", 1.5, "... or turning past this (rad).", FloatingPointRange{0.0, 6.3});
    use_odometry_ = p.declare<bool>("use_odometry", true, "Odometry from tf as the matcher's initial guess.");
    map_frame_ = p.declare<std::string>("map_frame", "map", "The map frame.");
    odom_frame_ = p.declare<std::string>("odom_frame", "odom", "The odometry frame.");
    base_frame_ = p.declare<std::string>("base_frame", "base_link", "The robot's frame.");
    map_margin_ = p.declare<double>("map_publish_margin", 0.25, "Unknown margin round the known cells in the published map (m): wider lets a goal beyond what was seen lie on the map.", FloatingPointRange{0.0, 1000.0});
    const double period = p.declare<double>("map_publish_period", 2.0, "Map publishing period (s).", FloatingPointRange{0.01, 3600.0});
    tolerance_ = veer::Duration::from_seconds(p.declare<double>("transform_tolerance", 0.1, "Future-dating of map -> odom (s).", FloatingPointRange{0.0, 10.0}));
    const bool set_initial = p.declare<bool>("set_initial_pose", false, "Put the robot at initial_pose.* in the map at the first scan (else the map starts where odometry is).");
    const double ix = p.declare<double>("initial_pose.x", 0.0, "The robot's x in the map at the first scan (m).", FloatingPointRange{-1e6, 1e6});
    const double iy = p.declare<double>("initial_pose.y", 0.0, "... its y (m).", FloatingPointRange{-1e6, 1e6});
    const double iyaw = p.declare<double>("initial_pose.yaw", 0.0, "... its heading (rad).", FloatingPointRange{-10.0, 10.0});
    if (set_initial) initial_pose_ = Pose2D{ix, iy, iyaw};
    if (const std::string bad = c.validate(); !bad.empty()) {
      throw veer::ConfigError(node().fqn() + ": " + bad);
    }
    slam_ = std::make_unique<veer::slam::HectorSlam>(config_);

    auto& n = node();
    listener_ = std::make_unique<veer::TransformListener>(n, tf_);
    broadcaster_ = std::make_unique<veer::TransformBroadcaster>(n);
    map_pub_ = n.create_publisher<nav_msgs::msg::OccupancyGrid>("map", veer::qos::map());
    scan_sub_ = n.create_subscription<sensor_msgs::msg::LaserScan>(
        "scan", veer::qos::sensor_data(),
        [this](const sensor_msgs::msg::LaserScan& m) { on_scan(m); });
    map_timer_ = n.create_timer(veer::Duration::from_seconds(period), [this] { publish_map(); });
  }

 private:
  void on_scan(const sensor_msgs::msg::LaserScan& m) {
    const veer::Time stamp = conv::stamp_of(m);
    Pose2D base_from_laser, odom_from_base;
    try {
      base_from_laser = conv::pose_of(tf_.lookup(base_frame_, m.header().frame_id(), stamp).transform);
      odom_from_base = conv::pose_of(tf_.lookup(odom_frame_, base_frame_, stamp).transform);
    } catch (const veer::TransformError& e) {
      return warn(std::string("scan not used, no transform: ") + e.what());
    }
    if (!started_) {
      // The map frame starts where odometry is (map -> odom is identity until matching moves
      // it), or with set_initial_pose where the robot is said to be (a known start).
      slam_->set_initial_pose(initial_pose_ ? *initial_pose_ * base_from_laser
                                            : odom_from_base * base_from_laser);
      started_ = true;
    }
    veer::slam::LaserScan2D scan;
    scan.ranges = m.ranges();
    scan.angle_min = m.angle_min();
    scan.angle_increment = m.angle_increment();
    scan.range_min = m.range_min();
    scan.range_max = m.range_max();
    std::optional<Pose2D> odom;
    if (use_odometry_) odom = odom_from_base * base_from_laser;
    const veer::slam::SlamStep step = slam_->process(scan, odom);
    if (!step.warning.empty()) warn(step.warning);
    const Pose2D map_from_base = step.pose * base_from_laser.inverse();
    map_from_odom_ = map_from_base * odom_from_base.inverse();
    broadcaster_->send(conv::to_transform(map_frame_, odom_frame_, map_from_odom_, stamp + tolerance_));
    if (step.map_updated) map_dirty_ = true;
  }

  void publish_map() {
    if (!map_dirty_) return;
    map_dirty_ = false;
    map_pub_->publish(conv::to_grid_msg(slam_->occupancy_map(static_cast<int>(std::lround(map_margin_ / config_.resolution))), node().now(), map_frame_));
  }

  // At most one warning a second, on the steady clock.
  void warn(const std::string& what) {
    const veer::Time now = veer::Clock::steady_now();
    if (last_warn_ && (now - *last_warn_).seconds() < 1.0) return;
    last_warn_ = now;
    VEER_WARN(node().logger(), what);
  }

  veer::slam::HectorSlamConfig config_;
  std::unique_ptr<veer::slam::HectorSlam> slam_;
  bool use_odometry_{true}, started_{false}, map_dirty_{false};
  std::string map_frame_, odom_frame_, base_frame_;
  veer::Duration tolerance_{};
  Pose2D map_from_odom_{};
  std::optional<Pose2D> initial_pose_;
  double map_margin_{0.25};
  std::optional<veer::Time> last_warn_;
  veer::TransformBuffer tf_;
  std::unique_ptr<veer::TransformListener> listener_;
  std::unique_ptr<veer::TransformBroadcaster> broadcaster_;
  std::shared_ptr<veer::Publisher<nav_msgs::msg::OccupancyGrid>> map_pub_;
  std::shared_ptr<veer::Subscription<sensor_msgs::msg::LaserScan>> scan_sub_;
  std::shared_ptr<veer::Timer> map_timer_;
};

}  // namespace veer_slam

VEER_REGISTER_COMPONENT(veer_slam::Slam)
