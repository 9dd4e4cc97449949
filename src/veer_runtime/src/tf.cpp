#include "veer_runtime/tf.hpp"

#include "veer_runtime/detail/guid.hpp"

namespace veer {

geometry_msgs::msg::TransformStamped to_msg(const StampedTransform& t) {
  geometry_msgs::msg::TransformStamped m;
  m.header().stamp().sec(t.stamp.sec());
  m.header().stamp().nanosec(t.stamp.nanosec());
  m.header().frame_id(t.parent_frame);
  m.child_frame_id(t.child_frame);
  const Eigen::Vector3d p = t.transform.translation();
  const Eigen::Quaterniond q(t.transform.rotation());
  m.transform().translation().x(p.x());
  m.transform().translation().y(p.y());
  m.transform().translation().z(p.z());
  m.transform().rotation().x(q.x());
  m.transform().rotation().y(q.y());
  m.transform().rotation().z(q.z());
  m.transform().rotation().w(q.w());
  return m;
}

StampedTransform from_msg(const geometry_msgs::msg::TransformStamped& m) {
  StampedTransform t;
  t.stamp = Time::from_msg(m.header().stamp().sec(), m.header().stamp().nanosec());
  t.parent_frame = m.header().frame_id();
  t.child_frame = m.child_frame_id();
  const auto& r = m.transform().rotation();
  const auto& p = m.transform().translation();
  Eigen::Quaterniond q(r.w(), r.x(), r.y(), r.z());
  const double n = q.norm();
  if (n > 0 && std::isfinite(n)) q.coeffs() /= n;
  t.transform = Eigen::Isometry3d::Identity();
  t.transform.linear() = q.toRotationMatrix();
  t.transform.translation() = Eigen::Vector3d(p.x(), p.y(), p.z());
  if (!(n > 0 && std::isfinite(n))) {
    // Left for TransformBuffer::set_transform to reject with a clear reason.
    t.transform.linear().setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  return t;
}

TransformBroadcaster::TransformBroadcaster(Node& node) : TransformBroadcaster(node, "/tf") {}

TransformBroadcaster::TransformBroadcaster(Node& node, const std::string& topic)
    : publisher_(node.create_publisher<tf2_msgs::msg::TFMessage>(topic, qos::tf())) {}

void TransformBroadcaster::send(const StampedTransform& transform) { send(std::vector{transform}); }

void TransformBroadcaster::send(const std::vector<StampedTransform>& transforms) {
  tf2_msgs::msg::TFMessage msg;
  for (const auto& t : transforms) msg.transforms().push_back(to_msg(t));
  publisher_->publish(msg);
}

StaticTransformBroadcaster::StaticTransformBroadcaster(Node& node)
    : StaticTransformBroadcaster(node, "/tf_static") {}

StaticTransformBroadcaster::StaticTransformBroadcaster(Node& node, const std::string& topic)
    : publisher_(node.create_publisher<tf2_msgs::msg::TFMessage>(topic, qos::tf_static())) {}

void StaticTransformBroadcaster::send(const StampedTransform& transform) {
  auto m = to_msg(transform);
  bool replaced = false;
  for (auto& existing : all_.transforms()) {
    if (existing.child_frame_id() == m.child_frame_id()) {
      existing = m;
      replaced = true;
    }
  }
  if (!replaced) all_.transforms().push_back(m);
  publisher_->publish(all_);
}

TransformListener::TransformListener(Node& node, TransformBuffer& buffer)
    : TransformListener(node, buffer, "/tf", "/tf_static") {}

TransformListener::TransformListener(Node& node, TransformBuffer& buffer,
                                     const std::string& tf_topic,
                                     const std::string& tf_static_topic)
    : node_(node), buffer_(buffer) {
  tf_ = node.create_subscription<tf2_msgs::msg::TFMessage>(
      tf_topic, qos::tf(),
      [this](const tf2_msgs::msg::TFMessage& m, const MessageInfo& i) { add(m, false, i); });
  tf_static_ = node.create_subscription<tf2_msgs::msg::TFMessage>(
      tf_static_topic, qos::tf_static(),
      [this](const tf2_msgs::msg::TFMessage& m, const MessageInfo& i) { add(m, true, i); });
}

void TransformListener::add(const tf2_msgs::msg::TFMessage& msg, bool is_static,
                            const MessageInfo& info) {
  const std::string authority = detail::gid_to_string(info.publisher_gid);
  for (const auto& t : msg.transforms()) {
    try {
      buffer_.set_transform(from_msg(t), authority, is_static);
    } catch (const std::exception& e) {
      VEER_WARN(node_.logger(), "ignored a transform on " << (is_static ? "/tf_static" : "/tf")
                                                          << ": " << e.what());
    }
  }
}

}  // namespace veer
