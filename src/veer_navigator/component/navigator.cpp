// veer_navigator::Navigator: goal handling and the plan -> follow -> goal check cycle, with
// recoveries, as a component. Goals come as navigate_to_pose action goals (Nav2's
// nav2_msgs/action/NavigateToPose); a pose on goal_pose is sent to that action by the
// navigator's own client, as Nav2's bt_navigator does, so both are the same. Every goal is
// accepted, then checked (finite, a unit quaternion or none, a frame with a transform to the
// global costmap's, inside that costmap, not in an obstacle, not in unknown space): a good goal
// preempts the current one (which ends ABORTED, as Nav2's servers end a preempted goal); a
// refused goal ends ABORTED with Nav2's error code and a REJECTED status that says why, and a
// goal already running goes on. A cancel stops the robot and ends the goal CANCELED. While a
// goal runs, its feedback (pose, navigation time, estimated time remaining, recoveries,
// distance remaining) goes out with each status; its result carries Nav2 Jazzy's error code
// (nav2_error_codes.hpp) and the reason.
//
// The navigator is a managed node (veer_runtime/lifecycle.hpp; autostart: configured and
// activated at start): it takes goals only while active; deactivating it cancels the running
// goal (ABORTED: "the navigator was deactivated"), and the status then leaves CONTROLLING, so the
// controller stops the robot.
//
// The planner and the controller (use_navigator: true) take their orders from the status:
// the planner plans for the status's goal when the state turns to PLANNING, the controller
// drives only while it is CONTROLLING. During a rotate or back-up recovery the navigator
// itself publishes cmd_vel. While CONTROLLING the status's reason carries the controller's
// stop_reason from dwa/diagnostics ("controller stopped: no odometry for 0.5 s"); a stop on a
// missing or stale input pauses the progress check and, after input_fault_timeout, aborts.
//
// It also serves Nav2's follow_waypoints (waypoint_follower.hpp) and navigate_through_poses
// (through_poses.hpp), over its own navigate_to_pose.
//
// Actions: serves navigate_to_pose (nav2_msgs/action/NavigateToPose),
//          follow_waypoints (nav2_msgs/action/FollowWaypoints),
//          navigate_through_poses (nav2_msgs/action/NavigateThroughPoses)
// Services: the lifecycle services of the node (~/get_state, ~/change_state, ...)
// Topics:
//   subscribes goal_pose (geometry_msgs/PoseStamped), navigation/cancel (std_msgs/Empty),
//              plan (nav_msgs/Path), planner/status (veer_msgs/PlannerStatus),
//              dwa/diagnostics (veer_msgs/DwaDiagnostics: why the controller stops, read by
//              veer_navigator/controller_report.hpp), tf
//   publishes  navigation/status (veer_msgs/NavigationStatus; on every change, at
//              status_rate_hz while a goal is active, once a second otherwise), cmd_vel (geometry_msgs/Twist or TwistStamped, recoveries
//              only), local_costmap/clear (std_msgs/Empty, the clear recovery)
// The global and local costmaps are read in-process from veer_costmap's registry (goal
// checks, and the collision checks of the recovery motions).
// Parameters: declared in the constructor, one line each.
#include <algorithm>
#include <cmath>
#include <optional>

#include <geometry_msgs/msg/pose_stamped.hpp>
#include <nav2_msgs/action/navigate_to_pose.hpp>
#include <nav_msgs/msg/path.hpp>
#include <std_msgs/msg/empty.hpp>
#include <veer_msgs/msg/dwa_diagnostics.hpp>
#include <veer_msgs/msg/navigation_status.hpp>
#include <veer_msgs/msg/planner_status.hpp>

#include "veer_core/footprint_checker.hpp"
#include "veer_costmap/costmap_registry.hpp"
#include "veer_navigator/goal_check.hpp"
#include "veer_navigator/nav2_error_codes.hpp"
#include "component_support.hpp"
#include "through_poses.hpp"
#include "waypoint_follower.hpp"
#include "veer_navigator/navigator.hpp"
#include "veer_runtime/action_client.hpp"
#include "veer_runtime/action_server.hpp"
#include "veer_runtime/cmd_vel.hpp"
#include "veer_runtime/component.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/lifecycle.hpp"
#include "veer_runtime/tf.hpp"

