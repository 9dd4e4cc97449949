// veer_planner::Planner: the global planner as a component. On a goal it plans from the
// robot's pose on the global costmap (in-process, from veer_costmap's registry) and publishes
// the path; it replans at replan_frequency and as soon as the costmap blocks the path within
// replan_lookahead metres ahead of the robot. Every outcome goes out on planner/status.
//
// Goals come from goal_pose, or with use_navigator from the navigator's status: it plans for
// the status's goal when the state turns to PLANNING, keeps replanning while CONTROLLING,
// pauses while RECOVERING and drops the goal in any other state. Without a navigator it
// publishes its own failures on navigation/status (ABORTED with the reason).
//
// It also serves Nav2's compute_path_to_pose action (nav2_msgs/action/ComputePathToPose, as
// Nav2's planner_server): a path from the robot (or, with use_start, the goal's start) to the
// goal on the global costmap, planned at once; the result carries the path, the planning time
// and ComputePathToPose's error code (TF_ERROR, START/GOAL_OUTSIDE_MAP, START/GOAL_OCCUPIED,
// NO_VALID_PATH, INVALID_PLANNER for a planner_id other than `planner`). Such a path goes to the
// caller only, not on plan, and does not change the goal the planner follows. So does
// compute_path_through_poses (nav2_msgs/action/ComputePathThroughPoses): one path through the
// goals in turn, each leg planned as above (with its codes, 300 ..., and NO_VIAPOINTS_GIVEN
// for no goals).
//
// The planner is a managed node (veer_runtime/lifecycle.hpp; autostart: configured and
// activated at start): it plans only while active; deactivated it drops its goal, publishes no
// more plans and rejects compute_path_to_pose and compute_path_through_poses goals.
//
// Actions: serves compute_path_to_pose (nav2_msgs/action/ComputePathToPose) and
//          compute_path_through_poses (nav2_msgs/action/ComputePathThroughPoses)
// Services: the lifecycle services of the node (~/get_state, ~/change_state, ...)
// Topics:
//   subscribes goal_pose (geometry_msgs/PoseStamped; without use_navigator),
//              navigation/status (veer_msgs/NavigationStatus; with use_navigator), tf
//   publishes  plan (nav_msgs/Path, default QoS), planner/status (veer_msgs/PlannerStatus),
//              navigation/status (veer_msgs/NavigationStatus, failures, without use_navigator)
// Parameters: declared in the constructor, one line each.
#include <cmath>
#include <optional>

#include <geometry_msgs/msg/pose_stamped.hpp>
#include <nav2_msgs/action/compute_path_through_poses.hpp>
#include <nav2_msgs/action/compute_path_to_pose.hpp>
#include <nav_msgs/msg/path.hpp>
#include <veer_msgs/msg/navigation_status.hpp>
#include <veer_msgs/msg/planner_status.hpp>

#include "veer_core/footprint_checker.hpp"
#include "veer_costmap/costmap_registry.hpp"
#include "veer_planner/global_planner.hpp"
#include "veer_planner/path_check.hpp"
#include "veer_runtime/action_server.hpp"
#include "veer_runtime/component.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/lifecycle.hpp"
#include "veer_runtime/tf.hpp"

