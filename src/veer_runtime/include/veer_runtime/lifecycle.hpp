// A managed (lifecycle) node as rcl_lifecycle's default state machine has it, on the wire as
// rclcpp's LifecycleNode: the services ~/get_state, ~/change_state, ~/get_available_states,
// ~/get_available_transitions and ~/get_transition_graph (lifecycle_msgs) and the topic
// ~/transition_event (lifecycle_msgs/msg/TransitionEvent, one per step of a transition).
//
//   unconfigured --configure--> configuring --ok--> inactive   (failure: back, error:
//   errorprocessing) inactive --cleanup--> cleaningup --ok--> unconfigured inactive --activate-->
//   activating --ok--> active active --deactivate--> deactivating --ok--> inactive unconfigured |
//   inactive | active --shutdown--> shuttingdown --> finalized errorprocessing --ok--> unconfigured
//   (failure or error: finalized)
//
// The component gives one callback per transition; each returns Success, Failure (the state
// stays) or Error (errorprocessing). Transitions run on the executor; a transition asked for
// that the current state does not have is refused with a log line naming both.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lifecycle_msgs/msg/transition_event.hpp"
#include "lifecycle_msgs/srv/change_state.hpp"
#include "lifecycle_msgs/srv/get_available_states.hpp"
#include "lifecycle_msgs/srv/get_available_transitions.hpp"
#include "lifecycle_msgs/srv/get_state.hpp"
#include "veer_runtime/node.hpp"

namespace veer {

/// lifecycle_msgs/msg/State's ids.
enum class LifecycleState : uint8_t {
  Unknown = 0,
  Unconfigured = 1,
  Inactive = 2,
  Active = 3,
  Finalized = 4,
  Configuring = 10,
  CleaningUp = 11,
  ShuttingDown = 12,
  Activating = 13,
  Deactivating = 14,
  ErrorProcessing = 15,
};
/// "unconfigured", "inactive", ... as rcl_lifecycle labels them.
const char* to_string(LifecycleState state);

/// What a transition callback answers.
enum class CallbackReturn { Success, Failure, Error };

struct LifecycleCallbacks {
  std::function<CallbackReturn()> on_configure;
  std::function<CallbackReturn()> on_cleanup;
  std::function<CallbackReturn()> on_activate;
  std::function<CallbackReturn()> on_deactivate;
  std::function<CallbackReturn()> on_shutdown;
  std::function<CallbackReturn()> on_error;
};

class Lifecycle {
 public:
  /// Offers the services and the topic of `node`, which starts unconfigured. A callback left
  /// empty succeeds.
  Lifecycle(Node& node, LifecycleCallbacks callbacks);
  Lifecycle(const Lifecycle&) = delete;
  Lifecycle& operator=(const Lifecycle&) = delete;

  LifecycleState state() const { return state_; }
  bool is_active() const { return state_ == LifecycleState::Active; }

  /// Runs transition `id` (lifecycle_msgs/msg/Transition's TRANSITION_*) from the current
  /// state; false (with a log line) when the state has no such transition or the callback did
  /// not succeed.
  bool trigger(uint8_t id);
  bool configure() { return trigger(1); }
  bool activate() { return trigger(3); }
  bool deactivate() { return trigger(4); }
  bool cleanup() { return trigger(2); }
  /// The shutdown transition of the current primary state.
  bool shutdown();

  /// Declares the node's parameter `autostart` (bool, true by default) and, when it is true,
  /// configures and activates the node now; false leaves it unconfigured for a lifecycle
  /// manager (veer_runtime/lifecycle_manager.hpp) or `ros2 lifecycle set` to bring up.
  void start_if_autostart();

 private:
  void publish_event(uint8_t transition, const std::string& label, LifecycleState from,
                     LifecycleState to);
  void set(LifecycleState to, uint8_t transition, const std::string& label);

  Node& node_;
  LifecycleCallbacks callbacks_;
  LifecycleState state_{LifecycleState::Unconfigured};
  std::shared_ptr<Publisher<lifecycle_msgs::msg::TransitionEvent>> events_;
  std::shared_ptr<Service<lifecycle_msgs::srv::GetState>> get_state_;
  std::shared_ptr<Service<lifecycle_msgs::srv::ChangeState>> change_state_;
  std::shared_ptr<Service<lifecycle_msgs::srv::GetAvailableStates>> get_states_;
  std::shared_ptr<Service<lifecycle_msgs::srv::GetAvailableTransitions>> get_transitions_;
  std::shared_ptr<Service<lifecycle_msgs::srv::GetAvailableTransitions>> get_graph_;
};

}  // namespace veer
