// The velocity command publisher the controller and the navigator share: cmd_vel as
// geometry_msgs/Twist, or TwistStamped (in the robot's frame) by parameter, as Nav2 offers.
#pragma once

#include <memory>
#include <string>

#include <geometry_msgs/msg/twist.hpp>
#include <geometry_msgs/msg/twist_stamped.hpp>

#include "veer_runtime/node.hpp"
#include "veer_runtime/time.hpp"

namespace veer {

class CmdVelPublisher {
 public:
  CmdVelPublisher(Node& node, const std::string& topic, bool stamped, std::string frame)
      : node_(node), frame_(std::move(frame)) {
    if (stamped) {
      stamped_ = node.create_publisher<geometry_msgs::msg::TwistStamped>(topic, qos::default_profile());
    } else {
      plain_ = node.create_publisher<geometry_msgs::msg::Twist>(topic, qos::default_profile());
    }
  }

  /// Forward speed v (m/s) and turn rate w (rad/s).
  void publish(double v, double w) {
    if (stamped_) {
      geometry_msgs::msg::TwistStamped m;
      set_header(m.header(), node_.now(), frame_);
      m.twist().linear().x(v);
      m.twist().angular().z(w);
      stamped_->publish(m);
    } else {
      geometry_msgs::msg::Twist m;
      m.linear().x(v);
      m.angular().z(w);
      plain_->publish(m);
    }
  }

 private:
  Node& node_;
  std::string frame_;
  std::shared_ptr<Publisher<geometry_msgs::msg::Twist>> plain_;
  std::shared_ptr<Publisher<geometry_msgs::msg::TwistStamped>> stamped_;
};

}  // namespace veer