namespace veer_planner {

using veer::FloatingPointRange;

namespace S = veer_msgs::msg;
namespace Status = veer_msgs::msg::NavigationStatus_Constants;
using ComputePathToPose = nav2_msgs::action::ComputePathToPose;
namespace Code = nav2_msgs::action::ComputePathToPose_Result_Constants;
using ComputePathThroughPoses = nav2_msgs::action::ComputePathThroughPoses;
namespace ThroughCode = nav2_msgs::action::ComputePathThroughPoses_Result_Constants;

class Planner : public veer::Component {
 public:
  explicit Planner(const veer::ComponentOptions& options) : veer::Component(options) {
    auto& p = node().parameters();
    veer::planner::PlannerConfig& c = config_;
    c.planner = p.declare<std::string>("planner", "hybrid",
                                       "hybrid, astar, rrtstar, informed_rrtstar, prmstar, bitstar, ...");
    c.time_budget_s = p.declare<double>("time_budget_s", 0.5, "Longest planning time (s).",
                                        FloatingPointRange{1e-3, 60.0});
    c.cost_weight = p.declare<double>("cost_weight", 2.0, "Weight of the costmap cost against length.",
                                      FloatingPointRange{0.0, 1000.0});
    c.allow_unknown = p.declare<bool>("allow_unknown", true, "Plan through unknown cells.");
    c.allow_goal_tolerance = p.declare<bool>(
        "allow_goal_tolerance", true, "Move a blocked goal to the nearest free cell within tolerance.");
    c.goal_tolerance_m = p.declare<double>("goal_tolerance", 0.5, "That tolerance (m).",
                                           FloatingPointRange{0.0, 100.0});
    costmap_name_ = p.declare<std::string>("costmap", "/global_costmap",
                                           "The global costmap component to read in-process.");
    base_frame_ = p.declare<std::string>("robot_base_frame", "base_link", "The robot's frame.");
    const double rate = p.declare<double>("replan_frequency", 1.0, "Replans a second (Hz); 0: never.",
                                          FloatingPointRange{0.0, 100.0});
    lookahead_ = p.declare<double>("replan_lookahead", 3.0,
                                   "Replan when the costmap blocks the path this far ahead (m).",
                                   FloatingPointRange{0.0, 1000.0});
    goal_reached_ = p.declare<double>("goal_reached_distance", 0.25,
                                      "Stop replanning this close to the goal (m).",
                                      FloatingPointRange{0.0, 100.0});
    use_navigator_ = p.declare<bool>(
        "use_navigator", false,
        "Take goals from navigation/status (the navigator) instead of goal_pose.");
    give_up_after_s_ = p.declare<double>(
        "give_up_after_s", 5.0,
        "Keep the last plan and retry for this long after planning starts failing (s).",
        FloatingPointRange{0.0, 3600.0});
    extra_padding_ = p.declare<double>(
        "footprint_padding", 0.0,
        "Padding added to the costmap's footprint for planning (m).", FloatingPointRange{0.0, 1.0});
    const int64_t seed = p.declare<int64_t>("seed", 1, "Seed of OMPL's sampling.",
                                            veer::IntegerRange{0, 4294967295LL});
    if (const std::string bad = c.validate(); !bad.empty()) {
      throw veer::ConfigError(node().fqn() + ": " + bad);
    }
    veer::planner::set_random_seed(static_cast<uint32_t>(seed));

    auto& n = node();
    listener_ = std::make_unique<veer::TransformListener>(n, tf_);
    plan_pub_ = n.create_publisher<nav_msgs::msg::Path>("plan", veer::qos::default_profile());
    planner_status_pub_ =
        n.create_publisher<S::PlannerStatus>("planner/status", veer::qos::default_profile());
    if (use_navigator_) {
      nav_sub_ = n.create_subscription<S::NavigationStatus>(
          "navigation/status", veer::qos::default_profile(),
          [this](const S::NavigationStatus& m) { on_navigation_status(m); });
    } else {
      status_pub_ = n.create_publisher<S::NavigationStatus>("navigation/status",
                                                            veer::qos::default_profile());
      goal_sub_ = n.create_subscription<geometry_msgs::msg::PoseStamped>(
          "goal_pose", veer::qos::default_profile(),
          [this](const geometry_msgs::msg::PoseStamped& m) { on_goal(m); });
    }
    path_server_ = veer::create_action_server<ComputePathToPose>(
        n, "compute_path_to_pose",
        [this](const veer::GoalId&, const ComputePathToPose::Goal&) {
          if (lifecycle_ && lifecycle_->is_active()) return veer::GoalResponse::Accept;
          VEER_WARN(node().logger(), "compute_path_to_pose goal rejected: the planner is not active");
          return veer::GoalResponse::Reject;
        },
        nullptr,
        [this](const std::shared_ptr<veer::ServerGoalHandle<ComputePathToPose>>& h) {
          h->execute();
          compute_path(h, {h->goal().goal()}, Code::UNKNOWN);
        });
    through_server_ = veer::create_action_server<ComputePathThroughPoses>(
        n, "compute_path_through_poses",
        [this](const veer::GoalId&, const ComputePathThroughPoses::Goal&) {
          if (lifecycle_ && lifecycle_->is_active()) return veer::GoalResponse::Accept;
          VEER_WARN(node().logger(),
                    "compute_path_through_poses goal rejected: the planner is not active");
          return veer::GoalResponse::Reject;
        },
        nullptr,
        [this](const std::shared_ptr<veer::ServerGoalHandle<ComputePathThroughPoses>>& h) {
          h->execute();
          compute_path(h, h->goal().goals(), ThroughCode::UNKNOWN);
        });
    // Blocked checks at 5 Hz; full replans at replan_frequency.
    check_timer_ = n.create_timer(veer::Duration::from_seconds(0.2), [this] { check(); });
    replan_period_s_ = rate > 0.0 ? 1.0 / rate : 0.0;
    veer::LifecycleCallbacks callbacks;
    callbacks.on_deactivate = [this] {
      VEER_INFO(node().logger(), "deactivated: dropping the goal");
      goal_msg_.reset();
      path_.clear();
      return veer::CallbackReturn::Success;
    };
    lifecycle_ = std::make_unique<veer::Lifecycle>(n, callbacks);
    lifecycle_->start_if_autostart();
  }

