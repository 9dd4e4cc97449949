// veer_demo::Talker: publishes "Hello World: N" on /chatter (std_msgs/String) at `rate_hz`.
//
// Topics:     publishes /chatter (std_msgs/msg/String, default QoS)
// Parameters: rate_hz (double, 10.0, (0, 1000]), message (string, "Hello World")
#include <std_msgs/msg/string.hpp>

#include "veer_runtime/component.hpp"

namespace veer_demo {

class Talker : public veer::Component {
 public:
  explicit Talker(const veer::ComponentOptions& options) : veer::Component(options) {
    auto& p = node().parameters();
    const double rate_hz = p.declare<double>("rate_hz", 10.0, "Messages per second.",
                                             veer::FloatingPointRange{1e-3, 1000.0});
    message_ = p.declare<std::string>("message", "Hello World", "Text before the counter.");
    publisher_ =
        node().create_publisher<std_msgs::msg::String>("chatter", veer::qos::default_profile());
    timer_ = node().create_timer(veer::Duration::from_seconds(1.0 / rate_hz), [this] { tick(); });
  }

 private:
  void tick() {
    std_msgs::msg::String msg;
    msg.data(message_ + ": " + std::to_string(++count_));
    VEER_INFO(node().logger(), "Publishing: '" << msg.data() << "'");
    publisher_->publish(msg);
  }

  std::string message_;
  uint64_t count_{0};
  std::shared_ptr<veer::Publisher<std_msgs::msg::String>> publisher_;
  std::shared_ptr<veer::Timer> timer_;
};

}  // namespace veer_demo

VEER_REGISTER_COMPONENT(veer_demo::Talker)
