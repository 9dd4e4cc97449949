// The lifecycle manager: its nodes up in order and down in reverse through their lifecycle
// services, while they run on the manager's own executor; manage_nodes and is_active as a
// ROS 2 client calls them; a node that fails stops the command; an unknown command.
#include "veer_runtime/lifecycle_manager.hpp"

#include <gtest/gtest.h>

#include <future>
#include <mutex>
#include <string>
#include <vector>

#include "veer_runtime/lifecycle.hpp"
#include "veer_runtime/testing.hpp"

namespace veer {
namespace {

namespace M = nav2_msgs::srv::ManageLifecycleNodes_Request_Constants;
using Manage = nav2_msgs::srv::ManageLifecycleNodes;
using Trigger = std_srvs::srv::Trigger;

// Three managed nodes a, b, c and a manager of them in one context (one executor), and a
// client in another participant.
class ManagerTest : public ::testing::Test {
 protected:
  void start(CallbackReturn b_configure = CallbackReturn::Success) {
    ctx_ = Context::create();
    for (const char* name : {"a", "b", "c"}) {
      nodes_.push_back(std::make_unique<Node>(ctx_, testing::node_options(name)));
      LifecycleCallbacks c;
      const std::string n = name;
      auto record = [this, n](const std::string& what) {
        std::lock_guard<std::mutex> lock(mutex_);
        log_.push_back(what + " " + n);
      };
      c.on_configure = [record, n, b_configure] {
        record("configure");
        return n == "b" ? b_configure : CallbackReturn::Success;
      };
      c.on_activate = [record] { return record("activate"), CallbackReturn::Success; };
      c.on_deactivate = [record] { return record("deactivate"), CallbackReturn::Success; };
      c.on_cleanup = [record] { return record("cleanup"), CallbackReturn::Success; };
      c.on_shutdown = [record] { return record("shutdown"), CallbackReturn::Success; };
      lifecycles_.push_back(std::make_unique<Lifecycle>(*nodes_.back(), c));
    }
    manager_node_ = std::make_unique<Node>(ctx_, testing::node_options("lifecycle_manager_test"));
    LifecycleManagerOptions o;
    o.node_names = {"a", "b", "c"};
    manager_ = std::make_unique<LifecycleManager>(*manager_node_, o);
    spinner_ = std::make_unique<testing::Spinner>(*ctx_);
    cli_ctx_ = Context::create();
    cli_ = std::make_unique<Node>(cli_ctx_, testing::node_options("cli"));
    manage_ = cli_->create_client<Manage>("/lifecycle_manager_test/manage_nodes");
    is_active_ = cli_->create_client<Trigger>("/lifecycle_manager_test/is_active");
  }
  void TearDown() override {
    spinner_.reset();
    manager_.reset();
  }
  bool command(uint8_t c) {
    Manage::Request q;
    q.command(c);
    return manage_->call(q, std::chrono::seconds(60)).success();
  }
  bool active() { return is_active_->call({}, std::chrono::seconds(20)).success(); }
  std::vector<std::string> take_log() {
    std::lock_guard<std::mutex> lock(mutex_);
    auto out = std::move(log_);
    log_.clear();
    return out;
  }
  LifecycleState state(size_t i) {
    std::promise<LifecycleState> p;
    ctx_->executor().post([&] { p.set_value(lifecycles_[i]->state()); });
    return p.get_future().get();
  }

  testing::DomainLease domain_;
  std::shared_ptr<Context> ctx_, cli_ctx_;
  std::vector<std::unique_ptr<Node>> nodes_;
  std::vector<std::unique_ptr<Lifecycle>> lifecycles_;
  std::unique_ptr<Node> manager_node_, cli_;
  std::unique_ptr<LifecycleManager> manager_;
  std::unique_ptr<testing::Spinner> spinner_;
  std::shared_ptr<Client<Manage>> manage_;
  std::shared_ptr<Client<Trigger>> is_active_;
  std::mutex mutex_;
  std::vector<std::string> log_;
};

using Log = std::vector<std::string>;

TEST_F(ManagerTest, UpInOrderDownInReverse) {
  start();
  EXPECT_FALSE(active()) << "nothing brought up yet";
  ASSERT_TRUE(command(M::STARTUP));
  EXPECT_EQ(take_log(), (Log{"configure a", "configure b", "configure c", "activate a",
                             "activate b", "activate c"}));
  EXPECT_TRUE(active());
  EXPECT_TRUE(command(M::STARTUP)) << "nodes already up count as done";
  EXPECT_TRUE(take_log().empty());
  ASSERT_TRUE(command(M::PAUSE));
  EXPECT_EQ(take_log(), (Log{"deactivate c", "deactivate b", "deactivate a"}));
  EXPECT_FALSE(active());
  ASSERT_TRUE(command(M::RESUME));
  EXPECT_EQ(take_log(), (Log{"activate a", "activate b", "activate c"}));
  EXPECT_TRUE(active());
  ASSERT_TRUE(command(M::SHUTDOWN));
  EXPECT_EQ(take_log(), (Log{"deactivate c", "deactivate b", "deactivate a", "cleanup c",
                             "cleanup b", "cleanup a", "shutdown c", "shutdown b", "shutdown a"}));
  EXPECT_FALSE(active());
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(state(i), LifecycleState::Finalized);
  EXPECT_FALSE(command(M::RESUME)) << "a finalized node cannot be activated";
}

TEST_F(ManagerTest, ResetAndConfigureAndCleanup) {
  start();
  ASSERT_TRUE(command(M::CONFIGURE));
  EXPECT_EQ(take_log(), (Log{"configure a", "configure b", "configure c"}));
  EXPECT_FALSE(active());
  ASSERT_TRUE(command(M::CLEANUP));
  EXPECT_EQ(take_log(), (Log{"cleanup c", "cleanup b", "cleanup a"}));
  ASSERT_TRUE(command(M::STARTUP));
  take_log();
  ASSERT_TRUE(command(M::RESET));
  EXPECT_EQ(take_log(), (Log{"deactivate c", "deactivate b", "deactivate a", "cleanup c",
                             "cleanup b", "cleanup a"}));
  EXPECT_FALSE(active());
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(state(i), LifecycleState::Unconfigured);
}

TEST_F(ManagerTest, ANodeThatFailsStopsTheStartup) {
  start(CallbackReturn::Failure);
  EXPECT_FALSE(command(M::STARTUP));
  EXPECT_EQ(take_log(), (Log{"configure a", "configure b"})) << "c is not asked";
  EXPECT_FALSE(active());
  EXPECT_EQ(state(0), LifecycleState::Inactive);
  EXPECT_EQ(state(1), LifecycleState::Unconfigured);
  EXPECT_EQ(state(2), LifecycleState::Unconfigured);
  EXPECT_FALSE(command(9)) << "an unknown command";
}

TEST_F(ManagerTest, RequestRunsOnTheManagersThread) {
  start();
  std::promise<bool> done;
  manager_->request(M::STARTUP, [&](bool ok) { done.set_value(ok); });
  auto f = done.get_future();
  ASSERT_EQ(f.wait_for(std::chrono::seconds(60)), std::future_status::ready);
  EXPECT_TRUE(f.get());
  EXPECT_TRUE(manager_->is_active());
  EXPECT_EQ(state(2), LifecycleState::Active);
}

}  // namespace
}  // namespace veer
