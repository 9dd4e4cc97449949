// Action servers, on the wire as rcl_action has them (see action_types.hpp for the names).
//
// The server answers goal requests through a goal callback (accept or reject), hands each
// accepted goal to an accepted callback as a ServerGoalHandle, answers cancel requests as
// rcl_action_process_cancel_request does (then asks a cancel callback per goal), holds
// get_result requests until the goal ends, publishes the status of every goal it tracks on
// each change, and forgets a finished goal `result_timeout` after it finished (a later
// get_result gets STATUS_UNKNOWN). Goals move as rcl_action's state machine allows:
//   ACCEPTED -> EXECUTING | CANCELING;  EXECUTING -> CANCELING | SUCCEEDED | ABORTED;
//   CANCELING -> SUCCEEDED | ABORTED | CANCELED.
// Every callback runs on the node's executor. Within one process a client reaches the server
// through the executor, so actions work in lockstep runs with DDS off.
#pragma once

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

struct ActionServerOptions {
  /// How long a finished goal's result is kept (rcl_action's result_timeout).
  Duration result_timeout{kDefaultResultTimeout};
};

class ActionServerBase : public std::enable_shared_from_this<ActionServerBase> {
 public:
  /// `action` is resolved for `node`; `action_type` is "pkg/action/T".
  ActionServerBase(Node& node, const std::string& action, const std::string& action_type,
                   const ServiceTypes& send_goal, const ServiceTypes& get_result,
                   const ActionServerOptions& options);
  virtual ~ActionServerBase();
  ActionServerBase(const ActionServerBase&) = delete;
  ActionServerBase& operator=(const ActionServerBase&) = delete;

  /// The fully qualified action name.
  const std::string& name() const { return name_; }
  const std::string& type() const { return type_; }
  /// The goals tracked: active ones and finished ones whose result has not expired.
  std::size_t goal_count() const;
  /// A tracked goal's status; Unknown for a goal the server does not know (or forgot).
  GoalStatus status(const GoalId& id) const;
  /// Forgets the finished goals whose result_timeout has passed; returns how many.
  std::size_t expire_goals();

 protected:
  /// Creates the channels, the status publisher and the expiry timer.
  void start_base();
  /// Starts tracking an accepted goal and publishes the status.
  void add_goal(const GoalId& id, Time stamp);
  /// Moves goal `id` to the non-terminal status `to`; throws veer::Error naming the goal, its
  /// status and `to` when rcl_action's state machine does not allow it.
  void transition(const GoalId& id, GoalStatus to);
  /// Ends goal `id` in terminal status `to`; `result_response` is its serialized
  /// T_GetResult_Response, sent to every waiting and later get_result request.
  void finish(const GoalId& id, GoalStatus to, const std::vector<uint8_t>& result_response);
  void reply_send_goal(const detail::ReplyTarget& target, const std::vector<uint8_t>& response);

  /// A send_goal request (CDR bytes).
  virtual void on_send_goal(const std::vector<uint8_t>& request,
                            const detail::ReplyTarget& target) = 0;
  /// Asks the user whether goal `id` (cancelable) may be canceled.
  virtual CancelResponse on_cancel(const GoalId& id) = 0;
  /// A serialized T_GetResult_Response with STATUS_UNKNOWN and a default result.
  virtual std::vector<uint8_t> unknown_result_response() const = 0;
  /// Goal `id` was forgotten.
  virtual void on_expired(const GoalId& id) = 0;

  Node& node_;

 private:
  struct TrackedGoal {
    Time stamp;
    GoalStatus status{GoalStatus::Accepted};
    Time finished;
    std::vector<uint8_t> result_response;
    std::vector<detail::ReplyTarget> waiting;
  };
  void handle_cancel(const std::vector<uint8_t>& request, const detail::ReplyTarget& target);
  void handle_get_result(const std::vector<uint8_t>& request, const detail::ReplyTarget& target);
  void publish_status();

