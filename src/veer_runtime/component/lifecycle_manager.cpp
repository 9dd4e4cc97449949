// veer_lifecycle::LifecycleManager: Nav2's lifecycle manager (nav2_lifecycle_manager) as a
// component, over veer_runtime/lifecycle_manager.hpp: it brings the managed nodes of
// `node_names` up in that order and down in reverse, on `autostart` at start and on
// ~/manage_nodes, and answers ~/is_active. It is not a managed node itself, as Nav2's is not.
//
// Services:   ~/manage_nodes (nav2_msgs/srv/ManageLifecycleNodes), ~/is_active
//             (std_srvs/srv/Trigger)
// Parameters: node_names (string array, []: the managed nodes, in bring-up order),
//             autostart (bool, true: STARTUP at start), service_timeout (double, 10 s,
//             [0.1, 3600]: the wait for a node's services and for each answer)
#include "veer_runtime/component.hpp"
#include "veer_runtime/lifecycle_manager.hpp"

namespace veer_lifecycle {

class LifecycleManager : public veer::Component {
 public:
  explicit LifecycleManager(const veer::ComponentOptions& options) : veer::Component(options) {
    auto& p = node().parameters();
    veer::LifecycleManagerOptions o;
    o.node_names = p.declare<std::vector<std::string>>(
        "node_names", {}, "The managed nodes, in the order they are brought up.");
    const bool autostart = p.declare<bool>("autostart", true, "Bring the nodes up at start.");
    const double timeout = p.declare<double>(
        "service_timeout", 10.0, "Seconds to wait for a node's services and for each answer.",
        veer::FloatingPointRange{0.1, 3600.0});
    o.service_timeout = std::chrono::milliseconds(static_cast<int64_t>(timeout * 1000.0));
    manager_ = std::make_unique<veer::LifecycleManager>(node(), std::move(o));
    if (autostart) {
      manager_->request(nav2_msgs::srv::ManageLifecycleNodes_Request_Constants::STARTUP);
    }
  }

 private:
  std::unique_ptr<veer::LifecycleManager> manager_;
};

}  // namespace veer_lifecycle

VEER_REGISTER_COMPONENT(veer_lifecycle::LifecycleManager)
