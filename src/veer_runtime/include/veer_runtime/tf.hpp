// tf over DDS: broadcasters for /tf and /tf_static (tf2_msgs/TFMessage, the QoS of tf2_ros) and
// a listener that fills a TransformBuffer from both.
#pragma once

#include <geometry_msgs/msg/transform_stamped.hpp>
#include <memory>
#include <mutex>
#include <tf2_msgs/msg/tf_message.hpp>
#include <vector>

#include "veer_runtime/node.hpp"
#include "veer_runtime/tf_buffer.hpp"

namespace veer {

geometry_msgs::msg::TransformStamped to_msg(const StampedTransform& t);
StampedTransform from_msg(const geometry_msgs::msg::TransformStamped& msg);

class TransformBroadcaster {
 public:
  explicit TransformBroadcaster(Node& node);
  /// On another topic than /tf (expanded and remapped by the node): a fleet's simulator
  /// gives each robot its own, "robot1/tf", as Nav2's namespaced robots have.
  TransformBroadcaster(Node& node, const std::string& topic);
  void send(const StampedTransform& transform);
  void send(const std::vector<StampedTransform>& transforms);

 private:
  std::shared_ptr<Publisher<tf2_msgs::msg::TFMessage>> publisher_;
};

/// Publishes the full set of static transforms it was given, latched, as tf2_ros does.
class StaticTransformBroadcaster {
 public:
  explicit StaticTransformBroadcaster(Node& node);
  StaticTransformBroadcaster(Node& node, const std::string& topic);
  void send(const StampedTransform& transform);

 private:
  std::shared_ptr<Publisher<tf2_msgs::msg::TFMessage>> publisher_;
  tf2_msgs::msg::TFMessage all_;
};

class TransformListener {
 public:
  TransformListener(Node& node, TransformBuffer& buffer);
  /// Listens on other topics than /tf and /tf_static (a robot's "robot1/tf", ...).
  TransformListener(Node& node, TransformBuffer& buffer, const std::string& tf_topic,
                    const std::string& tf_static_topic);

 private:
  void add(const tf2_msgs::msg::TFMessage& msg, bool is_static, const MessageInfo& info);

  Node& node_;
  TransformBuffer& buffer_;
  std::shared_ptr<Subscription<tf2_msgs::msg::TFMessage>> tf_;
  std::shared_ptr<Subscription<tf2_msgs::msg::TFMessage>> tf_static_;
};

}  // namespace veer
