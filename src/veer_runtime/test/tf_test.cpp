// tf over DDS: a broadcaster in one participant, a listener in another, chained lookups
// map->odom->base_link->laser with static and dynamic transforms.
#include "veer_runtime/tf.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <rosgraph_msgs/msg/clock.hpp>
#include <thread>

#include "veer_runtime/testing.hpp"

namespace veer {
namespace {

StampedTransform make(const std::string& parent, const std::string& child, double t, double x,
                      double yaw) {
  StampedTransform s;
  s.stamp = Time::from_seconds(t);
  s.parent_frame = parent;
  s.child_frame = child;
  s.transform = Eigen::Isometry3d::Identity();
  s.transform.translation() = Eigen::Vector3d(x, 0, 0);
  s.transform.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return s;
}

}  // namespace

TEST(TfOverDds, ListenerBuildsTheTreeFromTfAndTfStatic) {
  testing::DomainLease domain;
  auto pub_ctx = Context::create();
  auto sub_ctx = Context::create();
  Node pub_node(pub_ctx, testing::node_options("tf_pub")),
      sub_node(sub_ctx, testing::node_options("tf_sub"));
  TransformBroadcaster tf(pub_node);
  StaticTransformBroadcaster tf_static(pub_node);
  // Static before the listener exists: transient local must still deliver it.
  tf_static.send(make("base_link", "laser", 0, 0.2, 0));
  TransformBuffer buffer;
  TransformListener listener(sub_node, buffer);
  testing::Spinner spin(*sub_ctx);
  ASSERT_TRUE(
      testing::wait_until([&] { return buffer.can_transform("base_link", "laser", Time{}); }));
  for (int i = 0; i <= 10; ++i) {
    tf.send({make("map", "odom", i * 0.1, 1.0, 0), make("odom", "base_link", i * 0.1, i * 0.1, 0)});
  }
  ASSERT_TRUE(testing::wait_until(
      [&] { return buffer.can_transform("map", "laser", Time::from_seconds(1.0)); }));
  // At t = 0.55 s, base_link is interpolated at x = 0.55 in odom.
  const auto t = buffer.lookup("map", "laser", Time::from_seconds(0.55));
  EXPECT_NEAR(t.transform.translation().x(), 1.0 + 0.55 + 0.2, 1e-9);
  try {
    buffer.lookup("map", "laser", Time::from_seconds(5.0));
    FAIL() << "a lookup past the newest data must fail";
  } catch (const TransformError& e) {
    EXPECT_EQ(e.kind(), TransformError::Kind::Extrapolation);
  }
  EXPECT_THROW(buffer.lookup("map", "camera", Time{}), TransformError);
}

TEST(SimTime, UseSimTimeFollowsClock) {
  testing::DomainLease domain;
  auto sim_ctx = Context::create();
  auto node_ctx = Context::create();
  Node sim(sim_ctx, testing::node_options("sim"));
  NodeOptions o = testing::node_options("follower");
  o.parameter_overrides = parse_command_line_overrides({"use_sim_time:=true"});
  Node follower(node_ctx, o);
  EXPECT_EQ(follower.now().ns, 0) << "sim time is zero until /clock arrives";
  std::atomic<int> fired{0};
  auto timer = follower.create_timer(Duration::from_seconds(1.0), [&] { ++fired; });
  testing::Spinner spin(*node_ctx);
  auto clock = sim.create_publisher<rosgraph_msgs::msg::Clock>("/clock", qos::clock());
  ASSERT_TRUE(testing::wait_until([&] { return clock->remote_subscription_count() == 1; }));
  rosgraph_msgs::msg::Clock c;
  c.clock().sec(42);
  ASSERT_TRUE(testing::wait_until([&] {
    clock->publish(c);  // best effort: repeat until it lands
    return follower.now().ns == Time::from_msg(42, 0).ns;
  }));
  EXPECT_TRUE(testing::wait_until([&] { return fired >= 1; }));
}

}  // namespace veer
