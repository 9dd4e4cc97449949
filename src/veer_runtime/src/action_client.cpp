#include "veer_runtime/action_client.hpp"

#include <thread>

#include "veer_runtime/error.hpp"

namespace veer {

using CancelGoal = action_msgs::srv::CancelGoal;

ActionClientBase::ActionClientBase(Node& node, const std::string& action,
                                   const std::string& action_type, const ServiceTypes& send_goal,
                                   const ServiceTypes& get_result)
    : node_(node),
      name_(node.resolve_name(action)),
      type_(action_type),
      send_goal_types_(send_goal),
      get_result_types_(get_result) {}

ActionClientBase::~ActionClientBase() = default;

void ActionClientBase::start_base() {
  send_goal_ = std::make_shared<detail::ChannelClient>(node_, action_names::send_goal(name_),
                                                       send_goal_types_);
  cancel_goal_ = std::make_shared<detail::ChannelClient>(node_, action_names::cancel_goal(name_),
                                                         service_types<CancelGoal>());
  get_result_ = std::make_shared<detail::ChannelClient>(node_, action_names::get_result(name_),
                                                        get_result_types_);
  send_goal_->start();
  cancel_goal_->start();
  get_result_->start();
  std::weak_ptr<ActionClientBase> weak = weak_from_this();
  status_sub_ = node_.create_subscription<action_msgs::msg::GoalStatusArray>(
      action_names::status(name_), qos::action_status(),
      [weak](const action_msgs::msg::GoalStatusArray& array) {
        auto self = weak.lock();
        if (!self) return;
        std::lock_guard<std::mutex> lock(self->mutex_);
        for (const auto& s : array.status_list()) {
          self->statuses_[s.goal_info().goal_id().uuid()] = static_cast<GoalStatus>(s.status());
        }
      });
}

bool ActionClientBase::action_server_is_ready() const {
  return send_goal_->server_ready() && cancel_goal_->server_ready() &&
         get_result_->server_ready() && status_sub_->publisher_count() > 0 &&
         feedback_publishers() > 0;
}

bool ActionClientBase::wait_for_action_server(std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!action_server_is_ready()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

void ActionClientBase::send_goal_request(const std::vector<uint8_t>& request,
                                         detail::ReplyHandler on_reply) {
  send_goal_->send(request, std::move(on_reply));
}

void ActionClientBase::send_result_request(const std::vector<uint8_t>& request,
                                           detail::ReplyHandler on_reply) {
  get_result_->send(request, std::move(on_reply));
}

void ActionClientBase::cancel(const GoalId& id, Time stamp, CancelCallback done) {
  CancelGoal::Request request;
  request.goal_info().goal_id().uuid(id);
  request.goal_info().stamp().sec(stamp.sec());
  request.goal_info().stamp().nanosec(stamp.nanosec());
  std::weak_ptr<ActionClientBase> weak = weak_from_this();
  cancel_goal_->send(detail::serialize(request),
                     [done = std::move(done), weak](const std::vector<uint8_t>& bytes) {
                       auto self = weak.lock();
                       if (!self) return;
                       CancelGoal::Response response;
                       if (!detail::deserialize(bytes, response)) {
                         VEER_WARN(self->node_.logger(),
                                   "action '" << self->name_ << "': malformed answer to a cancel");
                         response.return_code(static_cast<int8_t>(CancelReturnCode::Rejected));
                       }
                       if (done) done(response);
                     });
}

void ActionClientBase::async_cancel_goal(const GoalId& id, CancelCallback done) {
  cancel(id, Time{}, std::move(done));
}

void ActionClientBase::async_cancel_all_goals(CancelCallback done) {
  cancel(GoalId{}, Time{}, std::move(done));
}

void ActionClientBase::async_cancel_goals_before(Time stamp, CancelCallback done) {
  cancel(GoalId{}, stamp, std::move(done));
}

GoalStatus ActionClientBase::last_status(const GoalId& id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = statuses_.find(id);
  return it == statuses_.end() ? GoalStatus::Unknown : it->second;
}

}  // namespace veer
