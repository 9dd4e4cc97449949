// An action client for any action type by name ("nav2_msgs/action/NavigateToPose"), over CDR
// bytes (used by `veer action send_goal`): the caller encodes the T_SendGoal_Request and decodes
// the answers, the feedback messages and the T_GetResult_Response with the type registry's
// codec. Callbacks run on the node's executor.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "veer_runtime/action_client.hpp"

namespace veer {

class GenericActionClient : public ActionClientBase {
 public:
  using BytesCallback = std::function<void(const std::vector<uint8_t>& cdr)>;

  /// Throws veer::Error naming `action_type` when interfaces/ has no such action.
  GenericActionClient(Node& node, const std::string& action, const std::string& action_type);

  /// Creates the endpoints; `on_feedback` gets every T_FeedbackMessage on the action's
  /// feedback topic (of every goal).
  void start(BytesCallback on_feedback);
  /// Sends a serialized T_SendGoal_Request; `on_answer` gets the T_SendGoal_Response.
  void send_goal(const std::vector<uint8_t>& request, BytesCallback on_answer);
  /// Sends a serialized T_GetResult_Request; `on_result` gets the T_GetResult_Response once the
  /// goal has ended.
  void get_result(const std::vector<uint8_t>& request, BytesCallback on_result);

 protected:
  std::size_t feedback_publishers() const override;

 private:
  std::shared_ptr<GenericSubscription> feedback_sub_;
};

/// The DDS names and type hashes of the services of action type "pkg/action/T" (suffix
/// "SendGoal" or "GetResult"); throws veer::Error naming the type when it is unknown.
ServiceTypes action_service_types(const std::string& action_type, const std::string& suffix);

}  // namespace veer
