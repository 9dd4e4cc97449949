// Action clients, on the wire as rcl_action has them (see action_types.hpp for the names).
//
// A client sends a goal with a fresh random id, reports the server's answer, the goal's
// feedback and (once accepted) asks for its result, as rclcpp_action's client does when given a
// result callback. It cancels one goal, every goal, or those accepted before a time, and keeps
// the last status the server published for each goal. Every callback runs on the node's
// executor. A server of the same process is reached through the executor, so actions work in
// lockstep runs with DDS off.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "action_msgs/msg/goal_status_array.hpp"
#include "action_msgs/srv/cancel_goal.hpp"
#include "veer_runtime/action_types.hpp"
#include "veer_runtime/detail/action_channel.hpp"
#include "veer_runtime/node.hpp"

namespace veer {

class ActionClientBase : public std::enable_shared_from_this<ActionClientBase> {
 public:
  using CancelCallback = std::function<void(const action_msgs::srv::CancelGoal_Response&)>;

  /// `action` is resolved for `node`; `action_type` is "pkg/action/T".
  ActionClientBase(Node& node, const std::string& action, const std::string& action_type,
                   const ServiceTypes& send_goal, const ServiceTypes& get_result);
  virtual ~ActionClientBase();
  ActionClientBase(const ActionClientBase&) = delete;
  ActionClientBase& operator=(const ActionClientBase&) = delete;

  const std::string& name() const { return name_; }
  const std::string& type() const { return type_; }
  /// True when the three services reach a server and its status and feedback publishers are
  /// matched (as rcl_action_server_is_available).
  bool action_server_is_ready() const;
  /// Waits (without spinning any executor) until action_server_is_ready(); false on timeout.
  bool wait_for_action_server(std::chrono::milliseconds timeout) const;

  /// Asks to cancel goal `id`; `done` gets the server's answer. Throws veer::Error naming the
  /// action when no server can be reached.
  void async_cancel_goal(const GoalId& id, CancelCallback done);
  /// Asks to cancel every goal of the server.
  void async_cancel_all_goals(CancelCallback done);
  /// Asks to cancel every goal accepted at or before `stamp`.
  void async_cancel_goals_before(Time stamp, CancelCallback done);
  /// The last status the server published for goal `id`; Unknown when none was seen.
  GoalStatus last_status(const GoalId& id) const;

 protected:
  void start_base();
  void send_goal_request(const std::vector<uint8_t>& request, detail::ReplyHandler on_reply);
  void send_result_request(const std::vector<uint8_t>& request, detail::ReplyHandler on_reply);
  /// The feedback topic's matched publishers.
  virtual std::size_t feedback_publishers() const = 0;

  Node& node_;

 private:
  void cancel(const GoalId& id, Time stamp, CancelCallback done);

  std::string name_;
  std::string type_;
  ServiceTypes send_goal_types_;
  ServiceTypes get_result_types_;
  std::shared_ptr<detail::ChannelClient> send_goal_;
  std::shared_ptr<detail::ChannelClient> cancel_goal_;
  std::shared_ptr<detail::ChannelClient> get_result_;
  std::shared_ptr<Subscription<action_msgs::msg::GoalStatusArray>> status_sub_;
  mutable std::mutex mutex_;
  std::map<GoalId, GoalStatus> statuses_;
};

template <class A>
class ActionClient : public ActionClientBase {
 public:
  using Goal = typename A::Goal;
  using Result = typename A::Result;
  using Feedback = typename A::Feedback;
  using FeedbackMessage = typename A::FeedbackMessage;
  using SharedPtr = std::shared_ptr<ActionClient<A>>;

  /// The server's answer to a goal request.
  struct GoalAnswer {
    GoalId goal_id{};
    bool accepted{false};
    Time stamp;
  };
  /// How an accepted goal ended.
  struct WrappedResult {
    GoalId goal_id{};
    GoalStatus status{GoalStatus::Unknown};
    Result result;
  };
  struct SendGoalOptions {
    std::function<void(const GoalAnswer&)> goal_response;
    std::function<void(const GoalId&, const Feedback&)> feedback;
    /// Set: the result is asked for once the goal is accepted.
    std::function<void(const WrappedResult&)> result;
  };

  ActionClient(Node& node, const std::string& action)
      : ActionClientBase(node, action, ActionTraits<A>::ros_name,
                         service_types<typename A::SendGoalService>(),
                         service_types<typename A::GetResultService>()) {}