namespace veer_navigator {

using veer::FloatingPointRange;
using veer::nav::State;
namespace K = veer_msgs::msg;
using NavigateToPose = nav2_msgs::action::NavigateToPose;
using NavHandle = veer::ServerGoalHandle<NavigateToPose>;

namespace {

// controller_report.hpp reads dwa/diagnostics' state by these values.
using CS = veer::nav::ControllerState;
namespace DC = K::DwaDiagnostics_Constants;
static_assert(static_cast<uint8_t>(CS::kDriving) == DC::STATE_DRIVING &&
              static_cast<uint8_t>(CS::kInputStop) == DC::STATE_INPUT_STOP &&
              static_cast<uint8_t>(CS::kBlocked) == DC::STATE_BLOCKED &&
              static_cast<uint8_t>(CS::kEvading) == DC::STATE_EVADING &&
              static_cast<uint8_t>(CS::kTurningAtGoal) == DC::STATE_TURNING_AT_GOAL &&
              static_cast<uint8_t>(CS::kAtGoal) == DC::STATE_AT_GOAL,
              "veer::nav::ControllerState must match veer_msgs/DwaDiagnostics' STATE_ constants");

// How far a plan's end may be from the goal (m): the planner may move a blocked goal within
// its goal_tolerance (0.5 m).
constexpr double kPlanGoalSlack = 1.0;

NavigateToPose::Result result_of(uint16_t code, const std::string& why) {
  NavigateToPose::Result r;
  r.error_code(code);
  r.error_msg(why);
  return r;
}

uint8_t to_msg(State s) {
  switch (s) {
    case State::kIdle: return K::NavigationStatus_Constants::IDLE;
    case State::kPlanning: return K::NavigationStatus_Constants::PLANNING;
    case State::kControlling: return K::NavigationStatus_Constants::CONTROLLING;
    case State::kRecovering: return K::NavigationStatus_Constants::RECOVERING;
    case State::kSucceeded: return K::NavigationStatus_Constants::SUCCEEDED;
    case State::kAborted: return K::NavigationStatus_Constants::ABORTED;
    case State::kStopped: return K::NavigationStatus_Constants::STOPPED;
  }
  return K::NavigationStatus_Constants::IDLE;
}

}  // namespace

class Navigator : public veer::Component {
 public:
  explicit Navigator(const veer::ComponentOptions& options) : veer::Component(options) {
    auto& p = node().parameters();
    const FloatingPointRange positive{1e-6, 1e6};
    veer::nav::NavigatorConfig c;
    c.xy_goal_tolerance = p.declare<double>("xy_goal_tolerance", c.xy_goal_tolerance,
                                            "Goal reached within this distance (m).", positive);
    c.yaw_goal_tolerance = p.declare<double>(
        "yaw_goal_tolerance", c.yaw_goal_tolerance,
        "And within this heading, for goals with an orientation (rad).", FloatingPointRange{1e-6, 7.0});
    c.progress_radius = p.declare<double>("progress_radius", c.progress_radius,
                                          "The robot must move this far (m) ...", positive);
    c.progress_time = p.declare<double>("progress_time", c.progress_time,
                                        "... within this long, or it is stuck (s).", positive);
    c.controller_patience = p.declare<double>(
        "controller_patience", c.controller_patience,
        "Stuck after the controller finds no admissible velocity this long (s).", positive);
    c.plan_timeout = p.declare<double>("plan_timeout", c.plan_timeout,
                                       "Abort when no plan comes this long after asking (s).", positive);
    c.input_fault_timeout = p.declare<double>(
        "input_fault_timeout", c.input_fault_timeout,
        "Abort when the controller stands stopped on its inputs (a sensor fault) this long (s).",
        positive);
    const auto names = p.declare<std::vector<std::string>>(
        "recoveries", {"clear_local_costmap", "rotate", "back_up", "replan"},
        "Recoveries in the order they run: clear_local_costmap, rotate, back_up, replan.");
    c.recoveries.clear();
    for (const auto& n : names) {
      try {
        c.recoveries.push_back(veer::nav::parse_recovery(n));
      } catch (const std::invalid_argument& e) {
        throw veer::ConfigError(node().fqn() + ": 'recoveries': " + e.what());
      }
    }
    c.rotate_angle = p.declare<double>("rotate_angle", c.rotate_angle,
                                       "Turn of the rotate recovery (rad).", FloatingPointRange{1e-3, 6.3});
    c.rotate_speed = p.declare<double>("rotate_speed", c.rotate_speed,
                                       "Turn rate of the rotate recovery (rad/s).", positive);
    c.back_up_distance = p.declare<double>("back_up_distance", c.back_up_distance,
                                           "Distance of the back-up recovery (m).", positive);
    c.back_up_speed = p.declare<double>("back_up_speed", c.back_up_speed,
                                        "Reverse speed of the back-up recovery (m/s).", positive);
    c.recovery_timeout = p.declare<double>("recovery_timeout", c.recovery_timeout,
                                           "Longest time of a recovery motion (s).", positive);
    c.collision_lookahead = p.declare<double>(
        "collision_lookahead", c.collision_lookahead,
        "A recovery motion checks the pose this far ahead (s).", FloatingPointRange{0.0, 10.0});
    c.recovery_clearance = p.declare<double>(
        "recovery_clearance", c.recovery_clearance,
        "A recovery motion keeps this clearance, or gains clearance (m).", FloatingPointRange{0.0, 10.0});
    global_frame_ = p.declare<std::string>("global_frame", "map", "Frame of the goals and the plan.");
    base_frame_ = p.declare<std::string>("robot_base_frame", "base_link", "The robot's frame.");
    global_costmap_ = p.declare<std::string>("global_costmap", "/global_costmap",
                                             "Global costmap component for the goal checks.");
    local_costmap_ = p.declare<std::string>("local_costmap", "/local_costmap",
                                            "Local costmap component for the recovery motions.");
    allow_unknown_ = p.declare<bool>("allow_unknown_goal", false, "Accept goals in unknown space.");
    goal_wait_s_ = p.declare<double>(
        "goal_wait_s", 2.0, "Wait this long for a costmap or transform a new goal needs (s).",
        FloatingPointRange{0.0, 600.0});
    pose_timeout_s_ = p.declare<double>("pose_timeout_s", 0.5,
                                        "A robot pose older than this is unknown (s).", positive);
    const double rate = p.declare<double>("frequency", 20.0, "Steps a second (Hz).",
                                          FloatingPointRange{1.0, 1000.0});
    status_period_s_ = 1.0 / p.declare<double>("status_rate_hz", 10.0,
                                                "Status messages a second while a goal is active (Hz).",
                                                FloatingPointRange{0.1, 1000.0});
    stamped_ = p.declare<bool>("cmd_vel_stamped", false, "Publish TwistStamped on cmd_vel.");
    try {
      nav_ = std::make_unique<veer::nav::Navigator>(c);
    } catch (const std::invalid_argument& e) {
      throw veer::ConfigError(node().fqn() + ": " + e.what());
    }

    auto& n = node();
    listener_ = std::make_unique<veer::TransformListener>(n, tf_);
    status_pub_ = n.create_publisher<K::NavigationStatus>("navigation/status", veer::qos::default_profile());
    clear_pub_ = n.create_publisher<std_msgs::msg::Empty>("local_costmap/clear", veer::qos::default_profile());
    cmd_ = std::make_unique<veer::CmdVelPublisher>(n, "cmd_vel", stamped_, base_frame_);
    nav_server_ = veer::create_action_server<NavigateToPose>(
        n, "navigate_to_pose",
        [this](const veer::GoalId&, const NavigateToPose::Goal&) {
          if (lifecycle_ && lifecycle_->is_active()) return veer::GoalResponse::Accept;
          VEER_WARN(node().logger(), "navigate_to_pose goal rejected: the navigator is "
                                         << (lifecycle_ ? veer::to_string(lifecycle_->state())
                                                        : "starting")
                                         << ", not active");
          return veer::GoalResponse::Reject;
        },
        [](const std::shared_ptr<NavHandle>&) { return veer::CancelResponse::Accept; },
        [this](const std::shared_ptr<NavHandle>& h) { on_accepted(h); });
    self_client_ = veer::create_action_client<NavigateToPose>(n, "navigate_to_pose");
    waypoints_ = std::make_unique<WaypointFollower>(n, self_client_);
    through_poses_ = std::make_unique<ThroughPoses>(n, self_client_);
    goal_sub_ = n.create_subscription<geometry_msgs::msg::PoseStamped>(
        "goal_pose", veer::qos::default_profile(), [this](const geometry_msgs::msg::PoseStamped& m) {
          NavigateToPose::Goal g;
          g.pose(m);
          self_client_->async_send_goal(g, {});
        });
    cancel_sub_ = n.create_subscription<std_msgs::msg::Empty>(
        "navigation/cancel", veer::qos::default_profile(), [this](const std_msgs::msg::Empty&) {
          nav_->cancel("cancelled on navigation/cancel", now_s());
          pending_.reset();
          if (pending_handle_ && pending_handle_->is_active()) {
            pending_handle_->abort(result_of(veer::nav::nav2_error::kNone,
                                             "cancelled on navigation/cancel"));
          }
          pending_handle_.reset();
          tick();
        });
    plan_sub_ = n.create_subscription<nav_msgs::msg::Path>(
        "plan", veer::qos::default_profile(), [this](const nav_msgs::msg::Path& m) { on_plan(m); });
    planner_sub_ = n.create_subscription<K::PlannerStatus>(
        "planner/status", veer::qos::default_profile(), [this](const K::PlannerStatus& m) {
          if (!m.succeeded() && veer::nav::is_active(nav_->state())) {
            nav_->on_plan_failed(m.reason(), now_s());
            tick();
          }
        });
    diag_sub_ = n.create_subscription<K::DwaDiagnostics>(
        "dwa/diagnostics", veer::qos::default_profile(), [this](const K::DwaDiagnostics& m) {
          nav_->on_controller_cycle(
              veer::nav::classify_controller_cycle(m.state(), m.stop_reason()),
              now_s());
        });
    timer_ = n.create_timer(veer::Duration::from_seconds(1.0 / rate), [this] { tick(); });
    veer::LifecycleCallbacks callbacks;
    callbacks.on_deactivate = [this] {
      deactivate();
      return veer::CallbackReturn::Success;
    };
    lifecycle_ = std::make_unique<veer::Lifecycle>(n, callbacks);
    lifecycle_->start_if_autostart();
  }

