#include "veer_runtime/action_server.hpp"

#include <algorithm>

#include "unique_identifier_msgs/msg/uuid.hpp"
#include "veer_runtime/error.hpp"

namespace veer {

namespace {

using CancelGoal = action_msgs::srv::CancelGoal;

bool allowed(GoalStatus from, GoalStatus to) {
  switch (from) {
    case GoalStatus::Accepted:
      return to == GoalStatus::Executing || to == GoalStatus::Canceling;
    case GoalStatus::Executing:
      return to == GoalStatus::Canceling || to == GoalStatus::Succeeded ||
             to == GoalStatus::Aborted;
    case GoalStatus::Canceling:
      return to == GoalStatus::Succeeded || to == GoalStatus::Aborted || to == GoalStatus::Canceled;
    default:
      return false;
  }
}

bool cancelable(GoalStatus s) { return s == GoalStatus::Accepted || s == GoalStatus::Executing; }

Time stamp_of(const builtin_interfaces::msg::Time& t) {
  return Time::from_msg(t.sec(), t.nanosec());
}

action_msgs::msg::GoalInfo goal_info(const GoalId& id, Time stamp) {
  action_msgs::msg::GoalInfo info;
  info.goal_id().uuid(id);
  info.stamp().sec(stamp.sec());
  info.stamp().nanosec(stamp.nanosec());
  return info;
}

}  // namespace

ActionServerBase::ActionServerBase(Node& node, const std::string& action,
                                   const std::string& action_type, const ServiceTypes& send_goal,
                                   const ServiceTypes& get_result,
                                   const ActionServerOptions& options)
    : node_(node),
      name_(node.resolve_name(action)),
      type_(action_type),
      send_goal_types_(send_goal),
      get_result_types_(get_result),
      options_(options) {
  if (options_.result_timeout.ns < 0) {
    throw Error("action '" + name_ + "': result_timeout must not be negative");
  }
}

ActionServerBase::~ActionServerBase() = default;

void ActionServerBase::start_base() {
  std::weak_ptr<ActionServerBase> weak = weak_from_this();
  status_pub_ = node_.create_publisher<action_msgs::msg::GoalStatusArray>(
      action_names::status(name_), qos::action_status());
  send_goal_ = std::make_shared<detail::ChannelServer>(
      node_, action_names::send_goal(name_), send_goal_types_,
      [weak](const std::vector<uint8_t>& request, const detail::ReplyTarget& target) {
        if (auto self = weak.lock()) {
          self->expire_goals();
          self->on_send_goal(request, target);
        }
      });
  cancel_goal_ = std::make_shared<detail::ChannelServer>(
      node_, action_names::cancel_goal(name_), service_types<CancelGoal>(),
      [weak](const std::vector<uint8_t>& request, const detail::ReplyTarget& target) {
        if (auto self = weak.lock()) {
          self->expire_goals();
          self->handle_cancel(request, target);
        }
      });
  get_result_ = std::make_shared<detail::ChannelServer>(
      node_, action_names::get_result(name_), get_result_types_,
      [weak](const std::vector<uint8_t>& request, const detail::ReplyTarget& target) {
        if (auto self = weak.lock()) {
          self->expire_goals();
          self->handle_get_result(request, target);
        }
      });
  send_goal_->start();
  cancel_goal_->start();
  get_result_->start();
  // Expiry is also checked on every request; the timer forgets results nobody asks for.
  const Duration period{
      std::clamp<int64_t>(options_.result_timeout.ns / 2, 10000000LL, 1000000000LL)};
  expiry_timer_ = node_.create_timer(period, [weak] {
    if (auto self = weak.lock()) self->expire_goals();
  });
  publish_status();
}

std::size_t ActionServerBase::goal_count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return goals_.size();
}

GoalStatus ActionServerBase::status(const GoalId& id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = goals_.find(id);
  return it == goals_.end() ? GoalStatus::Unknown : it->second.status;
}

void ActionServerBase::add_goal(const GoalId& id, Time stamp) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    TrackedGoal goal;
    goal.stamp = stamp;
    goals_[id] = std::move(goal);
    order_.push_back(id);
  }
  publish_status();
}

void ActionServerBase::transition(const GoalId& id, GoalStatus to) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = goals_.find(id);
    if (it == goals_.end()) {
      throw Error("action '" + name_ + "': goal " + to_string(id) + " is unknown");
    }
    if (is_terminal(to) || !allowed(it->second.status, to)) {
      throw Error("action '" + name_ + "': goal " + to_string(id) + " cannot go from " +
                  to_string(it->second.status) + " to " + to_string(to));
    }
    it->second.status = to;
  }
  publish_status();
}

