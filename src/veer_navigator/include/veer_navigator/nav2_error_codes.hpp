// The error codes of Nav2 Jazzy's actions for the navigator's outcomes, so that a
// navigate_to_pose result says what Nav2's would: ComputePathToPose's codes (200s) for a goal
// the navigator refuses or a plan that does not come, FollowPath's (100s) for a robot that
// cannot follow it. The numbers are those of nav2_msgs/action/ComputePathToPose.action and
// FollowPath.action in Jazzy.
#pragma once

#include <cstdint>
#include <string>

namespace veer::nav {

namespace nav2_error {
inline constexpr uint16_t kNone = 0;
// nav2_msgs/action/FollowPath
inline constexpr uint16_t kFollowPathUnknown = 100;
inline constexpr uint16_t kPatienceExceeded = 104;
inline constexpr uint16_t kFailedToMakeProgress = 105;
inline constexpr uint16_t kNoValidControl = 106;
// nav2_msgs/action/ComputePathToPose
inline constexpr uint16_t kPlannerUnknown = 200;
inline constexpr uint16_t kTfError = 202;
inline constexpr uint16_t kGoalOutsideMap = 204;
inline constexpr uint16_t kGoalOccupied = 206;
inline constexpr uint16_t kPlannerTimeout = 207;
inline constexpr uint16_t kNoValidPath = 208;
}  // namespace nav2_error

/// The code of a goal refused for `why` (what check_goal() or the navigator component's own
/// checks say): outside the costmap or not finite -> GOAL_OUTSIDE_MAP, in an obstacle or in
/// unknown space -> GOAL_OCCUPIED, no transform -> TF_ERROR, else ComputePathToPose's UNKNOWN.
uint16_t goal_error_code(const std::string& why);

/// The code of a goal the Navigator aborted with `reason` (its reason()): the planner gave up
/// -> NO_VALID_PATH, no plan in time -> TIMEOUT, recoveries exhausted while blocked ->
/// PATIENCE_EXCEEDED, otherwise exhausted -> FAILED_TO_MAKE_PROGRESS, a lasting sensor fault ->
/// NO_VALID_CONTROL, else FollowPath's UNKNOWN.
uint16_t abort_error_code(const std::string& reason);

}  // namespace veer::nav