 private:
  // The navigator's orders: plan when it turns to PLANNING (or its goal changes), pause while
  // it recovers, forget the goal when it is done. A REJECTED status concerns a refused new
  // goal only and changes nothing.
  void on_navigation_status(const S::NavigationStatus& m) {
    if (!lifecycle_->is_active()) return;
    const uint8_t state = m.state();
    if (state == Status::REJECTED) return;
    const bool was_planning = nav_state_ == Status::PLANNING;
    nav_state_ = state;
    paused_ = state == Status::RECOVERING;
    if (state != Status::PLANNING && state != Status::CONTROLLING && state != Status::RECOVERING) {
      goal_msg_.reset();
      path_.clear();
      return;
    }
    const bool new_goal = !goal_msg_ || !same_goal(*goal_msg_, m.goal());
    if ((state == Status::PLANNING && !was_planning) || (state != Status::RECOVERING && new_goal)) {
      on_goal(m.goal());
    }
  }

  static bool same_goal(const geometry_msgs::msg::PoseStamped& a,
                        const geometry_msgs::msg::PoseStamped& b) {
    return a.header().frame_id() == b.header().frame_id() &&
           a.header().stamp().sec() == b.header().stamp().sec() &&
           a.header().stamp().nanosec() == b.header().stamp().nanosec() &&
           a.pose().position().x() == b.pose().position().x() &&
           a.pose().position().y() == b.pose().position().y();
  }

  void on_goal(const geometry_msgs::msg::PoseStamped& m) {
    if (!lifecycle_->is_active()) {
      VEER_WARN(node().logger(), "goal_pose ignored: the planner is not active");
      return;
    }
    const auto& q = m.pose().position();
    if (!std::isfinite(q.x()) || !std::isfinite(q.y())) {
      fail("goal_pose: the goal has a non-finite position");
      return;
    }
    goal_msg_ = m;
    if (goal_msg_->header().frame_id().empty()) goal_msg_->header().frame_id("map");
    path_.clear();
    failed_ = false;
    retry_ = false;
    failing_since_.reset();
    plan_now("new goal");
  }

