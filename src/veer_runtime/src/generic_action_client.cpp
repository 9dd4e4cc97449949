#include "veer_runtime/generic_action_client.hpp"

#include <veer_interfaces/type_registry.hpp>

#include "veer_runtime/error.hpp"

namespace veer {

namespace {

const introspection::TypeDescription& action_part(const std::string& action_type,
                                                  const std::string& part) {
  if (action_type.find("/action/") == std::string::npos) {
    throw Error("'" + action_type + "' is not an action type (pkg/action/Name)");
  }
  const auto* t = introspection::find_type(action_type + "_" + part);
  if (t == nullptr) throw Error("unknown action type '" + action_type + "'");
  return *t;
}

// Generous enough for every goal and result of interfaces/; the pool grows beyond it.
constexpr uint32_t kSizeHint = 4096;

}  // namespace

ServiceTypes action_service_types(const std::string& action_type, const std::string& suffix) {
  const auto& request = action_part(action_type, suffix + "_Request");
  const auto& response = action_part(action_type, suffix + "_Response");
  return ServiceTypes{std::string(request.dds_name),  std::string(request.type_hash),  kSizeHint,
                      std::string(response.dds_name), std::string(response.type_hash), kSizeHint};
}

GenericActionClient::GenericActionClient(Node& node, const std::string& action,
                                         const std::string& action_type)
    : ActionClientBase(node, action, action_type, action_service_types(action_type, "SendGoal"),
                       action_service_types(action_type, "GetResult")) {
  action_part(action_type, "FeedbackMessage");
}

void GenericActionClient::start(BytesCallback on_feedback) {
  feedback_sub_ = node_.create_generic_subscription(
      action_names::feedback(name()), type() + "_FeedbackMessage", qos::action_feedback(),
      [on_feedback = std::move(on_feedback)](const std::vector<uint8_t>& cdr, const MessageInfo&) {
        if (on_feedback) on_feedback(cdr);
      });
  start_base();
}

void GenericActionClient::send_goal(const std::vector<uint8_t>& request, BytesCallback on_answer) {
  send_goal_request(request, std::move(on_answer));
}

void GenericActionClient::get_result(const std::vector<uint8_t>& request, BytesCallback on_result) {
  send_result_request(request, std::move(on_result));
}

std::size_t GenericActionClient::feedback_publishers() const {
  return feedback_sub_ ? feedback_sub_->publisher_count() : 0;
}

}  // namespace veer
