#include "veer_runtime/lifecycle.hpp"

#include "veer_runtime/parameters.hpp"

namespace veer {

namespace {

using S = LifecycleState;

// A user transition of the default state machine: from a primary state, through a transition
// state, with the callback that decides where it ends.
struct UserTransition {
  uint8_t id;
  const char* label;
  S from;
  S via;
  S on_success;
  S on_failure;
  uint8_t success_id;  // the TRANSITION_ON_*_SUCCESS id; +1 failure, +2 error
};

const std::vector<UserTransition>& user_transitions() {
  static const std::vector<UserTransition> table = {
      {1, "configure", S::Unconfigured, S::Configuring, S::Inactive, S::Unconfigured, 10},
      {2, "cleanup", S::Inactive, S::CleaningUp, S::Unconfigured, S::Inactive, 20},
      {3, "activate", S::Inactive, S::Activating, S::Active, S::Inactive, 30},
      {4, "deactivate", S::Active, S::Deactivating, S::Inactive, S::Active, 40},
      {5, "shutdown", S::Unconfigured, S::ShuttingDown, S::Finalized, S::Finalized, 50},
      {6, "shutdown", S::Inactive, S::ShuttingDown, S::Finalized, S::Finalized, 50},
      {7, "shutdown", S::Active, S::ShuttingDown, S::Finalized, S::Finalized, 50},
  };
  return table;
}

const UserTransition* find_transition(uint8_t id) {
  for (const auto& t : user_transitions()) {
    if (t.id == id) return &t;
  }
  return nullptr;
}

lifecycle_msgs::msg::State state_msg(S s) {
  lifecycle_msgs::msg::State m;
  m.id(static_cast<uint8_t>(s));
  m.label(to_string(s));
  return m;
}

lifecycle_msgs::msg::TransitionDescription describe(const UserTransition& t) {
  lifecycle_msgs::msg::TransitionDescription d;
  d.transition().id(t.id);
  d.transition().label(t.label);
  d.start_state(state_msg(t.from));
  d.goal_state(state_msg(t.via));
  return d;
}

CallbackReturn run(const std::function<CallbackReturn()>& callback) {
  return callback ? callback() : CallbackReturn::Success;
}

const char* result_label(CallbackReturn r) {
  switch (r) {
    case CallbackReturn::Success:
      return "transition_success";
    case CallbackReturn::Failure:
      return "transition_failure";
    case CallbackReturn::Error:
      return "transition_error";
  }
  return "transition_error";
}

}  // namespace

const char* to_string(LifecycleState state) {
  switch (state) {
    case S::Unknown:
      return "unknown";
    case S::Unconfigured:
      return "unconfigured";
    case S::Inactive:
      return "inactive";
    case S::Active:
      return "active";
    case S::Finalized:
      return "finalized";
    case S::Configuring:
      return "configuring";
    case S::CleaningUp:
      return "cleaningup";
    case S::ShuttingDown:
      return "shuttingdown";
    case S::Activating:
      return "activating";
    case S::Deactivating:
      return "deactivating";
    case S::ErrorProcessing:
      return "errorprocessing";
  }
  return "unknown";
}

Lifecycle::Lifecycle(Node& node, LifecycleCallbacks callbacks)
    : node_(node), callbacks_(std::move(callbacks)) {
  namespace srv = lifecycle_msgs::srv;
  events_ = node_.create_publisher<lifecycle_msgs::msg::TransitionEvent>("~/transition_event",
                                                                         qos::default_profile());
  get_state_ = node_.create_service<srv::GetState>(
      "~/get_state", [this](const srv::GetState_Request&, srv::GetState_Response& r) {
        r.current_state(state_msg(state_));
      });
  change_state_ = node_.create_service<srv::ChangeState>(
      "~/change_state", [this](const srv::ChangeState_Request& q, srv::ChangeState_Response& r) {
        uint8_t id = q.transition().id();
        // As rclcpp: a request by label alone names the current state's transition of it.
        if (id == 0 && !q.transition().label().empty()) {
          for (const auto& t : user_transitions()) {
            if (t.from == state_ && q.transition().label() == t.label) id = t.id;
          }
        }
        r.success(trigger(id));
      });
  get_states_ = node_.create_service<srv::GetAvailableStates>(
      "~/get_available_states",
      [](const srv::GetAvailableStates_Request&, srv::GetAvailableStates_Response& r) {
        for (S s :
             {S::Unknown, S::Unconfigured, S::Inactive, S::Active, S::Finalized, S::Configuring,
              S::CleaningUp, S::ShuttingDown, S::Activating, S::Deactivating, S::ErrorProcessing}) {
          r.available_states().push_back(state_msg(s));
        }
      });
  get_transitions_ = node_.create_service<srv::GetAvailableTransitions>(
      "~/get_available_transitions", [this](const srv::GetAvailableTransitions_Request&,
                                            srv::GetAvailableTransitions_Response& r) {
        for (const auto& t : user_transitions()) {
          if (t.from == state_) r.available_transitions().push_back(describe(t));
        }
      });
  get_graph_ = node_.create_service<srv::GetAvailableTransitions>(
      "~/get_transition_graph",
      [](const srv::GetAvailableTransitions_Request&, srv::GetAvailableTransitions_Response& r) {
        for (const auto& t : user_transitions()) r.available_transitions().push_back(describe(t));
      });
}

void Lifecycle::publish_event(uint8_t transition, const std::string& label, LifecycleState from,
                              LifecycleState to) {
  lifecycle_msgs::msg::TransitionEvent e;
  e.timestamp(static_cast<uint64_t>(node_.now().ns));
  e.transition().id(transition);
  e.transition().label(label);
  e.start_state(state_msg(from));
  e.goal_state(state_msg(to));
  events_->publish(e);
}

void Lifecycle::set(LifecycleState to, uint8_t transition, const std::string& label) {
  const LifecycleState from = state_;
  state_ = to;
  publish_event(transition, label, from, to);
}

bool Lifecycle::trigger(uint8_t id) {
  const UserTransition* t = find_transition(id);
  if (t == nullptr || t->from != state_) {
    VEER_WARN(node_.logger(), "lifecycle: transition "
                                  << static_cast<int>(id) << " (" << (t ? t->label : "unknown")
                                  << ") is not available in state '" << to_string(state_) << "'");
    return false;
  }
  set(t->via, t->id, t->label);
  const std::function<CallbackReturn()>* callback = nullptr;
  switch (t->via) {
    case S::Configuring:
      callback = &callbacks_.on_configure;
      break;
    case S::CleaningUp:
      callback = &callbacks_.on_cleanup;
      break;
    case S::Activating:
      callback = &callbacks_.on_activate;
      break;
    case S::Deactivating:
      callback = &callbacks_.on_deactivate;
      break;
    default:
      callback = &callbacks_.on_shutdown;
      break;
  }
  CallbackReturn result = CallbackReturn::Error;
  try {
    result = run(*callback);
  } catch (const std::exception& e) {
    VEER_ERROR(node_.logger(), "lifecycle: " << t->label << " threw: " << e.what());
  }
  if (result == CallbackReturn::Success) {
    set(t->on_success, t->success_id, result_label(result));
  } else if (result == CallbackReturn::Failure) {
    VEER_WARN(node_.logger(), "lifecycle: " << t->label << " failed; the node stays '"
                                            << to_string(t->on_failure) << "'");
    set(t->on_failure, t->success_id + 1, result_label(result));
  } else {
    set(S::ErrorProcessing, t->success_id + 2, result_label(result));
    CallbackReturn handled = CallbackReturn::Error;
    try {
      handled = run(callbacks_.on_error);
    } catch (const std::exception& e) {
      VEER_ERROR(node_.logger(), "lifecycle: on_error threw: " << e.what());
    }
    set(handled == CallbackReturn::Success ? S::Unconfigured : S::Finalized,
        handled == CallbackReturn::Success ? 60 : (handled == CallbackReturn::Failure ? 61 : 62),
        result_label(handled));
  }
  VEER_INFO(node_.logger(), "lifecycle: " << t->label << " -> " << to_string(state_));
  return result == CallbackReturn::Success;
}

bool Lifecycle::shutdown() {
  switch (state_) {
    case S::Unconfigured:
      return trigger(5);
    case S::Inactive:
      return trigger(6);
    case S::Active:
      return trigger(7);
    default:
      return trigger(0);
  }
}

void Lifecycle::start_if_autostart() {
  const bool autostart = node_.parameters().declare<bool>(
      "autostart", true,
      "Configure and activate the node at start (false: a lifecycle manager brings it up).");
  if (autostart) {
    configure();
    activate();
  }
}

}  // namespace veer
