// Publishing and subscribing: intra-process within one Context (one process), over DDS between
// two Contexts (two participants, as two processes would be).
#include <gtest/gtest.h>

#include <atomic>
#include <geometry_msgs/msg/twist.hpp>
#include <nav_msgs/msg/occupancy_grid.hpp>
#include <std_msgs/msg/string.hpp>
#include <thread>

#include "veer_runtime/node.hpp"
#include "veer_runtime/testing.hpp"

namespace veer {
namespace {

using std_msgs::msg::String;

}  // namespace

TEST(PubSub, IntraProcessDeliversTheSameObjectWithoutDds) {
  ContextOptions o;
  o.dds_enabled = false;
  auto ctx = Context::create(o);
  Node a(ctx, testing::node_options("a")), b(ctx, testing::node_options("b"));
  auto pub = a.create_publisher<String>("chatter", qos::default_profile());
  std::vector<std::string> got;
  const void* seen = nullptr;
  bool intra = false;
  auto sub = b.create_subscription<String>(
      "/chatter", qos::default_profile(),
      [&](const std::shared_ptr<const String>& m, const MessageInfo& i) {
        got.push_back(m->data());
        seen = m.get();
        intra = i.intra_process;
      });
  auto msg = std::make_shared<String>();
  msg->data("one");
  pub->publish(std::shared_ptr<const String>(msg));
  ctx->executor().spin_until_idle();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], "one");
  EXPECT_EQ(seen, msg.get());  // zero copy
  EXPECT_TRUE(intra);
  EXPECT_EQ(pub->subscription_count(), 1u);
}

TEST(PubSub, IntraProcessKeepsLastDepthAndHonoursQosCompatibility) {
  ContextOptions o;
  o.dds_enabled = false;
  auto ctx = Context::create(o);
  Node n(ctx, testing::node_options("n"));
  auto best_effort_pub = n.create_publisher<String>("t", qos::sensor_data());
  int reliable_got = 0;
  auto reliable_sub = n.create_subscription<String>("t", QoS{}.keep_last(2),
                                                    [&](const String&) { ++reliable_got; });
  String m;
  best_effort_pub->publish(m);
  ctx->executor().spin_until_idle();
  EXPECT_EQ(reliable_got, 0) << "best effort must not reach a reliable subscription";

  auto pub = n.create_publisher<String>("t", qos::default_profile());
  for (int i = 0; i < 5; ++i) pub->publish(m);
  ctx->executor().spin_until_idle();
  EXPECT_EQ(reliable_got, 2) << "keep last 2";
}

TEST(PubSub, TransientLocalReplaysToLateIntraProcessSubscription) {
  ContextOptions o;
  o.dds_enabled = false;
  auto ctx = Context::create(o);
  Node n(ctx, testing::node_options("map_server"));
  auto pub = n.create_publisher<nav_msgs::msg::OccupancyGrid>("map", qos::map());
  nav_msgs::msg::OccupancyGrid grid;
  grid.info().width(3);
  pub->publish(grid);
  grid.info().width(4);
  pub->publish(grid);
  uint32_t width = 0;
  int count = 0;
  auto sub = n.create_subscription<nav_msgs::msg::OccupancyGrid>(
      "map", qos::map(), [&](const nav_msgs::msg::OccupancyGrid& g) {
        width = g.info().width();
        ++count;
      });
  ctx->executor().spin_until_idle();
  EXPECT_EQ(count, 1);
  EXPECT_EQ(width, 4u);
}

TEST(PubSub, TwoParticipantsExchangeOverDds) {
  testing::DomainLease domain;
  auto ctx_a = Context::create();
  auto ctx_b = Context::create();
  Node talker(ctx_a, testing::node_options("talker")),
      listener(ctx_b, testing::node_options("listener"));
  auto pub = talker.create_publisher<geometry_msgs::msg::Twist>("cmd_vel", qos::default_profile());
  std::atomic<int> got{0};
  std::atomic<double> vx{0};
  std::atomic<bool> intra{true};
  auto sub = listener.create_subscription<geometry_msgs::msg::Twist>(
      "cmd_vel", qos::default_profile(),
      [&](const geometry_msgs::msg::Twist& t, const MessageInfo& i) {
        vx = t.linear().x();
        intra = i.intra_process;
        ++got;
      });
  testing::Spinner spin_b(*ctx_b);
  ASSERT_TRUE(testing::wait_until([&] { return pub->remote_subscription_count() == 1; }));
  geometry_msgs::msg::Twist t;
  t.linear().x(0.25);
  pub->publish(t);
  ASSERT_TRUE(testing::wait_until([&] { return got.load() == 1; }));
  EXPECT_DOUBLE_EQ(vx.load(), 0.25);
  EXPECT_FALSE(intra.load());
}