 private:
  double now_s() const { return node().now().seconds(); }

  // ------------------------------------------------------------------ goals

  // A navigate_to_pose goal was accepted: it is checked next; a goal still being checked is
  // dropped for it.
  void on_accepted(const std::shared_ptr<NavHandle>& h) {
    h->execute();
    if (pending_handle_ && pending_handle_->is_active()) {
      pending_handle_->abort(result_of(veer::nav::nav2_error::kNone,
                                       "preempted by a newer goal before it was checked"));
    }
    pending_handle_ = h;
    pending_.reset();
    on_goal(h->goal().pose());
  }

  void on_goal(const geometry_msgs::msg::PoseStamped& m) {
    const auto& q = m.pose().position();
    const auto& o = m.pose().orientation();
    if (!std::isfinite(q.x()) || !std::isfinite(q.y()) || !std::isfinite(q.z())) {
      return reject(m, "the goal's position is not finite");
    }
    if (!std::isfinite(o.x()) || !std::isfinite(o.y()) || !std::isfinite(o.z()) || !std::isfinite(o.w())) {
      return reject(m, "the goal's orientation is not finite");
    }
    const double norm = std::sqrt(o.x() * o.x() + o.y() * o.y() + o.z() * o.z() + o.w() * o.w());
    if (norm != 0.0 && std::abs(norm - 1.0) > 1e-3) {
      return reject(m, "the goal's orientation is not a unit quaternion (its norm is " +
                           std::to_string(norm) + "; all zeros means any heading)");
    }
    pending_ = m;
    if (pending_->header().frame_id().empty()) pending_->header().frame_id(global_frame_);
    pending_since_ = now_s();
    try_pending();
  }

