// What action servers and clients share: goal ids, goal states, the answers to goal and cancel
// requests, and the names and QoS of an action's services and topics as rcl_action has them.
//
// For an action `A` (fully qualified) of type pkg/action/T:
//   A/_action/send_goal    service  pkg/action/T_SendGoal
//   A/_action/cancel_goal  service  action_msgs/srv/CancelGoal
//   A/_action/get_result   service  pkg/action/T_GetResult
//   A/_action/feedback     topic    pkg/action/T_FeedbackMessage  (reliable, volatile, depth 10)
//   A/_action/status       topic    action_msgs/msg/GoalStatusArray (reliable, transient local,
//                                                                     depth 1)
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "veer_runtime/qos.hpp"
#include "veer_runtime/time.hpp"

namespace veer {

/// A goal's id: the 16 bytes of its unique_identifier_msgs/UUID.
using GoalId = std::array<uint8_t, 16>;

/// A random (version 4) UUID, as rclpy and rclcpp make for each goal.
GoalId random_goal_id();
/// "0f1e2d3c-..." (the canonical UUID form).
std::string to_string(const GoalId& id);
/// Parses the canonical form (32 hex digits, dashes optional); throws veer::Error naming the
/// text when it is not one.
GoalId goal_id_from_string(const std::string& text);
/// True for the all-zero id (a cancel request's "every goal").
bool is_zero(const GoalId& id);

/// action_msgs/msg/GoalStatus's STATUS_* values.
enum class GoalStatus : int8_t {
  Unknown = 0,
  Accepted = 1,
  Executing = 2,
  Canceling = 3,
  Succeeded = 4,
  Canceled = 5,
  Aborted = 6,
};
/// "ACCEPTED", "SUCCEEDED", ... as the constants are named.
const char* to_string(GoalStatus status);
/// True for Succeeded, Canceled and Aborted.
bool is_terminal(GoalStatus status);

/// action_msgs/srv/CancelGoal's ERROR_* return codes.
enum class CancelReturnCode : int8_t {
  None = 0,
  Rejected = 1,
  UnknownGoalId = 2,
  GoalTerminated = 3,
};
const char* to_string(CancelReturnCode code);

/// What a server's goal callback answers.
enum class GoalResponse { Reject, Accept };
/// What a server's cancel callback answers.
enum class CancelResponse { Reject, Accept };

namespace action_names {
inline std::string send_goal(const std::string& action) { return action + "/_action/send_goal"; }
inline std::string cancel_goal(const std::string& action) {
  return action + "/_action/cancel_goal";
}
inline std::string get_result(const std::string& action) { return action + "/_action/get_result"; }
inline std::string feedback(const std::string& action) { return action + "/_action/feedback"; }
inline std::string status(const std::string& action) { return action + "/_action/status"; }
}  // namespace action_names

namespace qos {
/// rmw_qos_profile_default, rcl_action's feedback QoS.
inline QoS action_feedback() { return QoS{}; }
/// rcl_action_qos_profile_status_default: reliable, transient local, keep last 1.
inline QoS action_status() { return QoS{}.transient_local().keep_last(1); }
}  // namespace qos

/// rcl_action's default result_timeout: a finished goal's result is kept 15 minutes.
inline constexpr Duration kDefaultResultTimeout{900LL * 1000000000LL};

}  // namespace veer
