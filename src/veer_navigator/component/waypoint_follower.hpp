// Nav2's follow_waypoints action (nav2_msgs/action/FollowWaypoints) over the navigator's own
// navigate_to_pose, as Nav2's waypoint_follower drives bt_navigator: the poses one after the
// other from goal_index, number_of_loops more times round; the feedback's current_waypoint is
// the index being driven to; a waypoint whose navigate_to_pose goal does not succeed is
// recorded in the result's missed_waypoints (with that goal's error code) and the next one
// follows (Nav2's stop_on_failure false). The goal then succeeds; a goal with no poses is
// aborted (UNKNOWN); a cancel cancels the waypoint's goal and ends CANCELED; a newer
// follow_waypoints goal preempts (the older ends ABORTED).
#pragma once

#include <cstddef>
#include <memory>

#include <nav2_msgs/action/follow_waypoints.hpp>

#include "pose_sequence.hpp"

namespace veer_navigator {

class WaypointFollower : public PoseSequence<nav2_msgs::action::FollowWaypoints> {
 public:
  using FollowWaypoints = nav2_msgs::action::FollowWaypoints;

  /// Serves follow_waypoints on `node`, driving through `navigate` (navigate_to_pose).
  WaypointFollower(veer::Node& node, std::shared_ptr<veer::ActionClient<NavigateToPose>> navigate)
      : PoseSequence(node, std::move(navigate), "follow_waypoints") {}

 private:
  void start() override {
    if (current_->goal().poses().empty()) {
      result_.error_code(nav2_msgs::action::FollowWaypoints_Result_Constants::UNKNOWN);
      result_.error_msg("the goal has no poses");
      VEER_WARN(node_.logger(), "follow_waypoints: the goal has no poses");
      current_->abort(result_);
      return;
    }
    index_ = current_->goal().goal_index();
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
    VEER_INFO(node_.logger(), "follow_waypoints: waypoint " << index_ << " of " << poses.size());
    drive_to(poses[index_]);
  }

  void pose_done(const NavResult& r) override {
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

  std::size_t index_{0};
  uint32_t loops_done_{0};
};

}  // namespace veer_navigator
