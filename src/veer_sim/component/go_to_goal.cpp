// veer_sim::GoToGoal: the simplest controller that can finish a scenario, written for the
// scenario runner's own tests and for trying a world before the navigation stack exists. It
// turns towards the goal and drives straight at it; when an obstacle lies in the corridor
// ahead it stops, and when it stays blocked for stuck_timeout_s it gives up (ABORTED). It
// plans nothing: a goal behind a wall is unreachable for it.
//
// Topics:     subscribes goal_pose (geometry_msgs/PoseStamped), scan (sensor_msgs/LaserScan,
//             sensor data QoS), tf and tf_static; publishes cmd_vel (geometry_msgs/Twist) and
//             navigation/status (veer_msgs/NavigationStatus), default QoS.
// Parameters: declared at the top of the constructor, one line each.
#include <cmath>
#include <limits>
#include <optional>

#include <geometry_msgs/msg/pose_stamped.hpp>
#include <geometry_msgs/msg/twist.hpp>
#include <sensor_msgs/msg/laser_scan.hpp>
#include <veer_msgs/msg/navigation_status.hpp>

#include "veer_runtime/component.hpp"
#include "veer_runtime/tf.hpp"

namespace veer_sim {

class GoToGoal : public veer::Component {
 public:
  explicit GoToGoal(const veer::ComponentOptions& options) : veer::Component(options) {
    auto& p = node().parameters();
    using R = veer::FloatingPointRange;
    const double rate_hz = p.declare<double>("rate_hz", 20.0, "Control cycles per second.",
                                             R{0.1, 1000.0});
    max_v_ = p.declare<double>("max_v", 0.5, "Forward speed (m/s).", R{0.0, 100.0});
    max_w_ = p.declare<double>("max_w", 1.0, "Largest turn rate (rad/s).", R{0.0, 100.0});
    k_heading_ = p.declare<double>("k_heading", 2.0, "Turn rate per radian of heading error.",
                                   R{0.0, 100.0});
    goal_tolerance_ = p.declare<double>("goal_tolerance", 0.1,
                                        "Stops within this distance of the goal (m).",
                                        R{0.0, 100.0});
    stop_distance_ = p.declare<double>(
        "stop_distance", 0.5,
        "Stops for an obstacle this far ahead of base_link (m); 0 turns the check off.",
        R{0.0, 100.0});
    corridor_half_width_ = p.declare<double>(
        "corridor_half_width", 0.3, "Half the width of the corridor checked ahead (m).",
        R{0.0, 100.0});
    stuck_timeout_s_ = p.declare<double>("stuck_timeout_s", 3.0,
                                         "Blocked this long, it gives up (s).", R{0.0, 3600.0});
    input_timeout_s_ = p.declare<double>("input_timeout_s", 0.5,
                                         "Pose or scan older than this stops the robot (s).",
                                         R{0.001, 60.0});
    global_frame_ = p.declare<std::string>("global_frame", "map", "Frame of the goal.");
    base_frame_ = p.declare<std::string>("base_frame", "base_link", "The robot's frame.");

    auto& n = node();
    listener_ = std::make_unique<veer::TransformListener>(n, buffer_);
    cmd_pub_ = n.create_publisher<geometry_msgs::msg::Twist>("cmd_vel", veer::qos::default_profile());
    status_pub_ = n.create_publisher<veer_msgs::msg::NavigationStatus>(
        "navigation/status", veer::qos::default_profile());
    goal_sub_ = n.create_subscription<geometry_msgs::msg::PoseStamped>(
        "goal_pose", veer::qos::default_profile(),
        [this](const geometry_msgs::msg::PoseStamped& m) { on_goal(m); });
    scan_sub_ = n.create_subscription<sensor_msgs::msg::LaserScan>(
        "scan", veer::qos::sensor_data(),
        [this](const sensor_msgs::msg::LaserScan& m) { on_scan(m); });
    timer_ = n.create_timer(veer::Duration::from_seconds(1.0 / rate_hz), [this] { tick(); });
  }

 private:
  enum class State { Idle, Driving, Succeeded, Aborted };

  void on_goal(const geometry_msgs::msg::PoseStamped& m) {
    const auto& pos = m.pose().position();
    if (!std::isfinite(pos.x()) || !std::isfinite(pos.y())) {
      VEER_WARN(node().logger(), "goal_pose: ignoring a goal with a non-finite position");
      return;
    }
    if (!m.header().frame_id().empty() && m.header().frame_id() != global_frame_) {
      VEER_WARN(node().logger(), "goal_pose: ignoring a goal in frame '" << m.header().frame_id()
                                     << "'; it must be in '" << global_frame_ << "'");
      return;
    }
    goal_ = m;
    state_ = State::Driving;
    blocked_since_.reset();
    VEER_INFO(node().logger(), "goal (" << pos.x() << ", " << pos.y() << ")");
    publish_status(veer_msgs::msg::NavigationStatus_Constants::CONTROLLING, "");
  }

