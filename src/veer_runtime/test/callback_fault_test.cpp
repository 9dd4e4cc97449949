// A callback that throws: reported with the node's name and the exception, and the container
// runs its other components on (VEER_ON_EXCEPTION unset or "continue"); with
// VEER_ON_EXCEPTION=exit the process exits with status 70 so that a supervisor restarts it.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <stdexcept>
#include <std_msgs/msg/string.hpp>

#include "../src/callback_fault.hpp"
#include "veer_runtime/component.hpp"
#include "veer_runtime/container.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/testing.hpp"

namespace veer_fault_test {

std::atomic<int> g_healthy_ticks{0};
std::atomic<int> g_healthy_messages{0};
std::atomic<int> g_throwing_ticks{0};

// Throws from its timer (every tick) and from its subscription (every message).
class Thrower : public veer::Component {
 public:
  explicit Thrower(const veer::ComponentOptions& o) : Component(o) {
    timer_ = node().create_wall_timer(veer::Duration::from_seconds(0.01), [] {
      ++g_throwing_ticks;
      throw std::runtime_error("boom in the timer");
    });
    sub_ = node().create_subscription<std_msgs::msg::String>(
        "chatter", veer::qos::default_profile(),
        [](const std_msgs::msg::String& m) { throw std::runtime_error("boom on " + m.data()); });
  }

 private:
  std::shared_ptr<veer::Timer> timer_;
  std::shared_ptr<veer::Subscription<std_msgs::msg::String>> sub_;
};

// Counts its ticks and messages.
class Healthy : public veer::Component {
 public:
  explicit Healthy(const veer::ComponentOptions& o) : Component(o) {
    timer_ = node().create_wall_timer(veer::Duration::from_seconds(0.01), [] { ++g_healthy_ticks; });
    sub_ = node().create_subscription<std_msgs::msg::String>(
        "chatter", veer::qos::default_profile(), [](const std_msgs::msg::String&) { ++g_healthy_messages; });
  }

 private:
  std::shared_ptr<veer::Timer> timer_;
  std::shared_ptr<veer::Subscription<std_msgs::msg::String>> sub_;
};

}  // namespace veer_fault_test

VEER_REGISTER_COMPONENT(veer_fault_test::Thrower)
VEER_REGISTER_COMPONENT(veer_fault_test::Healthy)

namespace veer {
namespace {

std::shared_ptr<Context> no_dds() {
  ContextOptions o;
  o.dds_enabled = false;
  return Context::create(o);
}

ComponentSpec spec(const std::string& plugin, const std::string& name) {
  ComponentSpec s;
  s.plugin = plugin;
  s.name = name;
  return s;
}

struct PolicyEnv {
  explicit PolicyEnv(const char* value) {
    if (value == nullptr)
      ::unsetenv("VEER_ON_EXCEPTION");
    else
      ::setenv("VEER_ON_EXCEPTION", value, 1);
  }
  ~PolicyEnv() { ::unsetenv("VEER_ON_EXCEPTION"); }
};

void reset_counters() {
  veer_fault_test::g_healthy_ticks = 0;
  veer_fault_test::g_healthy_messages = 0;
  veer_fault_test::g_throwing_ticks = 0;
}

TEST(CallbackFault, AThrowingTimerIsReportedAndTheOtherComponentsRunOn) {
  PolicyEnv env(nullptr);
  reset_counters();
  auto ctx = no_dds();
  Container container(ctx);
  container.load(spec("veer_fault_test::Thrower", "thrower"));
  container.load(spec("veer_fault_test::Healthy", "healthy"));
  const auto faults_before = detail::callback_fault_count();
  ::testing::internal::CaptureStderr();
  const bool ran = ctx->executor().spin_until(
      [] { return veer_fault_test::g_healthy_ticks >= 20 && veer_fault_test::g_throwing_ticks >= 5; },
      std::chrono::seconds(30));
  const std::string err = ::testing::internal::GetCapturedStderr();
  ASSERT_TRUE(ran) << "healthy ticks " << veer_fault_test::g_healthy_ticks << ", throwing ticks "
                   << veer_fault_test::g_throwing_ticks;
  // The throwing timer keeps firing (it is not cancelled) and every fault is counted.
  EXPECT_GE(detail::callback_fault_count() - faults_before, 5u);
  EXPECT_NE(err.find("callback fault in node 'thrower'"), std::string::npos) << err;
  EXPECT_NE(err.find("a timer threw: boom in the timer"), std::string::npos) << err;
  EXPECT_EQ(err.find("node 'healthy'"), std::string::npos) << err;
  EXPECT_FALSE(ctx->executor().is_shut_down());
}

TEST(CallbackFault, AThrowingSubscriptionIsReportedAndEveryMessageStillReachesTheOthers) {
  PolicyEnv env("continue");
  reset_counters();
  auto ctx = no_dds();
  Container container(ctx);
  container.load(spec("veer_fault_test::Thrower", "thrower"));
  container.load(spec("veer_fault_test::Healthy", "healthy"));
  Node pub_node(ctx, testing::node_options("pub"));
  auto pub = pub_node.create_publisher<std_msgs::msg::String>("chatter", qos::default_profile());
  ::testing::internal::CaptureStderr();
  for (int i = 0; i < 5; ++i) {
    std_msgs::msg::String m;
    m.data("message " + std::to_string(i));
    pub->publish(m);
    ctx->executor().spin_until_idle();
  }
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(veer_fault_test::g_healthy_messages, 5);
  EXPECT_NE(err.find("callback fault in node 'thrower': the subscription on '/chatter' threw: "
                     "boom on message 4"),
            std::string::npos)
      << err;
}

TEST(CallbackFault, AThrowingTaskDoesNotTakeTheRestOfTheBatch) {
  auto ctx = no_dds();
  int after = 0;
  ctx->executor().post([] { throw 42; });  // not even a std::exception
  ctx->executor().post([&] { ++after; });
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(ctx->executor().spin_until_idle(), 2u);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(after, 1);
  EXPECT_NE(err.find("not a std::exception"), std::string::npos) << err;
}

TEST(CallbackFault, ABadPolicyStopsTheContainerAtStart) {
  PolicyEnv env("sometimes");
  try {
    Container container(no_dds());
    FAIL() << "a bad VEER_ON_EXCEPTION was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("VEER_ON_EXCEPTION: 'sometimes'"), std::string::npos)
        << e.what();
  }
}

TEST(CallbackFaultDeathTest, WithOnExceptionExitTheProcessExitsWithStatus70) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        ::setenv("VEER_ON_EXCEPTION", "exit", 1);
        auto ctx = no_dds();
        Container container(ctx);
        container.load(spec("veer_fault_test::Healthy", "healthy"));
        container.load(spec("veer_fault_test::Thrower", "thrower"));
        ctx->executor().spin_until([] { return false; }, std::chrono::seconds(30));
        std::exit(0);  // not reached: the first fault exits
      },
      ::testing::ExitedWithCode(detail::kCallbackFaultExitStatus),
      "callback fault in node 'thrower'.*boom in the timer.*exiting");
}

}  // namespace
}  // namespace veer
