// veer_localization::Amcl: the AMCL particle filter as a component, Nav2's nav2_amcl names.
//
// Topics:
//   subscribes scan (sensor_msgs/LaserScan, sensor data), map (nav_msgs/OccupancyGrid,
//              transient local), initialpose (geometry_msgs/PoseWithCovarianceStamped, as
//              RViz sends it), global_localization (std_msgs/Empty: spread the particles over
//              the map's free space; also global_localization_on_start), tf
//   publishes  amcl_pose (geometry_msgs/PoseWithCovarianceStamped, reliable, transient local),
//              particle_cloud (geometry_msgs/PoseArray), tf (global_frame_id -> odom_frame_id)
// Parameters: declared in the constructor, one line each, defaults as nav2_amcl's (but for
// the recovery alphas, there 0).
// Lifecycle: a managed node (veer_runtime/lifecycle.hpp; autostart). It takes the map in any
// state; scans (so the estimate, amcl_pose and tf) and initial poses only while active, as
// nav2_amcl.
#include <cmath>
#include <geometry_msgs/msg/pose_array.hpp>
#include <geometry_msgs/msg/pose_with_covariance_stamped.hpp>
#include <memory>
#include <nav_msgs/msg/occupancy_grid.hpp>
#include <optional>
#include <sensor_msgs/msg/laser_scan.hpp>
#include <std_msgs/msg/empty.hpp>

#include "veer_localization/amcl.hpp"
#include "veer_localization/ros_conversions.hpp"
#include "veer_runtime/component.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/lifecycle.hpp"
#include "veer_runtime/tf.hpp"

