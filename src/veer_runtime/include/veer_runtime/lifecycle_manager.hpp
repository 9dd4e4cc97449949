// A lifecycle manager as Nav2's nav2_lifecycle_manager is on the wire: it brings a list of
// managed nodes (veer_runtime/lifecycle.hpp, or any rclcpp LifecycleNode) up in their order
// and down in reverse, through each node's ~/change_state and ~/get_state services, and offers
//
//   ~/manage_nodes  nav2_msgs/srv/ManageLifecycleNodes
//       STARTUP    configure every node, then activate every node (in order)
//       PAUSE      deactivate (reverse)
//       RESUME     activate (in order)
//       RESET      deactivate, then clean up (reverse)
//       SHUTDOWN   deactivate, clean up, then shut down (reverse)
//       CONFIGURE  configure (in order);  CLEANUP  clean up (reverse)
//     success: every transition asked for ended in the state it leads to.
//   ~/is_active     std_srvs/srv/Trigger: success while the nodes are up (after a STARTUP or
//                   RESUME that succeeded, until a PAUSE, RESET, SHUTDOWN or a failure).
//
// A node already where a transition would take it counts as done: configure of an inactive or
// active node, activate of an active one, deactivate of an inactive or unconfigured one,
// cleanup of an unconfigured one, shutdown of a finalized one (so a node that autostarted is
// fine to manage). The first transition that fails stops the command, with a log line
// naming the node, the transition and the state it is in. Commands run one at a time on a
// thread of the manager's own, with blocking service calls, so that the nodes it manages may
// run on the same executor as the manager; manage_nodes answers once its command is done.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "lifecycle_msgs/srv/change_state.hpp"
#include "lifecycle_msgs/srv/get_state.hpp"
#include "nav2_msgs/srv/manage_lifecycle_nodes.hpp"
#include "std_srvs/srv/trigger.hpp"
#include "veer_runtime/node.hpp"

namespace veer {

struct LifecycleManagerOptions {
  /// The managed nodes, by name (relative names resolve in the manager's namespace).
  std::vector<std::string> node_names;
  /// How long to wait for a node's services to be there, and for each call's answer.
  std::chrono::milliseconds service_timeout{std::chrono::seconds(10)};
};

class LifecycleManager {
 public:
  /// Offers ~/manage_nodes and ~/is_active on `node`. Nothing is started yet.
  LifecycleManager(Node& node, LifecycleManagerOptions options);
  /// Waits for the command running to end (at most a service timeout per call), drops the
  /// ones queued.
  ~LifecycleManager();
  LifecycleManager(const LifecycleManager&) = delete;
  LifecycleManager& operator=(const LifecycleManager&) = delete;

  /// Queues a ManageLifecycleNodes command; `done(success)` runs on the manager's thread once
  /// it has run. An unknown command ends at once unsuccessfully, with a log line.
  void request(uint8_t command, std::function<void(bool)> done = {});
  /// Whether the managed nodes are up (what ~/is_active answers).
  bool is_active() const;

 private:
  struct NodeClients {
    std::string name;
    std::shared_ptr<Client<lifecycle_msgs::srv::ChangeState>> change_state;
    std::shared_ptr<Client<lifecycle_msgs::srv::GetState>> get_state;
  };
  struct Step {
    uint8_t transition;  // lifecycle_msgs/msg/Transition's TRANSITION_*
    bool reverse;        // in reverse order of node_names
  };

  void work();
  bool run(uint8_t command);
  bool run_step(const Step& step);
  bool transition(NodeClients& n, uint8_t transition);

  Node& node_;
  LifecycleManagerOptions options_;
  std::vector<NodeClients> nodes_;
  std::shared_ptr<DeferredService<nav2_msgs::srv::ManageLifecycleNodes>> manage_nodes_;
  std::shared_ptr<Service<std_srvs::srv::Trigger>> is_active_service_;

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::pair<uint8_t, std::function<void(bool)>>> queue_;
  bool active_{false};
  bool stopping_{false};
  std::thread worker_;
};

}  // namespace veer