  std::optional<veer::planner::Pose2D> lookup(const std::string& frame, std::string& why) {
    try {
      const auto t = tf_.lookup(frame, base_frame_, veer::Time{0});
      return veer::planner::Pose2D{t.transform.translation().x(), t.transform.translation().y(),
                                   veer::yaw_of(t.transform)};
    } catch (const veer::TransformError& e) {
      why = e.what();
      return std::nullopt;
    }
  }

  void plan_now(const std::string& why_now) {
    const auto view = veer::costmap::CostmapRegistry::instance().find(costmap_name_);
    if (!view || view->empty()) return pending("no global costmap '" + costmap_name_ + "' yet");
    if (!make_planners()) return pending("the global costmap has no footprint yet");
    std::string why;
    const auto start = lookup(view->frame_id(), why);
    if (!start) return pending("no robot pose in '" + view->frame_id() + "': " + why);
    veer::planner::Pose2D goal;
    try {
      const auto t = tf_.lookup(view->frame_id(), goal_msg_->header().frame_id(), veer::Time{0});
      const auto& q = goal_msg_->pose().position();
      const auto& o = goal_msg_->pose().orientation();
      const Eigen::Vector3d g = t.transform * Eigen::Vector3d(q.x(), q.y(), 0.0);
      const double gyaw = 2.0 * std::atan2(o.z(), o.w()) + veer::yaw_of(t.transform);
      goal = {g.x(), g.y(), gyaw};
    } catch (const veer::TransformError& e) {
      return fail(std::string("the goal's frame '") + goal_msg_->header().frame_id() +
                  "' has no transform to '" + view->frame_id() + "': " + e.what());
    }
    if (std::hypot(goal.x - start->x, goal.y - start->y) <= goal_reached_) {
      // Close enough for the controller alone: the straight line, and no more replanning.
      done_ = true;
      path_ = {*start, goal};
      frame_ = view->frame_id();
      publish_plan(std::hypot(goal.x - start->x, goal.y - start->y), 0.0);
      return;
    }
    // A robot that squeezed past an obstacle may touch it in the costmap: plan for its
    // centre then (the controller and the navigator's recoveries get it clear).
    const bool start_touches =
        veer::core::FootprintChecker(*view, *footprint_).collides(start->x, start->y, start->yaw);
    auto r = (start_touches ? centre_planner_ : planner_)->plan(*view, *start, goal);
    // The same when the start touches only at the path's own first heading (a turn in place
    // there would touch).
    if (!r.ok && !start_touches && r.error.find("collision") != std::string::npos &&
        (r.error.find("start") != std::string::npos || r.error.find("pose 0 ") != std::string::npos)) {
      r = centre_planner_->plan(*view, *start, goal);
    }
    const veer::Time now_t = node().now();
    last_plan_ = now_t;
    if (!r.ok) {
      // The costmap may be wrong for a moment (noise, a passer-by in a narrow gap): keep the
      // last plan and retry until failures have lasted give_up_after_s.
      if (!failing_since_) failing_since_ = now_t;
      const double failing = (now_t - *failing_since_).seconds();
      if (failing >= give_up_after_s_) {
        return fail("no plan for " + std::to_string(failing) + " s (" + why_now + "): " + r.error);
      }
      retry_ = true;
      warn_throttled("planning failed (" + why_now + "), retrying: " + r.error);
      return;
    }
    failing_since_.reset();
    retry_ = false;
    path_ = r.poses;
    frame_ = view->frame_id();
    done_ = false;
    publish_plan(r.length, r.planning_time);
    VEER_DEBUG(node().logger(), "plan (" << why_now << "): " << r.length << " m, " << path_.size()
                                          << " poses in " << r.planning_time << " s");
  }