TEST(PubSub, SameProcessSubscriberGetsEachMessageOnceEvenWithRemoteReaders) {
  testing::DomainLease domain;
  auto ctx_a = Context::create();
  auto ctx_b = Context::create();
  Node a(ctx_a, testing::node_options("a")), local(ctx_a, testing::node_options("local")),
      remote(ctx_b, testing::node_options("remote"));
  auto pub = a.create_publisher<String>("chatter", qos::default_profile());
  std::atomic<int> local_got{0}, remote_got{0};
  auto s1 = local.create_subscription<String>("chatter", qos::default_profile(),
                                              [&](const String&) { ++local_got; });
  auto s2 = remote.create_subscription<String>("chatter", qos::default_profile(),
                                               [&](const String&) { ++remote_got; });
  testing::Spinner spin_a(*ctx_a), spin_b(*ctx_b);
  ASSERT_TRUE(testing::wait_until([&] { return pub->remote_subscription_count() == 1; }));
  String m;
  m.data("x");
  for (int i = 0; i < 3; ++i) pub->publish(m);
  ASSERT_TRUE(testing::wait_until([&] { return remote_got.load() == 3 && local_got.load() == 3; }));
  // Once every reader acknowledged the DDS copies, their drain tasks were posted; a marker
  // posted after them runs after them, so a duplicate would have been counted by then.
  ASSERT_TRUE(pub->wait_for_acknowledgments(std::chrono::seconds(20)));
  std::atomic<bool> marker{false};
  ctx_a->executor().post([&] { marker = true; });
  ASSERT_TRUE(testing::wait_until([&] { return marker.load(); }));
  EXPECT_EQ(local_got.load(), 3);
}

TEST(PubSub, GenericSubscriptionGetsCdrBytes) {
  testing::DomainLease domain;
  auto ctx_a = Context::create();
  auto ctx_b = Context::create();
  Node a(ctx_a, testing::node_options("a")), b(ctx_b, testing::node_options("b"));
  auto pub = a.create_publisher<String>("chatter", qos::default_profile());
  std::mutex m;
  std::vector<uint8_t> bytes;
  auto sub =
      b.create_generic_subscription("chatter", "std_msgs/msg/String", qos::default_profile(),
                                    [&](const std::vector<uint8_t>& cdr, const MessageInfo&) {
                                      std::lock_guard<std::mutex> lock(m);
                                      bytes = cdr;
                                    });
  testing::Spinner spin_b(*ctx_b);
  ASSERT_TRUE(testing::wait_until([&] { return pub->remote_subscription_count() == 1; }));
  String s;
  s.data("hi");
  pub->publish(s);
  ASSERT_TRUE(testing::wait_until([&] {
    std::lock_guard<std::mutex> lock(m);
    return !bytes.empty();
  }));
  std::lock_guard<std::mutex> lock(m);
  // CDR_LE header, length 3 including NUL, "hi\0".
  const std::vector<uint8_t> expected{0x00, 0x01, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 'h', 'i', 0};
  ASSERT_GE(bytes.size(), expected.size());
  EXPECT_EQ(std::vector<uint8_t>(bytes.begin(), bytes.begin() + expected.size()), expected);
}

TEST(PubSub, UnknownGenericTypeIsAClearError) {
  ContextOptions o;
  o.dds_enabled = false;
  auto ctx = Context::create(o);
  Node n(ctx, testing::node_options("n"));
  try {
    n.create_generic_publisher("x", "nope_msgs/msg/Nothing", qos::default_profile());
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("nope_msgs/msg/Nothing"), std::string::npos);
  }
}

}  // namespace veer
