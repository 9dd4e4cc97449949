// veer_navigator::BehaviorServer: Nav2's behavior_server's spin, backup and wait actions
// (nav2_msgs/action/Spin, BackUp, Wait, Jazzy's types and error codes), the motions of
// veer_navigator/behavior.hpp. It drives cmd_vel within its limits, checks the poses ahead
// against the local costmap's footprint (read in-process from veer_costmap's registry, as the
// navigator's recoveries do) and refuses to go on into an obstacle (COLLISION_AHEAD). One
// behaviour runs at a time: a new goal, of any of the three, ends the running one ABORTED
// (its codes' UNKNOWN, "preempted") and stops it. A cancel stops the robot and ends the goal
// CANCELED. A goal with bad input (a non-finite value, a back-up of no distance or speed, a
// target with y or z) ends ABORTED (BackUp: INVALID_INPUT; Spin and Wait: UNKNOWN) with the
// reason in error_msg and a log line. No robot pose (tf local_frame -> robot_base_frame) for
// pose_patience: TF_ERROR. No local costmap: the motion is refused (COLLISION_AHEAD: nothing
// says it is clear).
//
// The server is a managed node (veer_runtime/lifecycle.hpp; autostart): it takes goals only
// while active; deactivating it aborts the running behaviour and sends a zero command.
//
// Actions: serves spin (nav2_msgs/action/Spin), backup (nav2_msgs/action/BackUp),
//          wait (nav2_msgs/action/Wait)
// Services: the lifecycle services of the node (~/get_state, ~/change_state, ...)
// Topics:
//   subscribes tf
//   publishes  cmd_vel (geometry_msgs/Twist or TwistStamped; while spin or backup runs, and a
//              zero command when it ends)
// Parameters: declared in the constructor, one line each.
#include <cmath>
#include <functional>
#include <memory>
#include <optional>

#include <nav2_msgs/action/back_up.hpp>
#include <nav2_msgs/action/spin.hpp>
#include <nav2_msgs/action/wait.hpp>

#include "veer_core/footprint_checker.hpp"
#include "veer_costmap/costmap_registry.hpp"
#include "veer_navigator/behavior.hpp"
#include "veer_runtime/action_server.hpp"
#include "veer_runtime/cmd_vel.hpp"
#include "veer_runtime/component.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/lifecycle.hpp"
#include "veer_runtime/tf.hpp"
#include "component_support.hpp"

