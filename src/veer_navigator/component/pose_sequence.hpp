// What Nav2's actions over a sequence of poses share when Veer serves them over the
// navigator's own navigate_to_pose (follow_waypoints: waypoint_follower.hpp;
// navigate_through_poses: through_poses.hpp): one goal at a time, a newer one preempting (the
// older ends ABORTED), each pose driven to by a navigate_to_pose goal, and a cancel passed on
// to that pose's goal, after which the sequence's goal ends CANCELED.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <geometry_msgs/msg/pose_stamped.hpp>
#include <nav2_msgs/action/navigate_to_pose.hpp>

#include "veer_runtime/action_client.hpp"
#include "veer_runtime/action_server.hpp"
#include "veer_runtime/node.hpp"

namespace veer_navigator {

template <class A>
class PoseSequence {
 public:
  using NavigateToPose = nav2_msgs::action::NavigateToPose;
  using NavResult = typename veer::ActionClient<NavigateToPose>::WrappedResult;
  using Handle = veer::ServerGoalHandle<A>;

  /// Serves `action` on `node`, driving through `navigate` (navigate_to_pose).
  PoseSequence(veer::Node& node, std::shared_ptr<veer::ActionClient<NavigateToPose>> navigate,
               std::string action)
      : node_(node), navigate_(std::move(navigate)), action_(std::move(action)) {
    server_ = veer::create_action_server<A>(
        node_, action_,
        [](const veer::GoalId&, const typename A::Goal&) { return veer::GoalResponse::Accept; },
        [](const std::shared_ptr<Handle>&) { return veer::CancelResponse::Accept; },
        [this](const std::shared_ptr<Handle>& h) { on_accepted(h); });
  }
  virtual ~PoseSequence() = default;
  PoseSequence(const PoseSequence&) = delete;
  PoseSequence& operator=(const PoseSequence&) = delete;

  /// Passes a cancel of the sequence's goal on to the pose's goal; call at the node's rate.
  void tick() {
    if (!current_ || !current_->is_active() || !current_->is_canceling() || cancel_sent_) return;
    cancel_sent_ = true;
    if (nav_goal_) {
      navigate_->async_cancel_goal(*nav_goal_, nullptr);
    } else {
      current_->canceled(result_);
    }
  }

 protected:
  /// A new goal, current_, begins (result_ is fresh).
  virtual void start() = 0;
  /// The pose's navigate_to_pose goal ended, and the sequence's goal is not being canceled.
  virtual void pose_done(const NavResult& r) = 0;
  /// Feedback of the pose's goal.
  virtual void pose_feedback(const typename NavigateToPose::Feedback&) {}

  void drive_to(const geometry_msgs::msg::PoseStamped& pose) {
    typename NavigateToPose::Goal g;
    g.pose(pose);
    typename veer::ActionClient<NavigateToPose>::SendGoalOptions o;
    const uint64_t generation = generation_;
    o.feedback = [this, generation](const veer::GoalId&,
                                    const typename NavigateToPose::Feedback& f) {
      if (generation == generation_) pose_feedback(f);
    };
    o.result = [this, generation](const NavResult& r) {
      if (generation == generation_) on_pose_done(r);
    };
    nav_goal_ = navigate_->async_send_goal(g, o);
  }

  veer::Node& node_;
  std::shared_ptr<Handle> current_;
  typename A::Result result_;
  const std::string& action() const { return action_; }

 private:
  void on_accepted(const std::shared_ptr<Handle>& h) {
    h->execute();
    if (current_ && current_->is_active()) {
      typename A::Result r = result_;
      r.error_msg("preempted by a new " + action_ + " goal");
      current_->abort(r);
    }
    current_ = h;
    result_ = typename A::Result{};
    cancel_sent_ = false;
    nav_goal_.reset();
    ++generation_;
    start();
  }

  void on_pose_done(const NavResult& r) {
    nav_goal_.reset();
    if (!current_ || !current_->is_active()) return;
    if (current_->is_canceling()) {
      current_->canceled(result_);
      return;
    }
    pose_done(r);
  }

  std::shared_ptr<veer::ActionClient<NavigateToPose>> navigate_;
  std::string action_;
  std::shared_ptr<veer::ActionServer<A>> server_;
  std::optional<veer::GoalId> nav_goal_;
  uint64_t generation_{0};
  bool cancel_sent_{false};
};

}  // namespace veer_navigator