  std::string name_;
  std::string type_;
  ServiceTypes send_goal_types_;
  ServiceTypes get_result_types_;
  ActionServerOptions options_;
  std::shared_ptr<detail::ChannelServer> send_goal_;
  std::shared_ptr<detail::ChannelServer> cancel_goal_;
  std::shared_ptr<detail::ChannelServer> get_result_;
  std::shared_ptr<Publisher<action_msgs::msg::GoalStatusArray>> status_pub_;
  std::shared_ptr<Timer> expiry_timer_;
  mutable std::mutex mutex_;
  std::map<GoalId, TrackedGoal> goals_;
  std::vector<GoalId> order_;  // acceptance order, for the status array
};

template <class A>
class ActionServer;

/// One accepted goal, as the server's user sees it. Its methods do nothing once the server is
/// gone.
template <class A>
class ServerGoalHandle {
 public:
  using Goal = typename A::Goal;
  using Result = typename A::Result;
  using Feedback = typename A::Feedback;

  ServerGoalHandle(std::weak_ptr<ActionServer<A>> server, const GoalId& id,
                   std::shared_ptr<const Goal> goal, Time stamp)
      : server_(std::move(server)), id_(id), goal_(std::move(goal)), stamp_(stamp) {}

  const GoalId& goal_id() const { return id_; }
  const Goal& goal() const { return *goal_; }
  /// When the server accepted the goal.
  Time stamp() const { return stamp_; }
  GoalStatus status() const {
    auto s = server_.lock();
    return s ? s->status(id_) : GoalStatus::Unknown;
  }
  bool is_active() const {
    const GoalStatus st = status();
    return st == GoalStatus::Accepted || st == GoalStatus::Executing || st == GoalStatus::Canceling;
  }
  bool is_canceling() const { return status() == GoalStatus::Canceling; }

  /// ACCEPTED -> EXECUTING.
  void execute() {
    with_server([&](ActionServer<A>& s) { s.move(id_, GoalStatus::Executing); });
  }
  /// Publishes `feedback` for this goal on the feedback topic.
  void publish_feedback(const Feedback& feedback) {
    with_server([&](ActionServer<A>& s) { s.publish_feedback(id_, feedback); });
  }
  void succeed(const Result& result) { end(GoalStatus::Succeeded, result); }
  void abort(const Result& result) { end(GoalStatus::Aborted, result); }
  /// CANCELING -> CANCELED.
  void canceled(const Result& result) { end(GoalStatus::Canceled, result); }

 private:
  template <class F>
  void with_server(F&& f) {
    if (auto s = server_.lock()) f(*s);
  }
  void end(GoalStatus to, const Result& result) {
    with_server([&](ActionServer<A>& s) { s.end(id_, to, result); });
  }

  std::weak_ptr<ActionServer<A>> server_;
  GoalId id_;
  std::shared_ptr<const Goal> goal_;
  Time stamp_;
};

template <class A>
class ActionServer : public ActionServerBase {
 public:
  using Goal = typename A::Goal;
  using Result = typename A::Result;
  using Feedback = typename A::Feedback;
  using FeedbackMessage = typename A::FeedbackMessage;
  using SendGoalRequest = typename A::SendGoalService::Request;
  using SendGoalResponse = typename A::SendGoalService::Response;
  using GetResultResponse = typename A::GetResultService::Response;
  using GoalHandle = ServerGoalHandle<A>;
  using SharedPtr = std::shared_ptr<ActionServer<A>>;

  /// Accept or reject a new goal.
  using GoalCallback = std::function<GoalResponse(const GoalId&, const Goal&)>;
  /// Accept or reject canceling a goal.
  using CancelCallback = std::function<CancelResponse(const std::shared_ptr<GoalHandle>&)>;
  /// An accepted goal: the user executes it (now or later) and ends it.
  using AcceptedCallback = std::function<void(const std::shared_ptr<GoalHandle>&)>;

  ActionServer(Node& node, const std::string& action, GoalCallback on_goal,
               CancelCallback on_cancel, AcceptedCallback on_accepted,
               const ActionServerOptions& options = {})
      : ActionServerBase(node, action, ActionTraits<A>::ros_name,
                         service_types<typename A::SendGoalService>(),
                         service_types<typename A::GetResultService>(), options),
        on_goal_(std::move(on_goal)),
        on_cancel_(std::move(on_cancel)),
        on_accepted_(std::move(on_accepted)) {}