void ActionServerBase::finish(const GoalId& id, GoalStatus to,
                              const std::vector<uint8_t>& result_response) {
  std::vector<detail::ReplyTarget> waiting;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = goals_.find(id);
    if (it == goals_.end()) {
      throw Error("action '" + name_ + "': goal " + to_string(id) + " is unknown");
    }
    if (!is_terminal(to) || !allowed(it->second.status, to)) {
      throw Error("action '" + name_ + "': goal " + to_string(id) + " cannot go from " +
                  to_string(it->second.status) + " to " + to_string(to));
    }
    it->second.status = to;
    it->second.finished = node_.now();
    it->second.result_response = result_response;
    waiting.swap(it->second.waiting);
  }
  publish_status();
  for (const auto& target : waiting) get_result_->reply(target, result_response);
  expire_goals();  // a result_timeout of zero forgets the goal at once
}

void ActionServerBase::reply_send_goal(const detail::ReplyTarget& target,
                                       const std::vector<uint8_t>& response) {
  send_goal_->reply(target, response);
}

std::size_t ActionServerBase::expire_goals() {
  std::vector<GoalId> expired;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const Time now = node_.now();
    for (const auto& [id, goal] : goals_) {
      if (is_terminal(goal.status) && now - goal.finished >= options_.result_timeout) {
        expired.push_back(id);
      }
    }
    for (const auto& id : expired) {
      goals_.erase(id);
      order_.erase(std::remove(order_.begin(), order_.end(), id), order_.end());
    }
  }
  for (const auto& id : expired) on_expired(id);
  if (!expired.empty()) publish_status();
  return expired.size();
}

void ActionServerBase::handle_cancel(const std::vector<uint8_t>& bytes,
                                     const detail::ReplyTarget& target) {
  CancelGoal::Request request;
  if (!detail::deserialize(bytes, request)) {
    VEER_WARN(node_.logger(), "action '" << name_ << "' dropped a malformed cancel request");
    return;
  }
  const GoalId requested = request.goal_info().goal_id().uuid();
  const Time before = stamp_of(request.goal_info().stamp());
  CancelGoal::Response response;
  std::vector<std::pair<GoalId, Time>> candidates;
  {
    // rcl_action_process_cancel_request: a zero id and zero stamp cancel every goal; a zero id
    // and a stamp, every goal accepted at or before it; an id, that goal (and with a stamp,
    // also those accepted at or before it).
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& id : order_) {
      const TrackedGoal& goal = goals_.at(id);
      const bool selected = (is_zero(requested) && before.is_zero()) || id == requested ||
                            (!before.is_zero() && goal.stamp <= before);
      if (selected && cancelable(goal.status)) candidates.emplace_back(id, goal.stamp);
    }
    if (candidates.empty() && !is_zero(requested)) {
      auto it = goals_.find(requested);
      response.return_code(static_cast<int8_t>(
          it == goals_.end() ? CancelReturnCode::UnknownGoalId : CancelReturnCode::GoalTerminated));
    }
  }
  if (response.return_code() != 0) {
    VEER_WARN(node_.logger(),
              "action '" << name_ << "': cancel of goal " << to_string(requested) << " refused: "
                         << to_string(static_cast<CancelReturnCode>(response.return_code())));
  }
  for (const auto& [id, stamp] : candidates) {
    if (on_cancel(id) != CancelResponse::Accept) continue;
    if (status(id) == GoalStatus::Canceling || !cancelable(status(id))) continue;
    transition(id, GoalStatus::Canceling);
    response.goals_canceling().push_back(goal_info(id, stamp));
  }
  // As rclcpp: when the user refused every goal asked for, the request was rejected.
  if (!candidates.empty() && response.goals_canceling().empty()) {
    response.return_code(static_cast<int8_t>(CancelReturnCode::Rejected));
  }
  cancel_goal_->reply(target, detail::serialize(response));
}

void ActionServerBase::handle_get_result(const std::vector<uint8_t>& bytes,
                                         const detail::ReplyTarget& target) {
  // T_GetResult_Request is {goal_id} for every action type: the same CDR as a UUID.
  unique_identifier_msgs::msg::UUID uuid;
  if (!detail::deserialize(bytes, uuid)) {
    VEER_WARN(node_.logger(), "action '" << name_ << "' dropped a malformed result request");
    return;
  }
  const GoalId id = uuid.uuid();
  std::vector<uint8_t> ready;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = goals_.find(id);
    if (it != goals_.end()) {
      if (!is_terminal(it->second.status)) {
        it->second.waiting.push_back(target);
        return;
      }
      ready = it->second.result_response;
    }
  }
  if (ready.empty()) {
    VEER_WARN(node_.logger(), "action '" << name_ << "': result of unknown goal " << to_string(id)
                                         << " asked for (never accepted, or expired)");
    ready = unknown_result_response();
  }
  get_result_->reply(target, ready);
}

void ActionServerBase::publish_status() {
  if (!status_pub_) return;
  action_msgs::msg::GoalStatusArray array;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& id : order_) {
      const TrackedGoal& goal = goals_.at(id);
      action_msgs::msg::GoalStatus status;
      status.goal_info(goal_info(id, goal.stamp));
      status.status(static_cast<int8_t>(goal.status));
      array.status_list().push_back(status);
    }
  }
  status_pub_->publish(array);
}

}  // namespace veer