  // Checks the pending goal; it waits up to goal_wait_s for the costmap and the transform.
  void try_pending() {
    if (!pending_) return;
    const geometry_msgs::msg::PoseStamped m = *pending_;
    const bool may_wait = now_s() - pending_since_ < goal_wait_s_;
    const auto view = veer::costmap::CostmapRegistry::instance().find(global_costmap_);
    if (!view || view->empty()) {
      if (may_wait) return;
      pending_.reset();
      return reject(m, "there is no global costmap '" + global_costmap_ + "' to check the goal against");
    }
    if (view->frame_id() != global_frame_) {
      pending_.reset();
      return reject(m, "the global costmap is in '" + view->frame_id() + "', not in global_frame '" +
                           global_frame_ + "'");
    }
    veer::StampedTransform t;
    try {
      t = tf_.lookup(global_frame_, m.header().frame_id(), veer::Time{0});
    } catch (const veer::TransformError& e) {
      if (may_wait) return;
      pending_.reset();
      return reject(m, "the goal's frame '" + m.header().frame_id() + "' has no transform to '" +
                           global_frame_ + "': " + e.what());
    }
    pending_.reset();
    const auto& q = m.pose().position();
    const auto& o = m.pose().orientation();
    const Eigen::Vector3d g = t.transform * Eigen::Vector3d(q.x(), q.y(), q.z());
    veer::nav::Goal goal{g.x(), g.y(), std::nullopt};
    if (o.x() != 0.0 || o.y() != 0.0 || o.z() != 0.0 || o.w() != 0.0) {
      const double yaw = std::atan2(2.0 * (o.w() * o.z() + o.x() * o.y()),
                                    1.0 - 2.0 * (o.y() * o.y() + o.z() * o.z()));
      goal.yaw = veer::nav::angle_diff(yaw + veer::yaw_of(t.transform), 0.0);
    }
    if (const std::string bad = veer::nav::check_goal(*view, goal.x, goal.y, allow_unknown_); !bad.empty()) {
      return reject(m, bad);
    }
    // The goal as the planner and controller will read it: in the global frame.
    goal_msg_ = geometry_msgs::msg::PoseStamped{};
    veer::set_header(goal_msg_->header(), node().now(), global_frame_);
    goal_msg_->pose().position().x(goal.x);
    goal_msg_->pose().position().y(goal.y);
    if (goal.yaw) {
      goal_msg_->pose().orientation().z(std::sin(0.5 * *goal.yaw));
      goal_msg_->pose().orientation().w(std::cos(0.5 * *goal.yaw));
    }
    plan_.clear();
    goal_accepted_ = node().now();
    if (active_handle_ && active_handle_->is_active()) {
      active_handle_->abort(result_of(veer::nav::nav2_error::kNone, "preempted by a new goal"));
    }
    active_handle_ = std::move(pending_handle_);
    pending_handle_.reset();
    last_pose_.reset();
    speed_ = 0.0;
    nav_->start(goal, now_s());
    VEER_INFO(node().logger(), "goal accepted: (" << goal.x << ", " << goal.y << ") in '"
                                                  << global_frame_ << "'");
    tick();
  }