  /// Creates the endpoints; create_action_server() calls it.
  void start() {
    feedback_pub_ = node_.create_publisher<FeedbackMessage>(action_names::feedback(name()),
                                                            qos::action_feedback());
    start_base();
  }

  /// The handle of a tracked goal, or nullptr.
  std::shared_ptr<GoalHandle> goal_handle(const GoalId& id) const {
    std::lock_guard<std::mutex> lock(handles_mutex_);
    auto it = handles_.find(id);
    return it == handles_.end() ? nullptr : it->second;
  }

 protected:
  void on_send_goal(const std::vector<uint8_t>& bytes, const detail::ReplyTarget& target) override {
    SendGoalRequest request;
    if (!detail::deserialize(bytes, request)) {
      VEER_WARN(node_.logger(), "action '" << name() << "' dropped a malformed goal request");
      return;
    }
    const GoalId id = request.goal_id().uuid();
    SendGoalResponse response;
    GoalResponse answer = GoalResponse::Reject;
    if (status(id) != GoalStatus::Unknown) {
      VEER_WARN(node_.logger(), "action '" << name() << "' rejected goal " << to_string(id)
                                           << ": a goal with this id exists");
    } else {
      answer = on_goal_(id, request.goal());
    }
    std::shared_ptr<GoalHandle> handle;
    if (answer == GoalResponse::Accept) {
      const Time stamp = node_.now();
      response.accepted(true);
      response.stamp().sec(stamp.sec());
      response.stamp().nanosec(stamp.nanosec());
      add_goal(id, stamp);
      auto self = std::static_pointer_cast<ActionServer<A>>(shared_from_this());
      handle = std::make_shared<GoalHandle>(self, id, std::make_shared<const Goal>(request.goal()),
                                            stamp);
      std::lock_guard<std::mutex> lock(handles_mutex_);
      handles_[id] = handle;
    }
    reply_send_goal(target, detail::serialize(response));
    if (handle) on_accepted_(handle);
  }

  CancelResponse on_cancel(const GoalId& id) override {
    auto handle = goal_handle(id);
    if (!handle || !on_cancel_) return CancelResponse::Reject;
    return on_cancel_(handle);
  }

  std::vector<uint8_t> unknown_result_response() const override {
    GetResultResponse response;
    response.status(static_cast<int8_t>(GoalStatus::Unknown));
    return detail::serialize(response);
  }

  void on_expired(const GoalId& id) override {
    std::lock_guard<std::mutex> lock(handles_mutex_);
    handles_.erase(id);
  }

 private:
  friend class ServerGoalHandle<A>;

  void move(const GoalId& id, GoalStatus to) { transition(id, to); }
  void publish_feedback(const GoalId& id, const Feedback& feedback) {
    FeedbackMessage message;
    message.goal_id().uuid(id);
    message.feedback(feedback);
    feedback_pub_->publish(message);
  }
  void end(const GoalId& id, GoalStatus to, const Result& result) {
    GetResultResponse response;
    response.status(static_cast<int8_t>(to));
    response.result(result);
    finish(id, to, detail::serialize(response));
  }

  GoalCallback on_goal_;
  CancelCallback on_cancel_;
  AcceptedCallback on_accepted_;
  std::shared_ptr<Publisher<FeedbackMessage>> feedback_pub_;
  mutable std::mutex handles_mutex_;
  std::map<GoalId, std::shared_ptr<GoalHandle>> handles_;
};

/// An action server of type A at `action` (resolved for `node`), ready to take goals.
/// `on_cancel` may be empty: every cancel request is then rejected (as rclpy's default).
template <class A>
std::shared_ptr<ActionServer<A>> create_action_server(
    Node& node, const std::string& action, typename ActionServer<A>::GoalCallback on_goal,
    typename ActionServer<A>::CancelCallback on_cancel,
    typename ActionServer<A>::AcceptedCallback on_accepted,
    const ActionServerOptions& options = {}) {
  auto server = std::make_shared<ActionServer<A>>(
      node, action, std::move(on_goal), std::move(on_cancel), std::move(on_accepted), options);
  server->start();
  return server;
}

}  // namespace veer
