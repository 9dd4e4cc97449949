// Nav2's follow_waypoints action (nav2_msgs/action/FollowWaypoints) over the navigator's own
// navigate_to_pose, as Nav2's waypoint_follower drives bt_navigator: the poses one after the
// other from goal_index, number_of_loops more times round; the feedback's current_waypoint is
// the index being driven to; a waypoint whose navigate_to_pose goal does not succeed is
// recorded in the result's missed_waypoints (with that goal's error code) and the next one
// follows (Nav2's stop_on_failure false). The goal then succeeds; a goal with no poses is
// aborted (UNKNOWN); a cancel cancels the waypoint's goal and ends CANCELED; a newer
// follow_waypoints goal preempts (the older ends ABORTED).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nav2_msgs/action/follow_waypoints.hpp>
#include <nav2_msgs/action/navigate_to_pose.hpp>

#include "veer_runtime/action_client.hpp"
#include "veer_runtime/action_server.hpp"
#include "veer_runtime/node.hpp"

namespace veer_navigator {

class WaypointFollower {
 public:
  using FollowWaypoints = nav2_msgs::action::FollowWaypoints;
  using NavigateToPose = nav2_msgs::action::NavigateToPose;
  using Handle = veer::ServerGoalHandle<FollowWaypoints>;

  /// Serves follow_waypoints on `node`, driving through `navigate` (navigate_to_pose).
  WaypointFollower(veer::Node& node, std::shared_ptr<veer::ActionClient<NavigateToPose>> navigate)
      : node_(node), navigate_(std::move(navigate)) {
    server_ = veer::create_action_server<FollowWaypoints>(
        node_, "follow_waypoints",
        [](const veer::GoalId&, const FollowWaypoints::Goal&) { return veer::GoalResponse::Accept; },
        [](const std::shared_ptr<Handle>&) { return veer::CancelResponse::Accept; },
        [this](const std::shared_ptr<Handle>& h) { on_accepted(h); });
  }

  /// Passes a cancel of the follow goal on to the waypoint's goal; call at the node's rate.
  void tick() {
    if (!current_ || !current_->is_active() || !current_->is_canceling() || cancel_sent_) return;
    cancel_sent_ = true;
    if (nav_goal_) {
      navigate_->async_cancel_goal(*nav_goal_, nullptr);
    } else {
      current_->canceled(result_);
    }
  }

 private:
  void on_accepted(const std::shared_ptr<Handle>& h) {
    h->execute();
    if (current_ && current_->is_active()) {
      FollowWaypoints::Result r = result_;
      r.error_msg("preempted by a new follow_waypoints goal");
      current_->abort(r);
    }
    current_ = h;
    result_ = FollowWaypoints::Result{};
    cancel_sent_ = false;
    nav_goal_.reset();
    ++generation_;
    if (h->goal().poses().empty()) {
      result_.error_code(nav2_msgs::action::FollowWaypoints_Result_Constants::UNKNOWN);
      result_.error_msg("the goal has no poses");
      VEER_WARN(node_.logger(), "follow_waypoints: the goal has no poses");
      h->abort(result_);
      return;
    }
    index_ = h->goal().goal_index();
    loops_done_ = 0;
    next();
  }

  // Drives to waypoint index_ (wrapping into the next loop), or ends the goal.
  void next() {
    const auto& poses = current_->goal().poses();
    if (index_ >= poses.size()) {
      ++loops_done_;
      index_ = 0;
      if (loops_done_ > current_->goal().number_of_loops()) {
        VEER_INFO(node_.logger(), "follow_waypoints: done, " << result_.missed_waypoints().size()
                                                             << " missed");
        current_->succeed(result_);
        return;
      }
    }
    FollowWaypoints::Feedback f;
    f.current_waypoint(static_cast<uint32_t>(index_));
    current_->publish_feedback(f);
    NavigateToPose::Goal g;
    g.pose(poses[index_]);
    veer::ActionClient<NavigateToPose>::SendGoalOptions o;
    const uint64_t generation = generation_;
    o.result = [this, generation](const veer::ActionClient<NavigateToPose>::WrappedResult& r) {
      if (generation == generation_) on_waypoint_done(r);
    };
    VEER_INFO(node_.logger(), "follow_waypoints: waypoint " << index_ << " of " << poses.size());
    nav_goal_ = navigate_->async_send_goal(g, o);
  }

  void on_waypoint_done(const veer::ActionClient<NavigateToPose>::WrappedResult& r) {
    nav_goal_.reset();
    if (!current_ || !current_->is_active()) return;
    if (current_->is_canceling()) {
      current_->canceled(result_);
      return;
    }
    if (r.status != veer::GoalStatus::Succeeded) {
      nav2_msgs::msg::MissedWaypoint missed;
      missed.index(static_cast<uint32_t>(index_));
      missed.goal(current_->goal().poses()[index_]);
      missed.error_code(r.result.error_code());
      result_.missed_waypoints().push_back(missed);
      VEER_WARN(node_.logger(), "follow_waypoints: missed waypoint "
                                    << index_ << " (" << veer::to_string(r.status) << ": "
                                    << r.result.error_msg() << ")");
    }
    ++index_;
    next();
  }

  veer::Node& node_;
  std::shared_ptr<veer::ActionClient<NavigateToPose>> navigate_;
  std::shared_ptr<veer::ActionServer<FollowWaypoints>> server_;
  std::shared_ptr<Handle> current_;
  FollowWaypoints::Result result_;
  std::optional<veer::GoalId> nav_goal_;
  std::size_t index_{0};
  uint32_t loops_done_{0};
  uint64_t generation_{0};
  bool cancel_sent_{false};
};

}  // namespace veer_navigator