  // The planners, once the costmap's footprint is known; false until then.
  bool make_planners() {
    if (!footprint_) {
      footprint_ = veer::costmap::CostmapRegistry::instance().find_footprint(costmap_name_);
      if (footprint_) {
        // The costmap's footprint, padded further: a plan the local controller (whose checks
        // may be more conservative than the costmap's) can follow.
        config_.footprint = footprint_->is_circle()
                                ? veer::core::Footprint::circle(
                                      footprint_->circumscribed_radius() + extra_padding_)
                                : veer::core::Footprint::polygon(footprint_->points(), extra_padding_);
        planner_ = std::make_unique<veer::planner::GlobalPlanner>(config_);
        // For a start that touches an obstacle (the robot squeezed past one): the robot's
        // centre alone, on the same inflated costs, until it is clear again.
        veer::planner::PlannerConfig centre = config_;
        centre.footprint = veer::core::Footprint::circle(0.0);
        centre_planner_ = std::make_unique<veer::planner::GlobalPlanner>(centre);
      }
    }
    return planner_ != nullptr;
  }

  // A pose of `m` in the costmap's frame; empty (and `why`) when there is no transform.
  std::optional<veer::planner::Pose2D> in_frame(const geometry_msgs::msg::PoseStamped& m,
                                                const std::string& frame, std::string& why) {
    try {
      const auto t = tf_.lookup(frame, m.header().frame_id().empty() ? frame : m.header().frame_id(),
                                veer::Time{0});
      const auto& q = m.pose().position();
      const auto& o = m.pose().orientation();
      const Eigen::Vector3d g = t.transform * Eigen::Vector3d(q.x(), q.y(), 0.0);
      return veer::planner::Pose2D{g.x(), g.y(),
                                   2.0 * std::atan2(o.z(), o.w()) + veer::yaw_of(t.transform)};
    } catch (const veer::TransformError& e) {
      why = "the frame '" + m.header().frame_id() + "' has no transform to '" + frame + "': " +
            e.what();
      return std::nullopt;
    }
  }

