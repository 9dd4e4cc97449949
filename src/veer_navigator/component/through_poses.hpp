// Nav2's navigate_through_poses action (nav2_msgs/action/NavigateThroughPoses) over the
// navigator's own navigate_to_pose: the poses one after the other, each a navigate_to_pose goal
// of its own (so the robot comes to each pose and stops there, where Nav2 plans through them
// without stopping). The feedback is the pose's goal's (current pose, recoveries, distance and
// time remaining to that pose), with navigation_time since the goal began and
// number_of_poses_remaining the poses after the one being driven to. A pose whose goal does not
// succeed ends the goal ABORTED with that goal's error code and "pose I: why"; after the last
// the goal succeeds. A goal with no poses is aborted; a cancel cancels the pose's goal and ends
// CANCELED; a newer navigate_through_poses goal preempts (the older ends ABORTED).
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include <nav2_msgs/action/navigate_through_poses.hpp>

#include "pose_sequence.hpp"

namespace veer_navigator {

class ThroughPoses : public PoseSequence<nav2_msgs::action::NavigateThroughPoses> {
 public:
  using NavigateThroughPoses = nav2_msgs::action::NavigateThroughPoses;

  /// Serves navigate_through_poses on `node`, driving through `navigate` (navigate_to_pose).
  ThroughPoses(veer::Node& node, std::shared_ptr<veer::ActionClient<NavigateToPose>> navigate)
      : PoseSequence(node, std::move(navigate), "navigate_through_poses") {}

 private:
  void start() override {
    began_ = node_.now();
    index_ = 0;
    if (current_->goal().poses().empty()) {
      result_.error_msg("the goal has no poses");
      VEER_WARN(node_.logger(), "navigate_through_poses: the goal has no poses");
      current_->abort(result_);
      return;
    }
    next();
  }

  // Drives to pose index_, or ends the goal after the last.
  void next() {
    const auto& poses = current_->goal().poses();
    if (index_ >= poses.size()) {
      VEER_INFO(node_.logger(), "navigate_through_poses: done, " << poses.size() << " poses");
      current_->succeed(result_);
      return;
    }
    VEER_INFO(node_.logger(), "navigate_through_poses: pose " << index_ << " of " << poses.size());
    drive_to(poses[index_]);
  }

  void pose_feedback(const NavigateToPose::Feedback& in) override {
    NavigateThroughPoses::Feedback f;
    f.current_pose(in.current_pose());
    const veer::Time t = veer::Time::from_seconds((node_.now() - began_).seconds());
    f.navigation_time().sec(t.sec());
    f.navigation_time().nanosec(t.nanosec());
    f.estimated_time_remaining(in.estimated_time_remaining());
    f.number_of_recoveries(in.number_of_recoveries());
    f.distance_remaining(in.distance_remaining());
    f.number_of_poses_remaining(
        static_cast<int16_t>(current_->goal().poses().size() - index_ - 1));
    current_->publish_feedback(f);
  }

  void pose_done(const NavResult& r) override {
    if (r.status != veer::GoalStatus::Succeeded) {
      result_.error_code(r.result.error_code());
      result_.error_msg("pose " + std::to_string(index_) + ": " + r.result.error_msg());
      VEER_WARN(node_.logger(), "navigate_through_poses: " << result_.error_msg());
      current_->abort(result_);
      return;
    }
    ++index_;
    next();
  }

  veer::Time began_{};
  std::size_t index_{0};
};

}  // namespace veer_navigator