  void reject(const geometry_msgs::msg::PoseStamped& m, const std::string& why) {
    VEER_WARN(node().logger(), "goal rejected: " << why);
    if (pending_handle_ && pending_handle_->is_active()) {
      pending_handle_->abort(result_of(veer::nav::goal_error_code(why), "goal rejected: " + why));
    }
    pending_handle_.reset();
    K::NavigationStatus s = status();
    s.state(K::NavigationStatus_Constants::REJECTED);
    s.reason("goal rejected: " + why);
    s.goal(m);
    status_pub_->publish(s);
    last_status_ = now_s();
  }

  // ------------------------------------------------------------------ plan

  void on_plan(const nav_msgs::msg::Path& m) {
    if (!veer::nav::is_active(nav_->state()) || m.poses().empty()) return;
    std::vector<Eigen::Vector2d> path;
    path.reserve(m.poses().size());
    for (const auto& ps : m.poses()) {
      const auto& q = ps.pose().position();
      if (!std::isfinite(q.x()) || !std::isfinite(q.y())) {
        VEER_WARN(node().logger(), "plan: ignoring a plan with a non-finite pose");
        return;
      }
      path.emplace_back(q.x(), q.y());
    }
    if (m.header().frame_id() != global_frame_) {
      VEER_WARN(node().logger(), "plan: ignoring a plan in '" << m.header().frame_id()
                                                               << "', not in '" << global_frame_ << "'");
      return;
    }
    // A plan for another goal (an old request still on its way) does not count.
    const auto& g = *nav_->goal();
    const veer::Time stamp = veer::Time::from_msg(m.header().stamp().sec(), m.header().stamp().nanosec());
    if (stamp < goal_accepted_ || (path.back() - Eigen::Vector2d(g.x, g.y)).norm() > kPlanGoalSlack) return;
    plan_ = std::move(path);
    nav_->on_plan(now_s());
    tick();
  }