  // Nav2's path actions: plans at once from the robot (or, with use_start, the goal's start)
  // through each goal in turn and ends the goal with the joined path, or with the action's
  // error code. Nav2 numbers each action's codes in a range of its own, in one order
  // (ComputePathToPose's UNKNOWN 200 ... NO_VALID_PATH 208, ComputePathThroughPoses's 300 ...
  // 308, and its NO_VIAPOINTS_GIVEN 309): `base` is the range's UNKNOWN.
  template <class A>
  void compute_path(const std::shared_ptr<veer::ServerGoalHandle<A>>& h,
                    const std::vector<geometry_msgs::msg::PoseStamped>& goals, uint16_t base) {
    const auto& g = h->goal();
    typename A::Result result;
    auto give_up = [&](uint16_t to_pose_code, const std::string& why) {
      VEER_WARN(node().logger(), veer::ActionTraits<A>::ros_name << ": " << why);
      result.error_code(static_cast<uint16_t>(base + (to_pose_code - Code::UNKNOWN)));
      result.error_msg(why);
      h->abort(result);
    };
    if (!g.planner_id().empty() && g.planner_id() != config_.planner) {
      return give_up(Code::INVALID_PLANNER, "planner_id '" + g.planner_id() +
                                                "' is not this planner's ('" + config_.planner +
                                                "')");
    }
    if (goals.empty()) {
      // NO_VIAPOINTS_GIVEN, which only compute_path_through_poses has (its goals may be none).
      return give_up(Code::UNKNOWN + (ThroughCode::NO_VIAPOINTS_GIVEN - ThroughCode::UNKNOWN),
                     "no poses to plan through");
    }
    const auto view = veer::costmap::CostmapRegistry::instance().find(costmap_name_);
    if (!view || view->empty()) {
      return give_up(Code::UNKNOWN, "there is no global costmap '" + costmap_name_ + "'");
    }
    if (!make_planners()) return give_up(Code::UNKNOWN, "the global costmap has no footprint yet");
    std::string why;
    auto start = g.use_start() ? in_frame(g.start(), view->frame_id(), why)
                               : lookup(view->frame_id(), why);
    if (!start) return give_up(Code::TF_ERROR, "no start: " + why);
    int mx, my;
    if (!std::isfinite(start->x) || !std::isfinite(start->y) ||
        !view->world_to_map(start->x, start->y, mx, my)) {
      return give_up(Code::START_OUTSIDE_MAP, "the start is outside the global costmap");
    }
    const veer::Time now = node().now();
    veer::set_header(result.path().header(), now, view->frame_id());
    double planning_time = 0.0;
    for (size_t i = 0; i < goals.size(); ++i) {
      const std::string which = goals.size() > 1 ? "goal " + std::to_string(i) : "the goal";
      const auto goal = in_frame(goals[i], view->frame_id(), why);
      if (!goal) return give_up(Code::TF_ERROR, "no " + which + ": " + why);
      if (!std::isfinite(goal->x) || !std::isfinite(goal->y) ||
          !view->world_to_map(goal->x, goal->y, mx, my)) {
        return give_up(Code::GOAL_OUTSIDE_MAP, which + " is outside the global costmap");
      }
      const auto r = planner_->plan(*view, *start, *goal);
      if (!r.ok) {
        // GlobalPlanner says "start (x, y, yaw) is in a lethal cell" and the like (path_check).
        const bool at_start = r.error.rfind("start (", 0) == 0;
        const bool at_goal = r.error.rfind("goal (", 0) == 0;
        const bool blocked = r.error.find("collision") != std::string::npos ||
                             r.error.find("lethal") != std::string::npos ||
                             r.error.find("unknown cell") != std::string::npos;
        const uint16_t code = blocked && at_start  ? Code::START_OCCUPIED
                              : blocked && at_goal ? Code::GOAL_OCCUPIED
                                                   : Code::NO_VALID_PATH;
        return give_up(code, goals.size() > 1 ? which + ": " + r.error : r.error);
      }
      // Each leg after the first begins where the last ended: its first pose is not repeated.
      for (size_t k = i == 0 ? 0 : 1; k < r.poses.size(); ++k) {
        const auto& p = r.poses[k];
        geometry_msgs::msg::PoseStamped ps;
        veer::set_header(ps.header(), now, view->frame_id());
        ps.pose().position().x(p.x);
        ps.pose().position().y(p.y);
        ps.pose().orientation().z(std::sin(0.5 * p.yaw));
        ps.pose().orientation().w(std::cos(0.5 * p.yaw));
        result.path().poses().push_back(ps);
      }
      planning_time += r.planning_time;
      start = goal;
    }
    const veer::Time t = veer::Time::from_seconds(planning_time);
    result.planning_time().sec(t.sec());
    result.planning_time().nanosec(t.nanosec());
    h->succeed(result);
  }

  void publish_plan(double length, double planning_time) {
    nav_msgs::msg::Path msg;
    const veer::Time now = node().now();
    veer::set_header(msg.header(), now, frame_);
    for (const auto& p : path_) {
      geometry_msgs::msg::PoseStamped ps;
      veer::set_header(ps.header(), now, frame_);
      ps.pose().position().x(p.x);
      ps.pose().position().y(p.y);
      ps.pose().orientation().z(std::sin(0.5 * p.yaw));
      ps.pose().orientation().w(std::cos(0.5 * p.yaw));
      msg.poses().push_back(ps);
    }
    plan_pub_->publish(msg);
    S::PlannerStatus st;
    st.header(msg.header());
    st.goal(*goal_msg_);
    st.succeeded(true);
    st.length(length);
    st.planning_time(planning_time);
    planner_status_pub_->publish(st);
  }

