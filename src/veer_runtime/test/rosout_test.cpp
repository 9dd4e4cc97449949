// /rosout as rcl writes it: every log line as rcl_interfaces/Log, stamped with system time even
// when the node runs on sim time (rcutils stamps log lines so).
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <rcl_interfaces/msg/log.hpp>

#include "veer_runtime/context.hpp"
#include "veer_runtime/node.hpp"
#include "veer_runtime/testing.hpp"

namespace veer {
namespace {

TEST(Rosout, LogLinesCarrySystemTimeOnSimTime) {
  testing::DomainLease domain;
  auto logging = Context::create();
  auto reading = Context::create();
  logging->time_source()->set_active(true);
  logging->time_source()->set_sim_time(Time::from_seconds(3.0));
  Node node(logging, testing::node_options("sim_timed"));
  Node reader(reading, testing::node_options("reader"));
  std::mutex m;
  std::vector<rcl_interfaces::msg::Log> got;
  auto sub = reader.create_subscription<rcl_interfaces::msg::Log>(
      "/rosout", qos::rosout(), [&](const rcl_interfaces::msg::Log& l) {
        std::lock_guard<std::mutex> lock(m);
        if (l.name() == "sim_timed") got.push_back(l);
      });
  testing::Spinner spin(*reading);
  ASSERT_TRUE(testing::wait_until([&] { return sub->publisher_count() >= 1; }));
  const double before = Clock::system_now().seconds();
  ASSERT_TRUE(testing::wait_until([&] {
    VEER_INFO(node.logger(), "hello from sim time");
    std::lock_guard<std::mutex> lock(m);
    return !got.empty();
  }));
  std::lock_guard<std::mutex> lock(m);
  const auto& l = got.front();
  EXPECT_EQ(l.msg(), "hello from sim time");
  EXPECT_EQ(l.level(), rcl_interfaces::msg::Log_Constants::INFO);
  const double stamp = Time::from_msg(l.stamp().sec(), l.stamp().nanosec()).seconds();
  EXPECT_GE(stamp, before - 1.0) << "system time, not the node's sim time (3 s)";
  EXPECT_GT(stamp, 1e9);
}

}  // namespace
}  // namespace veer