  // ------------------------------------------------------------------ the cycle

  std::optional<veer::nav::Pose2D> robot_pose() {
    return veer_navigator::robot_pose(tf_, node(), global_frame_, base_frame_, pose_timeout_s_);
  }

  // The recovery motions' check: the footprint's clearance on the local costmap (in its
  // frame); unknown surroundings count as touching.
  double clearance(const veer::nav::Pose2D& p) {
    const auto f = footprint_at(tf_, local_costmap_, global_frame_, p);
    if (!f) return -1.0;
    return veer::core::FootprintChecker(*f->view, *f->footprint).clearance(f->x, f->y, f->yaw, 1.0);
  }

  // Deactivated: the goals go, and the status leaves CONTROLLING (the controller stops).
  void deactivate() {
    const std::string why = "the navigator was deactivated";
    pending_.reset();
    if (pending_handle_ && pending_handle_->is_active()) {
      pending_handle_->abort(result_of(veer::nav::nav2_error::kNone, why));
    }
    pending_handle_.reset();
    if (veer::nav::is_active(nav_->state())) {
      VEER_INFO(node().logger(), why << ": stopping");
      nav_->cancel(why, now_s());
    }
    tick();
  }

  // A cancel of the goal being checked, or of the running one (which stops the robot).
  void take_cancels(double now) {
    if (pending_handle_ && pending_handle_->is_canceling()) {
      pending_.reset();
      pending_handle_->canceled(result_of(veer::nav::nav2_error::kNone, "canceled"));
      pending_handle_.reset();
    }
    if (active_handle_ && active_handle_->is_canceling() && veer::nav::is_active(nav_->state())) {
      VEER_INFO(node().logger(), "navigate_to_pose: goal canceled, stopping");
      nav_->cancel("canceled by the navigate_to_pose client", now);
    }
  }

  // Ends the running action goal once the navigator is done with it.
  void end_goal() {
    if (!active_handle_ || !active_handle_->is_active() || veer::nav::is_active(nav_->state())) {
      return;
    }
    const std::string& why = nav_->reason();
    switch (nav_->state()) {
      case State::kSucceeded:
        active_handle_->succeed(result_of(veer::nav::nav2_error::kNone, ""));
        break;
      case State::kStopped:
        if (active_handle_->is_canceling()) {
          active_handle_->canceled(result_of(veer::nav::nav2_error::kNone, why));
        } else {
          active_handle_->abort(result_of(veer::nav::nav2_error::kNone, why));
        }
        break;
      default:
        active_handle_->abort(result_of(veer::nav::abort_error_code(why), why));
        break;
    }
    active_handle_.reset();
  }

  void publish_feedback(double now, const std::optional<veer::nav::Pose2D>& pose) {
    if (!active_handle_ || !active_handle_->is_active()) return;
    NavigateToPose::Feedback f;
    if (pose) {
      veer::set_header(f.current_pose().header(), node().now(), global_frame_);
      f.current_pose().pose().position().x(pose->x);
      f.current_pose().pose().position().y(pose->y);
      f.current_pose().pose().orientation().z(std::sin(0.5 * pose->yaw));
      f.current_pose().pose().orientation().w(std::cos(0.5 * pose->yaw));
    }
    f.navigation_time(to_duration(nav_->elapsed(now)));
    // As Nav2: the estimate needs a speed above 1 cm/s and more than 10 cm to go.
    if (speed_ > 0.01 && remaining_ > 0.1) {
      f.estimated_time_remaining(to_duration(remaining_ / speed_));
    }
    f.number_of_recoveries(static_cast<int16_t>(nav_->recoveries()));
    f.distance_remaining(static_cast<float>(remaining_));
    active_handle_->publish_feedback(f);
  }

  // The robot's speed over the ground, from its poses (smoothed over about half a second).
  void track_speed(double now, const std::optional<veer::nav::Pose2D>& pose) {
    if (!pose) return;
    if (last_pose_ && now > last_pose_time_) {
      const double dt = now - last_pose_time_;
      const double v = std::hypot(pose->x - last_pose_->x, pose->y - last_pose_->y) / dt;
      const double a = std::min(1.0, dt / 0.5);
      speed_ += a * (v - speed_);
    }
    last_pose_ = pose;
    last_pose_time_ = now;
  }