namespace veer_localization {

using veer::FloatingPointRange;
using veer::IntegerRange;
namespace loc = veer::localization;

class Amcl : public veer::Component {
 public:
  explicit Amcl(const veer::ComponentOptions& options) : veer::Component(options) {
    auto& p = node().parameters();
    loc::AmclConfig& c = config_;
    const FloatingPointRange unit{0.0, 1.0}, metres{0.0, 1000.0};
    c.min_particles = static_cast<int>(p.declare<int64_t>("min_particles", 500, "KLD lower bound of the particle count.", IntegerRange{1, 100000}));
    c.max_particles = static_cast<int>(p.declare<int64_t>("max_particles", 2000, "KLD upper bound of the particle count.", IntegerRange{1, 100000}));
    c.pf_err = p.declare<double>("pf_err", 0.05, "KLD error bound.", FloatingPointRange{1e-4, 0.99});
    c.pf_z = p.declare<double>("pf_z", 0.99, "KLD quantile term (used as z, as nav2_amcl).", FloatingPointRange{0.0, 10.0});
    c.update_min_d = p.declare<double>("update_min_d", 0.25, "Filter update after this travel (m).", metres);
    c.update_min_a = p.declare<double>("update_min_a", 0.2, "... or this turn (rad).", FloatingPointRange{0.0, 6.3});
    c.resample_interval = static_cast<int>(p.declare<int64_t>("resample_interval", 1, "Filter updates between resamplings.", IntegerRange{1, 1000}));
    c.recovery_alpha_slow = p.declare<double>("recovery_alpha_slow", 0.001, "Slow likelihood average rate (0: no recovery).", unit);
    c.recovery_alpha_fast = p.declare<double>("recovery_alpha_fast", 0.1, "Fast likelihood average rate (0: no recovery).", unit);
    c.recovery_reset_averages = p.declare<bool>("recovery_reset_averages", true, "Restart the likelihood averages after injecting random particles (nav2_amcl); false: keep injecting while lost.");
    c.lost_fit = p.declare<double>("lost_fit", 0.8, "Lost when the estimate fits fewer than this share of the beams: then update on every scan and inject random particles (0: off, nav2_amcl).", unit);
    c.found_fit = p.declare<double>("found_fit", 0.95, "Lost, found again when the estimate fits at least this share of the beams.", unit);
    c.lost_jitter_xy = p.declare<double>("lost_jitter_xy", 0.05, "Jitter of the particles at each update while lost (m).", FloatingPointRange{0.0, 10.0});
    c.lost_jitter_yaw = p.declare<double>("lost_jitter_yaw", 0.05, "Jitter of the particles at each update while lost (rad).", FloatingPointRange{0.0, 3.2});
    c.lost_candidates = static_cast<int>(p.declare<int64_t>("lost_candidates", 20000, "While lost, random particles are the best of this many uniform poses on the scan (0: uniform).", IntegerRange{0, 10000000}));
    c.noise.alpha1 = p.declare<double>("alpha1", 0.2, "Rotation noise from rotation.", FloatingPointRange{0.0, 10.0});
    c.noise.alpha2 = p.declare<double>("alpha2", 0.2, "Rotation noise from translation.", FloatingPointRange{0.0, 10.0});
    c.noise.alpha3 = p.declare<double>("alpha3", 0.2, "Translation noise from translation.", FloatingPointRange{0.0, 10.0});
    c.noise.alpha4 = p.declare<double>("alpha4", 0.2, "Translation noise from rotation.", FloatingPointRange{0.0, 10.0});
    c.max_beams = static_cast<int>(p.declare<int64_t>("max_beams", 60, "Beams used a scan.", IntegerRange{2, 10000}));
    c.laser_model = p.declare<std::string>("laser_model_type", "likelihood_field", "likelihood_field (nav2_amcl's sum of p^3) or likelihood_field_product.");
    c.z_hit = p.declare<double>("z_hit", 0.5, "Weight of the hit part of the laser model.", unit);
    c.z_rand = p.declare<double>("z_rand", 0.5, "Weight of the random part of the laser model.", unit);
    c.sigma_hit = p.declare<double>("sigma_hit", 0.2, "Std deviation of the hit part (m).", FloatingPointRange{1e-3, 10.0});
    c.laser_likelihood_max_dist = p.declare<double>("laser_likelihood_max_dist", 2.0, "Cap of the distance field (m).", FloatingPointRange{0.01, 100.0});
    c.laser_min_range = p.declare<double>("laser_min_range", -1.0, "Shorter beams ignored (m); -1: the scan's.", FloatingPointRange{-1.0, 1000.0});
    c.laser_max_range = p.declare<double>("laser_max_range", 100.0, "Longer beams ignored (m); -1: the scan's.", FloatingPointRange{-1.0, 1000.0});
    c.min_valid_beams = static_cast<int>(p.declare<int64_t>("min_valid_beams", 10, "Fewer usable beams: no update.", IntegerRange{1, 100000}));
    c.seed = static_cast<uint32_t>(p.declare<int64_t>("seed", 1, "Seed of the filter's random numbers.", IntegerRange{0, 4294967295LL}));
    global_frame_ = p.declare<std::string>("global_frame_id", "map", "The map frame.");
    odom_frame_ = p.declare<std::string>("odom_frame_id", "odom", "The odometry frame.");
    base_frame_ = p.declare<std::string>("base_frame_id", "base_link", "The robot's frame.");
    tf_broadcast_ = p.declare<bool>("tf_broadcast", true, "Publish global_frame_id -> odom_frame_id.");
    tolerance_ = veer::Duration::from_seconds(p.declare<double>("transform_tolerance", 1.0, "Future-dating of the published transform (s).", FloatingPointRange{0.0, 100.0}));
    const bool set_initial = p.declare<bool>("set_initial_pose", false, "Start from initial_pose.* instead of waiting for /initialpose.");
    global_on_start_ = p.declare<bool>("global_localization_on_start", false, "With no initial pose, spread the particles over the map when it arrives (as a global localization request).");
    const double ix = p.declare<double>("initial_pose.x", 0.0, "Initial x (m).", FloatingPointRange{-1e6, 1e6});
    const double iy = p.declare<double>("initial_pose.y", 0.0, "Initial y (m).", FloatingPointRange{-1e6, 1e6});
    const double iyaw = p.declare<double>("initial_pose.yaw", 0.0, "Initial heading (rad).", FloatingPointRange{-10.0, 10.0});
    initial_cov_ = Eigen::Vector3d(0.5 * 0.5, 0.5 * 0.5, 0.26 * 0.26).asDiagonal();  // as RViz
    if (const std::string bad = c.validate(); !bad.empty()) {
      throw veer::ConfigError(node().fqn() + ": " + bad);
    }
    if (set_initial) pending_initial_ = loc::Pose2D{ix, iy, iyaw};

    auto& n = node();
    listener_ = std::make_unique<veer::TransformListener>(n, tf_);
    broadcaster_ = std::make_unique<veer::TransformBroadcaster>(n);
    pose_pub_ = n.create_publisher<geometry_msgs::msg::PoseWithCovarianceStamped>(
        "amcl_pose", veer::qos::default_profile().transient_local());
    cloud_pub_ = n.create_publisher<geometry_msgs::msg::PoseArray>("particle_cloud",
                                                                    veer::qos::default_profile());
    map_sub_ = n.create_subscription<nav_msgs::msg::OccupancyGrid>(
        "map", veer::qos::map(), [this](const nav_msgs::msg::OccupancyGrid& m) { on_map(m); });
    scan_sub_ = n.create_subscription<sensor_msgs::msg::LaserScan>(
        "scan", veer::qos::sensor_data(),
        [this](const sensor_msgs::msg::LaserScan& m) { on_scan(m); });
    initial_sub_ = n.create_subscription<geometry_msgs::msg::PoseWithCovarianceStamped>(
        "initialpose", veer::qos::default_profile(),
        [this](const geometry_msgs::msg::PoseWithCovarianceStamped& m) { on_initial_pose(m); });
    global_sub_ = n.create_subscription<std_msgs::msg::Empty>(
        "global_localization", veer::qos::default_profile(), [this](const std_msgs::msg::Empty&) {
          if (!filter_) return warn("global localization asked before a map arrived: ignored");
          filter_->global_localization();
          VEER_INFO(node().logger(), "global localization: particles over the whole map");
        });
    lifecycle_ = std::make_unique<veer::Lifecycle>(n, veer::LifecycleCallbacks{});
    lifecycle_->start_if_autostart();
  }