  void on_scan(const sensor_msgs::msg::LaserScan& m) {
    const size_t n = m.ranges().size();
    if (n == 0 || !std::isfinite(m.angle_increment())) return;
    // The beams' end points in base_link; a scan whose frame tf does not know is dropped.
    Eigen::Isometry3d base_laser;
    try {
      base_laser = buffer_.lookup(base_frame_, m.header().frame_id(), veer::Time{0}).transform;
    } catch (const veer::TransformError& e) {
      warn("scan: dropped, no transform to '" + base_frame_ + "': " + e.what());
      return;
    }
    blocked_now_ = false;
    for (size_t i = 0; i < n; ++i) {
      float r = m.ranges()[i];
      // REP 117: -inf is something nearer than range_min, +inf nothing within range_max.
      if (r == -std::numeric_limits<float>::infinity()) r = m.range_min();
      if (!std::isfinite(r) || r < m.range_min() || r > m.range_max()) continue;
      const double a = m.angle_min() + static_cast<double>(i) * m.angle_increment();
      const Eigen::Vector3d q = base_laser * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.0);
      if (q.x() > 0.0 && q.x() < stop_distance_ && std::abs(q.y()) < corridor_half_width_) {
        blocked_now_ = true;
        break;
      }
    }
    last_scan_ = node().now();
  }

  void tick() {
    if (state_ != State::Driving) return;
    const veer::Time now = node().now();
    veer::StampedTransform pose;
    try {
      pose = buffer_.lookup(global_frame_, base_frame_, veer::Time{0});
    } catch (const veer::TransformError& e) {
      stop("no pose: " + std::string(e.what()));
      return;
    }
    if ((now - pose.stamp).seconds() > input_timeout_s_) {
      stop("pose is stale (" + std::to_string((now - pose.stamp).seconds()) + " s old)");
      return;
    }
    const Eigen::Vector3d t = pose.transform.translation();
    const Eigen::Matrix3d rot = pose.transform.linear();
    const double yaw = std::atan2(rot(1, 0), rot(0, 0));
    const double dx = goal_->pose().position().x() - t.x();
    const double dy = goal_->pose().position().y() - t.y();
    const double dist = std::hypot(dx, dy);
    if (dist <= goal_tolerance_) {
      send(0.0, 0.0);
      state_ = State::Succeeded;
      publish_status(veer_msgs::msg::NavigationStatus_Constants::SUCCEEDED, "", dist);
      return;
    }
    if (stop_distance_ > 0.0) {
      if (!last_scan_ || (now - *last_scan_).seconds() > input_timeout_s_) {
        stop("no recent scan");
        return;
      }
      if (blocked_now_) {
        if (!blocked_since_) blocked_since_ = now;
        send(0.0, 0.0);
        if ((now - *blocked_since_).seconds() >= stuck_timeout_s_) {
          state_ = State::Aborted;
          publish_status(veer_msgs::msg::NavigationStatus_Constants::ABORTED,
                         "blocked by an obstacle ahead for " + std::to_string(stuck_timeout_s_) +
                             " s",
                         dist);
        }
        return;
      }
      blocked_since_.reset();
    }
    const double error = std::remainder(std::atan2(dy, dx) - yaw, 2.0 * M_PI);
    const double w = std::clamp(k_heading_ * error, -max_w_, max_w_);
    // Drive only when roughly facing the goal, and slow down on the last metre.
    const double v = max_v_ * std::max(0.0, std::cos(error)) * std::min(1.0, dist);
    send(std::abs(error) < M_PI / 3 ? v : 0.0, w);
  }

  void stop(const std::string& why) {
    send(0.0, 0.0);
    warn("stopping: " + why);
  }

  void send(double v, double w) {
    geometry_msgs::msg::Twist m;
    m.linear().x(v);
    m.angular().z(w);
    cmd_pub_->publish(m);
  }

  void publish_status(uint8_t state, const std::string& reason, double remaining = 0.0) {
    veer_msgs::msg::NavigationStatus m;
    const veer::Time now = node().now();
    m.header().stamp().sec(now.sec());
    m.header().stamp().nanosec(now.nanosec());
    m.header().frame_id(global_frame_);
    m.state(state);
    m.reason(reason);
    if (goal_) m.goal(*goal_);
    m.distance_remaining(remaining);
    status_pub_->publish(m);
  }

  // At most one warning a second, on the steady clock.
  void warn(const std::string& what) {
    const veer::Time now = veer::Clock::steady_now();
    if (last_warn_ && (now - *last_warn_).seconds() < 1.0) return;
    last_warn_ = now;
    VEER_WARN(node().logger(), what);
  }

  double max_v_, max_w_, k_heading_, goal_tolerance_, stop_distance_, corridor_half_width_;
  double stuck_timeout_s_, input_timeout_s_;
  std::string global_frame_, base_frame_;

  veer::TransformBuffer buffer_;
  std::unique_ptr<veer::TransformListener> listener_;
  std::shared_ptr<veer::Publisher<geometry_msgs::msg::Twist>> cmd_pub_;
  std::shared_ptr<veer::Publisher<veer_msgs::msg::NavigationStatus>> status_pub_;
  std::shared_ptr<veer::Subscription<geometry_msgs::msg::PoseStamped>> goal_sub_;
  std::shared_ptr<veer::Subscription<sensor_msgs::msg::LaserScan>> scan_sub_;
  std::shared_ptr<veer::Timer> timer_;

  State state_{State::Idle};
  std::optional<geometry_msgs::msg::PoseStamped> goal_;
  std::optional<veer::Time> last_scan_;
  std::optional<veer::Time> blocked_since_;
  std::optional<veer::Time> last_warn_;
  bool blocked_now_{false};
};

}  // namespace veer_sim

VEER_REGISTER_COMPONENT(veer_sim::GoToGoal)