  void tick() {
    try_pending();
    const double now = now_s();
    waypoints_->tick();
    through_poses_->tick();
    take_cancels(now);
    const auto pose = robot_pose();
    track_speed(now, pose);
    const auto out = nav_->step(now, pose, [this](const veer::nav::Pose2D& p) { return clearance(p); });
    if (out.clear_local_costmap) {
      VEER_INFO(node().logger(), "recovery: clearing the local costmap");
      clear_pub_->publish(std_msgs::msg::Empty{});
    }
    if (out.cmd) send(out.cmd->v, out.cmd->w);
    if (pose && !plan_.empty()) remaining_ = veer::nav::remaining_length(plan_, {pose->x, pose->y});
    const bool active = veer::nav::is_active(nav_->state());
    if (out.changed) {
      VEER_INFO(node().logger(), veer::nav::to_string(nav_->state()) << ": " << nav_->reason());
    }
    // While a goal is active at status_rate_hz; otherwise once a second, so that a late
    // listener (veer nav status) learns the last outcome.
    const double period = active ? status_period_s_ : 1.0;
    if (out.changed || out.request_plan || now - last_status_ >= period) {
      status_pub_->publish(status());
      publish_feedback(now, pose);
      last_status_ = now;
    }
    end_goal();
  }

  K::NavigationStatus status() const {
    K::NavigationStatus s;
    veer::set_header(s.header(), node().now(), global_frame_);
    s.state(to_msg(nav_->state()));
    s.reason(nav_->reason());
    if (goal_msg_) s.goal(*goal_msg_);
    s.distance_remaining(remaining_);
    const double now = node().now().seconds();
    s.time_elapsed(nav_->elapsed(now));
    s.recoveries(static_cast<uint16_t>(nav_->recoveries()));
    return s;
  }

  void send(double v, double w) { cmd_->publish(v, w); }


  // Parameters.
  std::string global_frame_, base_frame_, global_costmap_, local_costmap_;
  bool allow_unknown_{false}, stamped_{false};
  double goal_wait_s_{2.0}, pose_timeout_s_{0.5}, status_period_s_{0.1};

  // State.
  std::unique_ptr<veer::nav::Navigator> nav_;
  std::optional<geometry_msgs::msg::PoseStamped> pending_, goal_msg_;
  veer::Time goal_accepted_{};
  double pending_since_{0.0}, last_status_{-1e300}, remaining_{0.0};
  std::vector<Eigen::Vector2d> plan_;
  veer::TransformBuffer tf_;
  std::unique_ptr<veer::TransformListener> listener_;

  std::shared_ptr<NavHandle> pending_handle_, active_handle_;  // being checked, running
  std::optional<veer::nav::Pose2D> last_pose_;
  double last_pose_time_{0.0}, speed_{0.0};

  std::shared_ptr<veer::ActionServer<NavigateToPose>> nav_server_;
  std::shared_ptr<veer::ActionClient<NavigateToPose>> self_client_;
  std::unique_ptr<WaypointFollower> waypoints_;
  std::unique_ptr<ThroughPoses> through_poses_;
  std::shared_ptr<veer::Publisher<K::NavigationStatus>> status_pub_;
  std::shared_ptr<veer::Publisher<std_msgs::msg::Empty>> clear_pub_;
  std::unique_ptr<veer::CmdVelPublisher> cmd_;
  std::shared_ptr<veer::Subscription<geometry_msgs::msg::PoseStamped>> goal_sub_;
  std::shared_ptr<veer::Subscription<std_msgs::msg::Empty>> cancel_sub_;
  std::shared_ptr<veer::Subscription<nav_msgs::msg::Path>> plan_sub_;
  std::shared_ptr<veer::Subscription<K::PlannerStatus>> planner_sub_;
  std::shared_ptr<veer::Subscription<K::DwaDiagnostics>> diag_sub_;
  std::shared_ptr<veer::Timer> timer_;
  std::unique_ptr<veer::Lifecycle> lifecycle_;
};

}  // namespace veer_navigator

VEER_REGISTER_COMPONENT(veer_navigator::Navigator)
