// veer_demo::Waiter: the action demo, Nav2's `wait` behaviour in small. It serves the action
// /wait (nav2_msgs/action/Wait): a goal asks to wait `time`; while waiting, the feedback gives
// the time left every `feedback_period` seconds; the goal succeeds once the time has passed
// (result: the time waited), ends as canceled on a cancel, and a new goal preempts (aborts)
// the one running. Goals of a negative or longer than `max_wait` time are rejected.
// It is a managed node (veer_runtime/lifecycle.hpp): it takes goals only while active, and
// deactivating it aborts the goal running. With `autostart` it configures and activates itself.
//
// Actions:    serves /wait (nav2_msgs/action/Wait)
// Services:   the lifecycle services of /waiter (~/get_state, ~/change_state, ...)
// Parameters: feedback_period (double, 0.1, [0.001, 10]), max_wait (double, 3600, [0, 1e6]),
//             result_timeout (double, 900, [0, 1e6]: seconds a finished goal's result is kept),
//             autostart (bool, true: configure and activate at start)
#include <nav2_msgs/action/wait.hpp>

#include "veer_runtime/action_server.hpp"
#include "veer_runtime/component.hpp"
#include "veer_runtime/lifecycle.hpp"

namespace veer_demo {

class Waiter : public veer::Component {
 public:
  using Wait = nav2_msgs::action::Wait;
  using Handle = veer::ServerGoalHandle<Wait>;

  explicit Waiter(const veer::ComponentOptions& options) : veer::Component(options) {
    auto& p = node().parameters();
    const double period = p.declare<double>("feedback_period", 0.1, "Seconds between feedbacks.",
                                            veer::FloatingPointRange{0.001, 10.0});
    max_wait_ = p.declare<double>("max_wait", 3600.0, "Longest wait a goal may ask, seconds.",
                                  veer::FloatingPointRange{0.0, 1e6});
    veer::ActionServerOptions server_options;
    server_options.result_timeout = veer::Duration::from_seconds(
        p.declare<double>("result_timeout", 900.0, "Seconds a finished goal's result is kept.",
                          veer::FloatingPointRange{0.0, 1e6}));
    server_ = veer::create_action_server<Wait>(
        node(), "wait", [this](const veer::GoalId&, const Wait::Goal& g) { return on_goal(g); },
        [](const std::shared_ptr<Handle>&) { return veer::CancelResponse::Accept; },
        [this](const std::shared_ptr<Handle>& h) { on_accepted(h); }, server_options);
    timer_ = node().create_timer(veer::Duration::from_seconds(period), [this] { tick(); });
    veer::LifecycleCallbacks callbacks;
    callbacks.on_deactivate = [this] {
      if (current_ && current_->is_active()) {
        VEER_INFO(node().logger(),
                  "deactivated: aborting goal " << veer::to_string(current_->goal_id()));
        end(current_, veer::GoalStatus::Aborted);
      }
      return veer::CallbackReturn::Success;
    };
    lifecycle_ = std::make_unique<veer::Lifecycle>(node(), callbacks);
    lifecycle_->start_if_autostart();
  }

 private:
  static veer::Duration of(const builtin_interfaces::msg::Duration& d) {
    return veer::Duration{static_cast<int64_t>(d.sec()) * 1000000000LL + d.nanosec()};
  }
  static builtin_interfaces::msg::Duration to_msg(veer::Duration d) {
    builtin_interfaces::msg::Duration m;
    const veer::Time t{d.ns};
    m.sec(t.sec());
    m.nanosec(t.nanosec());
    return m;
  }

  veer::GoalResponse on_goal(const Wait::Goal& g) {
    if (!lifecycle_->is_active()) {
      VEER_WARN(node().logger(), "wait goal rejected: the node is "
                                     << veer::to_string(lifecycle_->state()) << ", not active");
      return veer::GoalResponse::Reject;
    }
    const veer::Duration asked = of(g.time());
    if (asked.ns < 0 || asked.seconds() > max_wait_) {
      VEER_WARN(node().logger(), "wait goal of " << asked.seconds()
                                                 << " s rejected: it must be in [0, " << max_wait_
                                                 << "] s");
      return veer::GoalResponse::Reject;
    }
    return veer::GoalResponse::Accept;
  }

  void on_accepted(const std::shared_ptr<Handle>& h) {
    if (current_ && current_->is_active()) {
      VEER_INFO(node().logger(),
                "goal " << veer::to_string(current_->goal_id()) << " preempted by a new goal");
      end(current_, veer::GoalStatus::Aborted);
    }
    h->execute();
    current_ = h;
    started_ = node().now();
  }

  void end(const std::shared_ptr<Handle>& h, veer::GoalStatus how) {
    Wait::Result r;
    r.total_elapsed_time(to_msg(node().now() - started_));
    if (how == veer::GoalStatus::Succeeded) h->succeed(r);
    if (how == veer::GoalStatus::Canceled) h->canceled(r);
    if (how == veer::GoalStatus::Aborted) h->abort(r);
  }

  void tick() {
    if (!current_ || !current_->is_active()) return;
    if (current_->is_canceling()) {
      end(current_, veer::GoalStatus::Canceled);
      return;
    }
    const veer::Duration left = of(current_->goal().time()) - (node().now() - started_);
    if (left.ns <= 0) {
      end(current_, veer::GoalStatus::Succeeded);
      return;
    }
    Wait::Feedback f;
    f.time_left(to_msg(left));
    current_->publish_feedback(f);
  }

  double max_wait_{3600.0};
  std::unique_ptr<veer::Lifecycle> lifecycle_;
  std::shared_ptr<veer::ActionServer<Wait>> server_;
  std::shared_ptr<Handle> current_;
  veer::Time started_;
  std::shared_ptr<veer::Timer> timer_;
};

}  // namespace veer_demo

VEER_REGISTER_COMPONENT(veer_demo::Waiter)
