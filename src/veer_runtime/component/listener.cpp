// veer_demo::Listener: logs every std_msgs/String it hears on /chatter.
//
// Topics:     subscribes /chatter (std_msgs/msg/String, default QoS)
// Parameters: (only use_sim_time, as every node)
#include <std_msgs/msg/string.hpp>

#include "veer_runtime/component.hpp"

namespace veer_demo {

class Listener : public veer::Component {
 public:
  explicit Listener(const veer::ComponentOptions& options) : veer::Component(options) {
    subscription_ = node().create_subscription<std_msgs::msg::String>(
        "chatter", veer::qos::default_profile(), [this](const std_msgs::msg::String& msg) {
          VEER_INFO(node().logger(), "I heard: [" << msg.data() << "]");
        });
  }

 private:
  std::shared_ptr<veer::Subscription<std_msgs::msg::String>> subscription_;
};

}  // namespace veer_demo

VEER_REGISTER_COMPONENT(veer_demo::Listener)
