// Managed nodes: rcl_lifecycle's default state machine, its transition events, failures and
// errors of the callbacks, transitions a state does not have; and the services over DDS as
// `ros2 lifecycle` calls them.
#include "veer_runtime/lifecycle.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <tuple>
#include <vector>

#include "veer_runtime/testing.hpp"

namespace veer {
namespace {

using Event = lifecycle_msgs::msg::TransitionEvent;

class LockstepLifecycle : public ::testing::Test {
 protected:
  LockstepLifecycle() {
    ContextOptions o;
    o.dds_enabled = false;
    ctx_ = Context::create(o);
    node_ = std::make_unique<Node>(ctx_, testing::node_options("managed"));
    probe_ = std::make_unique<Node>(ctx_, testing::node_options("probe"));
    sub_ = probe_->create_subscription<Event>("/managed/transition_event", qos::default_profile(),
                                              [this](const Event& e) { events_.push_back(e); });
  }
  void settle() { ctx_->executor().spin_until_idle(); }
  // (transition id, start state, goal state) of every event seen.
  std::vector<std::tuple<int, int, int>> steps() const {
    std::vector<std::tuple<int, int, int>> out;
    for (const auto& e : events_) {
      out.emplace_back(e.transition().id(), e.start_state().id(), e.goal_state().id());
    }
    return out;
  }

  std::shared_ptr<Context> ctx_;
  std::unique_ptr<Node> node_, probe_;
  std::shared_ptr<Subscription<Event>> sub_;
  std::vector<Event> events_;
};

TEST_F(LockstepLifecycle, ConfigureActivateDeactivateCleanupShutdown) {
  int configured = 0, activated = 0, deactivated = 0, cleaned = 0, shut = 0;
  LifecycleCallbacks c;
  c.on_configure = [&] { return ++configured, CallbackReturn::Success; };
  c.on_activate = [&] { return ++activated, CallbackReturn::Success; };
  c.on_deactivate = [&] { return ++deactivated, CallbackReturn::Success; };
  c.on_cleanup = [&] { return ++cleaned, CallbackReturn::Success; };
  c.on_shutdown = [&] { return ++shut, CallbackReturn::Success; };
  Lifecycle lc(*node_, c);
  EXPECT_EQ(lc.state(), LifecycleState::Unconfigured);
  EXPECT_TRUE(lc.configure());
  EXPECT_EQ(lc.state(), LifecycleState::Inactive);
  EXPECT_TRUE(lc.activate());
  EXPECT_TRUE(lc.is_active());
  EXPECT_TRUE(lc.deactivate());
  EXPECT_TRUE(lc.cleanup());
  EXPECT_EQ(lc.state(), LifecycleState::Unconfigured);
  EXPECT_TRUE(lc.shutdown());
  EXPECT_EQ(lc.state(), LifecycleState::Finalized);
  EXPECT_EQ(configured + activated + deactivated + cleaned + shut, 5);
  settle();
  // Two events a transition: into the transition state, then out of it (rcl_lifecycle's ids).
  const std::vector<std::tuple<int, int, int>> expected = {
      {1, 1, 10},  {10, 10, 2}, {3, 2, 13},  {30, 13, 3}, {4, 3, 14},
      {40, 14, 2}, {2, 2, 11},  {20, 11, 1}, {5, 1, 12},  {50, 12, 4}};
  EXPECT_EQ(steps(), expected);
  EXPECT_EQ(events_[0].transition().label(), "configure");
  EXPECT_EQ(events_[0].goal_state().label(), "configuring");
}

TEST_F(LockstepLifecycle, TransitionsTheStateDoesNotHaveAreRefused) {
  Lifecycle lc(*node_, {});
  EXPECT_FALSE(lc.activate());  // unconfigured has no activate
  EXPECT_FALSE(lc.trigger(42));
  EXPECT_EQ(lc.state(), LifecycleState::Unconfigured);
  EXPECT_TRUE(lc.configure());
  EXPECT_FALSE(lc.configure());  // inactive has no configure
  EXPECT_EQ(lc.state(), LifecycleState::Inactive);
  settle();
  EXPECT_EQ(events_.size(), 2u);  // only the configure's
}

TEST_F(LockstepLifecycle, AFailureStaysAndAnErrorGoesThroughErrorProcessing) {
  LifecycleCallbacks c;
  bool fail_configure = true;
  c.on_configure = [&] {
    return fail_configure ? CallbackReturn::Failure : CallbackReturn::Success;
  };
  c.on_activate = []() -> CallbackReturn { throw std::runtime_error("no sensor"); };
  bool handled = false;
  c.on_error = [&] { return handled = true, CallbackReturn::Success; };
  Lifecycle lc(*node_, c);
  EXPECT_FALSE(lc.configure());
  EXPECT_EQ(lc.state(), LifecycleState::Unconfigured);
  fail_configure = false;
  EXPECT_TRUE(lc.configure());
  EXPECT_FALSE(lc.activate());  // throws: an error
  EXPECT_TRUE(handled);
  EXPECT_EQ(lc.state(), LifecycleState::Unconfigured);  // on_error succeeded
  settle();
  const auto s = steps();
  ASSERT_GE(s.size(), 4u);
  EXPECT_EQ(s[1], std::make_tuple(11, 10, 1));  // on_configure_failure back to unconfigured
  EXPECT_EQ(s[s.size() - 2], std::make_tuple(32, 13, 15));  // on_activate_error
  EXPECT_EQ(s.back(), std::make_tuple(60, 15, 1));          // on_error_success
}

TEST(DdsLifecycle, ServicesAsRos2LifecycleCallsThem) {
  testing::DomainLease domain;
  auto node_ctx = Context::create();
  auto cli_ctx = Context::create();
  Node node(node_ctx, testing::node_options("managed"));
  Lifecycle lc(node, {});
  testing::Spinner spin(*node_ctx);
  Node cli(cli_ctx, testing::node_options("cli"));
  namespace srv = lifecycle_msgs::srv;
  auto get = cli.create_client<srv::GetState>("/managed/get_state");
  auto change = cli.create_client<srv::ChangeState>("/managed/change_state");
  auto transitions =
      cli.create_client<srv::GetAvailableTransitions>("/managed/get_available_transitions");
  const auto timeout = std::chrono::seconds(20);
  EXPECT_EQ(get->call({}, timeout).current_state().label(), "unconfigured");
  auto available = transitions->call({}, timeout).available_transitions();
  ASSERT_EQ(available.size(), 2u);
  EXPECT_EQ(available[0].transition().label(), "configure");
  EXPECT_EQ(available[1].transition().label(), "shutdown");
  srv::ChangeState_Request by_id;
  by_id.transition().id(1);
  EXPECT_TRUE(change->call(by_id, timeout).success());
  srv::ChangeState_Request by_label;
  by_label.transition().label("activate");
  EXPECT_TRUE(change->call(by_label, timeout).success());
  EXPECT_EQ(get->call({}, timeout).current_state().id(), 3);
  srv::ChangeState_Request not_here;
  not_here.transition().id(1);  // configure, from active
  EXPECT_FALSE(change->call(not_here, timeout).success());
  EXPECT_TRUE(lc.is_active());
}

}  // namespace
}  // namespace veer