  /// Creates the endpoints; create_action_client() calls it.
  void start() {
    std::weak_ptr<ActionClientBase> weak = weak_from_this();
    feedback_sub_ = node_.template create_subscription<FeedbackMessage>(
        action_names::feedback(name()), qos::action_feedback(),
        [weak](const FeedbackMessage& message) {
          if (auto self = std::static_pointer_cast<ActionClient<A>>(weak.lock())) {
            self->on_feedback(message);
          }
        });
    start_base();
  }

  /// Sends `goal` under a new random id and returns the id. Throws veer::Error naming the
  /// action when no server can be reached.
  GoalId async_send_goal(const Goal& goal, SendGoalOptions options) {
    typename A::SendGoalService::Request request;
    const GoalId id = random_goal_id();
    request.goal_id().uuid(id);
    request.goal(goal);
    {
      std::lock_guard<std::mutex> lock(goals_mutex_);
      goals_[id] = options;
    }
    std::weak_ptr<ActionClientBase> weak = weak_from_this();
    try {
      send_goal_request(detail::serialize(request), [weak, id](const std::vector<uint8_t>& bytes) {
        if (auto self = std::static_pointer_cast<ActionClient<A>>(weak.lock())) {
          self->on_goal_response(id, bytes);
        }
      });
    } catch (...) {
      std::lock_guard<std::mutex> lock(goals_mutex_);
      goals_.erase(id);
      throw;
    }
    return id;
  }

 protected:
  std::size_t feedback_publishers() const override {
    return feedback_sub_ ? feedback_sub_->publisher_count() : 0;
  }

 private:
  SendGoalOptions options_of(const GoalId& id) {
    std::lock_guard<std::mutex> lock(goals_mutex_);
    auto it = goals_.find(id);
    return it == goals_.end() ? SendGoalOptions{} : it->second;
  }
  void forget(const GoalId& id) {
    std::lock_guard<std::mutex> lock(goals_mutex_);
    goals_.erase(id);
  }

  void on_goal_response(const GoalId& id, const std::vector<uint8_t>& bytes) {
    typename A::SendGoalService::Response response;
    const SendGoalOptions options = options_of(id);
    GoalAnswer answer;
    answer.goal_id = id;
    if (!detail::deserialize(bytes, response)) {
      VEER_WARN(node_.logger(), "action '" << name() << "': malformed answer to goal "
                                           << to_string(id) << ", taken as rejected");
    } else {
      answer.accepted = response.accepted();
      answer.stamp = Time::from_msg(response.stamp().sec(), response.stamp().nanosec());
    }
    if (!answer.accepted || !options.result) {
      if (!answer.accepted) forget(id);
      if (options.goal_response) options.goal_response(answer);
      return;
    }
    if (options.goal_response) options.goal_response(answer);
    typename A::GetResultService::Request request;
    request.goal_id().uuid(id);
    std::weak_ptr<ActionClientBase> weak = weak_from_this();
    send_result_request(detail::serialize(request), [weak, id](const std::vector<uint8_t>& b) {
      if (auto self = std::static_pointer_cast<ActionClient<A>>(weak.lock())) {
        self->on_result(id, b);
      }
    });
  }

  void on_result(const GoalId& id, const std::vector<uint8_t>& bytes) {
    const SendGoalOptions options = options_of(id);
    forget(id);
    typename A::GetResultService::Response response;
    WrappedResult wrapped;
    wrapped.goal_id = id;
    if (!detail::deserialize(bytes, response)) {
      VEER_WARN(node_.logger(),
                "action '" << name() << "': malformed result of goal " << to_string(id));
    } else {
      wrapped.status = static_cast<GoalStatus>(response.status());
      wrapped.result = response.result();
    }
    if (options.result) options.result(wrapped);
  }

  void on_feedback(const FeedbackMessage& message) {
    const GoalId id = message.goal_id().uuid();
    const SendGoalOptions options = options_of(id);
    if (options.feedback) options.feedback(id, message.feedback());
  }

  std::shared_ptr<Subscription<FeedbackMessage>> feedback_sub_;
  std::mutex goals_mutex_;
  std::map<GoalId, SendGoalOptions> goals_;
};

/// An action client of type A for `action` (resolved for `node`).
template <class A>
std::shared_ptr<ActionClient<A>> create_action_client(Node& node, const std::string& action) {
  auto client = std::make_shared<ActionClient<A>>(node, action);
  client->start();
  return client;
}

}  // namespace veer