 private:
  void on_map(const nav_msgs::msg::OccupancyGrid& m) {
    const loc::OccupancyMap map = loc::ros::from_grid_msg(m);
    if (map.empty() || map.data.size() != static_cast<std::size_t>(map.width) * map.height) {
      return warn("map: " + std::to_string(map.width) + " x " + std::to_string(map.height) +
                  " with " + std::to_string(map.data.size()) + " cells: ignored");
    }
    try {
      if (filter_) {
        filter_->set_map(map);
      } else {
        filter_ = std::make_unique<loc::Amcl>(config_, map);
      }
    } catch (const std::exception& e) {
      return warn(std::string("map rejected: ") + e.what());
    }
    VEER_INFO(node().logger(), "map " << map.width << " x " << map.height << " at "
                                      << map.resolution << " m");
    if (pending_initial_) {
      filter_->initialize(*pending_initial_, initial_cov_);
      pending_initial_.reset();
    } else if (global_on_start_ && filter_->particles().empty()) {
      filter_->global_localization();
      VEER_INFO(node().logger(), "global localization on start: particles over the whole map");
    }
  }

  void on_initial_pose(const geometry_msgs::msg::PoseWithCovarianceStamped& m) {
    if (!lifecycle_->is_active()) {
      return warn(std::string("initialpose while ") + veer::to_string(lifecycle_->state()) +
                  ", not active: ignored");
    }
    const std::string frame = m.header().frame_id();
    if (!frame.empty() && frame != global_frame_) {
      return warn("initialpose in frame '" + frame + "', expected '" + global_frame_ + "': ignored");
    }
    const loc::Pose2D pose = loc::ros::pose_of(m.pose().pose());
    const auto& c = m.pose().covariance();
    Eigen::Matrix3d cov;
    cov << c[0], c[1], c[5], c[6], c[7], c[11], c[30], c[31], c[35];
    if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta) ||
        !cov.allFinite()) {
      return warn("initialpose is not finite: ignored");
    }
    if (cov.diagonal().minCoeff() <= 0.0) cov = initial_cov_;
    if (!filter_) {
      pending_initial_ = pose;
      initial_cov_ = cov;
      return;
    }
    filter_->initialize(pose, cov);
    VEER_INFO(node().logger(), "initial pose " << pose.x << ", " << pose.y << ", " << pose.theta);
  }

  void on_scan(const sensor_msgs::msg::LaserScan& m) {
    if (!lifecycle_->is_active()) return;
    if (!filter_) return warn("scan before a map: waiting for the map");
    const veer::Time stamp = loc::ros::stamp_of(m);
    loc::RangeScan scan;
    loc::Pose2D odom;
    try {
      scan.base_from_laser =
          loc::ros::pose_of(tf_.lookup(base_frame_, m.header().frame_id(), stamp).transform);
      odom = loc::ros::pose_of(tf_.lookup(odom_frame_, base_frame_, stamp).transform);
    } catch (const veer::TransformError& e) {
      return warn(std::string("scan not used, no transform: ") + e.what());
    }
    scan.ranges = m.ranges();
    scan.angle_min = m.angle_min();
    scan.angle_increment = m.angle_increment();
    scan.range_min = m.range_min();
    scan.range_max = m.range_max();
    const loc::AmclStep step = filter_->update(odom, scan);
    if (!step.warning.empty()) warn(step.warning);
    if (step.updated) report_lost(step);
    if (step.updated) publish_estimate(stamp);
    if (tf_broadcast_ && have_estimate_) {
      broadcaster_->send(loc::ros::to_transform(global_frame_, odom_frame_, map_from_odom_,
                                                stamp + tolerance_));
    }
  }

  // Says when the filter judges itself lost and when it has found itself again.
  void report_lost(const loc::AmclStep& step) {
    if (step.lost == was_lost_) return;
    was_lost_ = step.lost;
    if (step.lost) {
      VEER_WARN(node().logger(), "localization lost: the estimate fits "
                                     << step.fit << " of the beams (lost_fit " << config_.lost_fit
                                     << "): updating on every scan, injecting random particles");
    } else {
      VEER_INFO(node().logger(), "localized again: the estimate fits " << step.fit
                                                                              << " of the beams");
    }
  }

  void publish_estimate(veer::Time stamp) {
    const loc::PoseEstimate e = filter_->estimate();
    map_from_odom_ = filter_->map_from_odom();
    have_estimate_ = true;
    geometry_msgs::msg::PoseWithCovarianceStamped msg;
    veer::set_header(msg.header(), stamp, global_frame_);
    msg.pose().pose(loc::ros::to_pose_msg(e.pose));
    auto& c = msg.pose().covariance();
    c.fill(0.0);
    const int idx[3] = {0, 1, 5};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) c[idx[i] * 6 + idx[j]] = e.covariance(i, j);
    }
    pose_pub_->publish(msg);
    geometry_msgs::msg::PoseArray cloud;
    veer::set_header(cloud.header(), stamp, global_frame_);
    for (const auto& p : filter_->particles()) cloud.poses().push_back(loc::ros::to_pose_msg(p.pose));
    cloud_pub_->publish(cloud);
  }

  // At most one warning a second, on the steady clock.
  void warn(const std::string& what) {
    const veer::Time now = veer::Clock::steady_now();
    if (last_warn_ && (now - *last_warn_).seconds() < 1.0) return;
    last_warn_ = now;
    VEER_WARN(node().logger(), what);
  }

  loc::AmclConfig config_;
  std::string global_frame_, odom_frame_, base_frame_;
  bool tf_broadcast_{true};
  bool global_on_start_{false};
  veer::Duration tolerance_{};
  Eigen::Matrix3d initial_cov_;
  std::optional<loc::Pose2D> pending_initial_;
  std::unique_ptr<loc::Amcl> filter_;
  loc::Pose2D map_from_odom_{};
  bool have_estimate_{false};
  bool was_lost_{false};
  std::optional<veer::Time> last_warn_;
  veer::TransformBuffer tf_;
  std::unique_ptr<veer::TransformListener> listener_;
  std::unique_ptr<veer::TransformBroadcaster> broadcaster_;
  std::shared_ptr<veer::Publisher<geometry_msgs::msg::PoseWithCovarianceStamped>> pose_pub_;
  std::shared_ptr<veer::Publisher<geometry_msgs::msg::PoseArray>> cloud_pub_;
  std::shared_ptr<veer::Subscription<nav_msgs::msg::OccupancyGrid>> map_sub_;
  std::shared_ptr<veer::Subscription<sensor_msgs::msg::LaserScan>> scan_sub_;
  std::shared_ptr<veer::Subscription<geometry_msgs::msg::PoseWithCovarianceStamped>> initial_sub_;
  std::shared_ptr<veer::Subscription<std_msgs::msg::Empty>> global_sub_;
  std::unique_ptr<veer::Lifecycle> lifecycle_;
};

}  // namespace veer_localization

VEER_REGISTER_COMPONENT(veer_localization::Amcl)