namespace veer_navigator {

using veer::FloatingPointRange;
using veer::nav::Behavior;
using Spin = nav2_msgs::action::Spin;
using BackUp = nav2_msgs::action::BackUp;
using Wait = nav2_msgs::action::Wait;

namespace {

double seconds_of(const builtin_interfaces::msg::Duration& d) {
  return static_cast<double>(d.sec()) + static_cast<double>(d.nanosec()) * 1e-9;
}

// Each action's error codes for the ways a behaviour ends.
struct Codes {
  uint16_t unknown, timeout, tf_error, collision_ahead, invalid_input;
};

}  // namespace

class BehaviorServer : public veer::Component {
 public:
  explicit BehaviorServer(const veer::ComponentOptions& options) : veer::Component(options) {
    auto& p = node().parameters();
    const FloatingPointRange positive{1e-6, 1e6};
    veer::nav::BehaviorLimits& l = limits_;
    l.max_rotational_vel = p.declare<double>("max_rotational_vel", l.max_rotational_vel,
                                             "Fastest turn of a spin (rad/s).", positive);
    l.min_rotational_vel = p.declare<double>("min_rotational_vel", l.min_rotational_vel,
                                             "Slowest turn of a spin (rad/s).", positive);
    l.rotational_acc_lim = p.declare<double>("rotational_acc_lim", l.rotational_acc_lim,
                                             "A spin slows down at this rate (rad/s^2).", positive);
    l.max_back_up_speed = p.declare<double>("max_back_up_speed", l.max_back_up_speed,
                                            "A backup's speed is clipped to this (m/s).", positive);
    l.simulate_ahead_time = p.declare<double>(
        "simulate_ahead_time", l.simulate_ahead_time,
        "The poses of this much of the motion ahead are checked for collisions (s).",
        FloatingPointRange{0.0, 10.0});
    l.pose_patience = p.declare<double>("transform_tolerance", l.pose_patience,
                                        "A robot pose unknown this long ends a motion (s).", positive);
    local_frame_ = p.declare<std::string>("local_frame", "odom", "Frame the motions are measured in.");
    base_frame_ = p.declare<std::string>("robot_base_frame", "base_link", "The robot's frame.");
    costmap_ = p.declare<std::string>("local_costmap", "/local_costmap",
                                      "Local costmap component for the collision checks.");
    const double rate = p.declare<double>("cycle_frequency", 10.0, "Motion steps a second (Hz).",
                                          FloatingPointRange{1.0, 1000.0});
    const bool stamped = p.declare<bool>("cmd_vel_stamped", false, "Publish TwistStamped on cmd_vel.");
    if (const std::string bad = limits_.validate(); !bad.empty()) {
      throw veer::ConfigError(node().fqn() + ": " + bad);
    }

    auto& n = node();
    listener_ = std::make_unique<veer::TransformListener>(n, tf_);
    cmd_ = std::make_unique<veer::CmdVelPublisher>(n, "cmd_vel", stamped, base_frame_);
    namespace SC = nav2_msgs::action::Spin_Result_Constants;
    namespace BC = nav2_msgs::action::BackUp_Result_Constants;
    spin_ = serve<Spin>("spin", Codes{SC::UNKNOWN, SC::TIMEOUT, SC::TF_ERROR, SC::COLLISION_AHEAD,
                                      SC::UNKNOWN},
                        [this](const Spin::Goal& g, double now) {
                          return Behavior::spin(g.target_yaw(), seconds_of(g.time_allowance()),
                                                now, limits_);
                        });
    backup_ = serve<BackUp>(
        "backup",
        Codes{BC::UNKNOWN, BC::TIMEOUT, BC::TF_ERROR, BC::COLLISION_AHEAD, BC::INVALID_INPUT},
        [this](const BackUp::Goal& g, double now) {
          if (g.target().y() != 0.0 || g.target().z() != 0.0) {
            throw std::invalid_argument("target.y and target.z must be 0 (it backs up along x)");
          }
          Behavior b = Behavior::back_up(g.target().x(), g.speed(), seconds_of(g.time_allowance()),
                                         now, limits_);
          if (b.speed() < std::abs(g.speed())) {
            VEER_INFO(node().logger(), "backup: speed " << std::abs(g.speed())
                                                        << " m/s clipped to max_back_up_speed "
                                                        << b.speed() << " m/s");
          }
          return b;
        });
    wait_ = serve<Wait>("wait", Codes{0, 0, 0, 0, 0}, [](const Wait::Goal& g, double now) {
      return Behavior::wait(seconds_of(g.time()), now);
    });
    timer_ = n.create_timer(veer::Duration::from_seconds(1.0 / rate), [this] { tick(); });
    veer::LifecycleCallbacks callbacks;
    callbacks.on_deactivate = [this] {
      stop("the behavior server was deactivated");
      return veer::CallbackReturn::Success;
    };
    lifecycle_ = std::make_unique<veer::Lifecycle>(n, callbacks);
    lifecycle_->start_if_autostart();
  }

 private:
  // The running behaviour and how to report on its goal, whatever its action.
  struct Running {
    Behavior behavior;
    Codes codes;
    std::function<bool()> is_canceling;
    std::function<void(const Behavior&, double)> feedback;
    // Ends the goal: status (Succeeded, Aborted, Canceled), error code, message.
    std::function<void(veer::GoalStatus, uint16_t, const std::string&)> end;
  };

  double now_s() const { return node().now().seconds(); }

  template <class A, class Make>
  std::shared_ptr<veer::ActionServer<A>> serve(const std::string& name, Codes codes, Make make) {
    using Handle = veer::ServerGoalHandle<A>;
    return veer::create_action_server<A>(
        node(), name,
        [this, name](const veer::GoalId&, const typename A::Goal&) {
          if (lifecycle_ && lifecycle_->is_active()) return veer::GoalResponse::Accept;
          VEER_WARN(node().logger(), name << " goal rejected: the behavior server is "
                                          << (lifecycle_ ? veer::to_string(lifecycle_->state())
                                                         : "starting")
                                          << ", not active");
          return veer::GoalResponse::Reject;
        },
        [](const std::shared_ptr<Handle>&) { return veer::CancelResponse::Accept; },
        [this, name, codes, make](const std::shared_ptr<Handle>& h) {
          h->execute();
          stop("preempted by a new " + name + " goal");
          const double now = now_s();
          auto end = [this, h, name](veer::GoalStatus st, uint16_t code, const std::string& why) {
            typename A::Result r;
            r.total_elapsed_time(to_duration(running_ ? running_->behavior.elapsed(now_s()) : 0.0));
            r.error_code(code);
            r.error_msg(why);
            if (st == veer::GoalStatus::Succeeded) {
              VEER_INFO(node().logger(), name << ": succeeded, " << why);
              h->succeed(r);
            } else if (st == veer::GoalStatus::Canceled) {
              VEER_INFO(node().logger(), name << ": canceled, " << why);
              h->canceled(r);
            } else {
              VEER_WARN(node().logger(), name << ": aborted, " << why);
              h->abort(r);
            }
          };
          try {
            running_.emplace(Running{make(h->goal(), now), codes, [h] { return h->is_canceling(); },
                                     [this, h](const Behavior& b, double t) { feedback(*h, b, t); },
                                     end});
          } catch (const std::invalid_argument& e) {
            end(veer::GoalStatus::Aborted, codes.invalid_input, std::string("bad goal: ") + e.what());
            return;
          }
          VEER_INFO(node().logger(), name << ": started");
          tick();
        });
  }

