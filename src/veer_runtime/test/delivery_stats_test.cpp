// DeliveryStats: samples written against samples taken between two participants of one
// process over UDPv4 (Fast DDS's intra-process shortcut off), the lockstep barrier's view.
#include <gtest/gtest.h>

#include <std_msgs/msg/string.hpp>

#include "veer_runtime/delivery_stats.hpp"
#include "veer_runtime/node.hpp"
#include "veer_runtime/testing.hpp"

namespace veer {
namespace {

using std_msgs::msg::String;

const DeliveryStats::TopicCount* find(const std::vector<DeliveryStats::TopicCount>& all,
                                      const std::string& topic) {
  for (const auto& c : all) {
    if (c.topic == topic) return &c;
  }
  return nullptr;
}

TEST(DeliveryStats, CountsWrittenAgainstTakenPerTopic) {
  testing::DomainLease domain;
  DeliveryStats& stats = DeliveryStats::instance();
  stats.enable();
  set_fastdds_intraprocess(false);
  auto ctx_a = Context::create();
  auto ctx_b = Context::create();
  Node a(ctx_a, testing::node_options("a"));
  Node b(ctx_b, testing::node_options("b"));
  // A transient-local writer with history before the reader joins: that history reaches the
  // reader but is not counted (it was written before the match).
  auto latched = a.create_publisher<String>("/latched", QoS{}.transient_local().keep_last(5));
  String m;
  m.data("old");
  for (int i = 0; i < 3; ++i) latched->publish(m);
  auto reliable = a.create_publisher<String>("/reliable", qos::default_profile());
  int got_reliable = 0, got_latched = 0;
  auto sub = b.create_subscription<String>("/reliable", qos::default_profile(),
                                           [&](const String&) { ++got_reliable; });
  auto sub_latched = b.create_subscription<String>(
      "/latched", QoS{}.transient_local().keep_last(5), [&](const String&) { ++got_latched; });
  auto spin = [&] {
    ctx_a->executor().spin_until_idle();
    ctx_b->executor().spin_until_idle();
  };
  ASSERT_TRUE(testing::wait_until([&] {
    spin();
    return stats.discovery_complete();
  }));
  ASSERT_TRUE(testing::wait_until([&] {
    spin();
    return got_latched == 3;
  }));
  EXPECT_EQ(stats.in_flight(), 0u);

  // Until the reader took them all, samples are in flight; the barrier waits for that.
  auto settle = [&] {
    return testing::wait_until([&] {
      const uint64_t seen = stats.arrivals();
      spin();
      if (stats.in_flight() == 0) return true;
      stats.wait_for_arrival(seen, std::chrono::milliseconds(10));
      return false;
    });
  };
  m.data("new");
  for (int round = 0; round < 8; ++round) {
    for (int i = 0; i < 5; ++i) reliable->publish(m);
    ASSERT_TRUE(settle()) << "round " << round;
  }
  for (int i = 0; i < 2; ++i) latched->publish(m);
  ASSERT_TRUE(settle());
  EXPECT_EQ(got_reliable, 40);
  EXPECT_EQ(got_latched, 5);
  auto counts = stats.per_topic();
  const auto* r = find(counts, "/reliable");
  ASSERT_NE(r, nullptr);
  EXPECT_TRUE(r->reliable);
  EXPECT_EQ(r->written, 40u);
  EXPECT_EQ(r->taken, 40u);
  EXPECT_EQ(r->failed_writes, 0u);
  const auto* l = find(counts, "/latched");
  ASSERT_NE(l, nullptr);
  EXPECT_EQ(l->written, 2u);
  EXPECT_EQ(l->taken, 2u);

  // A reader of depth 1 (an action's status, rcl's profile) keeps only the latest sample:
  // three written before the take leave one to take, and the two it overwrote are neither in
  // flight nor lost.
  const QoS latest = QoS{}.transient_local().keep_last(1);
  auto status = a.create_publisher<String>("/status", latest);
  std::string last;
  auto sub_status = b.create_subscription<String>("/status", latest,
                                                  [&](const String& s) { last = s.data(); });
  ASSERT_TRUE(testing::wait_until([&] {
    spin();
    return stats.discovery_complete();
  }));
  for (const char* text : {"accepted", "executing", "succeeded"}) {
    m.data(text);
    status->publish(m);
  }
  ASSERT_TRUE(settle());
  EXPECT_EQ(last, "succeeded");
  EXPECT_EQ(stats.in_flight(), 0u);
  counts = stats.per_topic();
  const auto* st = find(counts, "/status");
  ASSERT_NE(st, nullptr);
  EXPECT_EQ(st->written, st->taken);
  EXPECT_GE(st->taken, 1u);

  // A burst beyond a keep-last writer's depth: the writer drops the oldest samples before
  // the reader acknowledged them (reliable is "reliable for the last N"). The counts show the
  // loss: written is all of them, taken what the callback got.
  auto burst = a.create_publisher<String>("/burst", qos::default_profile());
  int got_burst = 0;
  auto sub_burst = b.create_subscription<String>("/burst", qos::default_profile(),
                                                 [&](const String&) { ++got_burst; });
  ASSERT_TRUE(testing::wait_until([&] {
    spin();
    return stats.discovery_complete();
  }));
  for (int i = 0; i < 200; ++i) burst->publish(m);
  // Wait for what still comes: the last samples at least.
  ASSERT_TRUE(testing::wait_until([&] {
    spin();
    return got_burst >= 10;
  }));
  testing::wait_until([&] {
    spin();
    return false;
  }, std::chrono::milliseconds(500));
  counts = stats.per_topic();
  const auto* bc = find(counts, "/burst");
  ASSERT_NE(bc, nullptr);
  EXPECT_EQ(bc->written, 200u);
  EXPECT_EQ(bc->taken, static_cast<uint64_t>(got_burst));
  EXPECT_LT(bc->taken, 200u);
  EXPECT_EQ(stats.in_flight(), bc->written - bc->taken);
}

}  // namespace
}  // namespace veer