  void check() {
    if (!lifecycle_->is_active() || !goal_msg_ || failed_ || done_ || paused_) return;
    if (path_.empty() || retry_) return plan_now("retry");
    const veer::Time now = node().now();
    if (replan_period_s_ > 0.0 && (now - last_plan_).seconds() >= replan_period_s_) {
      return plan_now("periodic");
    }
    const auto view = veer::costmap::CostmapRegistry::instance().find(costmap_name_);
    std::string why;
    const auto robot = view ? lookup(view->frame_id(), why) : std::nullopt;
    if (!view || !robot || !footprint_) return;
    size_t nearest = 0;
    double best = 1e300;
    for (size_t i = 0; i < path_.size(); ++i) {
      const double d = std::hypot(path_[i].x - robot->x, path_[i].y - robot->y);
      if (d < best) {
        best = d;
        nearest = i;
      }
    }
    if (veer::planner::path_blocked(path_, *view, *footprint_, nearest, lookahead_,
                                    config_.allow_unknown)) {
      plan_now("the costmap blocks the path ahead");
    }
  }

  // Waiting for inputs that come later (costmap, tf): say so once a second, retry on check().
  void pending(const std::string& why) {
    path_.clear();
    warn_throttled("waiting to plan: " + why);
  }

  // At most one warning a second, on the steady clock.
  void warn_throttled(const std::string& what) {
    const veer::Time now = veer::Clock::steady_now();
    if (last_warn_ && (now - *last_warn_).seconds() < 1.0) return;
    last_warn_ = now;
    VEER_WARN(node().logger(), what);
  }

  void fail(const std::string& why) {
    VEER_WARN(node().logger(), why);
    failed_ = true;
    path_.clear();
    S::PlannerStatus st;
    veer::set_header(st.header(), node().now(), frame_.empty() ? "map" : frame_);
    if (goal_msg_) st.goal(*goal_msg_);
    st.succeeded(false);
    st.reason(why);
    planner_status_pub_->publish(st);
    if (use_navigator_) return;
    S::NavigationStatus m;
    veer::set_header(m.header(), node().now(), "map");
    m.state(Status::ABORTED);
    m.reason(why);
    if (goal_msg_) m.goal(*goal_msg_);
    status_pub_->publish(m);
  }

  veer::planner::PlannerConfig config_;
  std::string costmap_name_, base_frame_, frame_;
  double lookahead_{3.0}, goal_reached_{0.25}, replan_period_s_{1.0};
  bool use_navigator_{false}, paused_{false};
  uint8_t nav_state_{Status::IDLE};
  std::unique_ptr<veer::planner::GlobalPlanner> planner_, centre_planner_;
  std::shared_ptr<const veer::core::Footprint> footprint_;
  veer::TransformBuffer tf_;
  std::unique_ptr<veer::TransformListener> listener_;
  std::optional<geometry_msgs::msg::PoseStamped> goal_msg_;
  std::vector<veer::planner::Pose2D> path_;
  veer::Time last_plan_{};
  std::optional<veer::Time> last_warn_;
  bool failed_{false}, done_{false}, retry_{false};
  double give_up_after_s_{5.0};
  double extra_padding_{0.0};
  std::optional<veer::Time> failing_since_;
  std::shared_ptr<veer::Publisher<nav_msgs::msg::Path>> plan_pub_;
  std::shared_ptr<veer::Publisher<S::NavigationStatus>> status_pub_;
  std::shared_ptr<veer::Publisher<S::PlannerStatus>> planner_status_pub_;
  std::shared_ptr<veer::Subscription<S::NavigationStatus>> nav_sub_;
  std::shared_ptr<veer::Subscription<geometry_msgs::msg::PoseStamped>> goal_sub_;
  std::shared_ptr<veer::Timer> check_timer_;
  std::shared_ptr<veer::ActionServer<ComputePathToPose>> path_server_;
  std::shared_ptr<veer::ActionServer<ComputePathThroughPoses>> through_server_;
  std::unique_ptr<veer::Lifecycle> lifecycle_;
};

}  // namespace veer_planner

VEER_REGISTER_COMPONENT(veer_planner::Planner)