  void feedback(veer::ServerGoalHandle<Spin>& h, const Behavior& b, double now) {
    Spin::Feedback f;
    f.angular_distance_traveled(static_cast<float>(b.progress(now)));
    h.publish_feedback(f);
  }
  void feedback(veer::ServerGoalHandle<BackUp>& h, const Behavior& b, double now) {
    BackUp::Feedback f;
    f.distance_traveled(static_cast<float>(b.progress(now)));
    h.publish_feedback(f);
  }
  void feedback(veer::ServerGoalHandle<Wait>& h, const Behavior& b, double now) {
    Wait::Feedback f;
    f.time_left(to_duration(b.progress(now)));
    h.publish_feedback(f);
  }

  // Ends the running behaviour's goal ABORTED with `why` and stops the robot.
  void stop(const std::string& why) {
    if (!running_) return;
    finish(veer::GoalStatus::Aborted, running_->codes.unknown, why);
  }

  void finish(veer::GoalStatus st, uint16_t code, const std::string& why) {
    const bool moved = running_->behavior.kind() != Behavior::Kind::kWait;
    running_->end(st, code, why);
    running_.reset();
    if (moved) cmd_->publish(0.0, 0.0);
  }

  // The footprint on the local costmap (in its frame) at a pose in local_frame; without a
  // costmap, or a transform to its frame, every pose counts as colliding.
  bool collides(const veer::nav::Pose2D& p) {
    const auto f = footprint_at(tf_, costmap_, local_frame_, p);
    return !f || veer::core::FootprintChecker(*f->view, *f->footprint).collides(f->x, f->y, f->yaw);
  }

  void tick() {
    if (!running_) return;
    const double now = now_s();
    if (running_->is_canceling()) return finish(veer::GoalStatus::Canceled, 0, "by its client");
    const auto pose = robot_pose(tf_, node(), local_frame_, base_frame_, limits_.pose_patience);
    const auto s = running_->behavior.step(now, pose,
                                           [this](const veer::nav::Pose2D& p) { return collides(p); });
    const Codes& c = running_->codes;
    switch (s.end) {
      case Behavior::End::kRunning:
        running_->feedback(running_->behavior, now);
        if (running_->behavior.kind() != Behavior::Kind::kWait) cmd_->publish(s.cmd.v, s.cmd.w);
        return;
      case Behavior::End::kSucceeded: return finish(veer::GoalStatus::Succeeded, 0, s.why);
      case Behavior::End::kTimeout: return finish(veer::GoalStatus::Aborted, c.timeout, s.why);
      case Behavior::End::kCollisionAhead:
        if (!veer::costmap::CostmapRegistry::instance().find(costmap_)) {
          return finish(veer::GoalStatus::Aborted, c.collision_ahead,
                        "no local costmap '" + costmap_ + "' to check the motion against");
        }
        return finish(veer::GoalStatus::Aborted, c.collision_ahead, s.why);
      case Behavior::End::kNoPose: return finish(veer::GoalStatus::Aborted, c.tf_error, s.why);
    }
  }

  veer::nav::BehaviorLimits limits_;
  std::string local_frame_, base_frame_, costmap_;
  std::optional<Running> running_;
  veer::TransformBuffer tf_;
  std::unique_ptr<veer::TransformListener> listener_;
  std::unique_ptr<veer::CmdVelPublisher> cmd_;
  std::shared_ptr<veer::ActionServer<Spin>> spin_;
  std::shared_ptr<veer::ActionServer<BackUp>> backup_;
  std::shared_ptr<veer::ActionServer<Wait>> wait_;
  std::shared_ptr<veer::Timer> timer_;
  std::unique_ptr<veer::Lifecycle> lifecycle_;
};

}  // namespace veer_navigator

VEER_REGISTER_COMPONENT(veer_navigator::BehaviorServer)
