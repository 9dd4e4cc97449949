// The BehaviorServer component on sim time, in one process (DDS off but for the lifecycle
// service), against a probe that
// plays the robot (it follows cmd_vel, its pose on tf) and offers a local costmap: spin,
// backup and wait reach SUCCEEDED with Jazzy's feedback, a backup into a wall is stopped
// short of it with COLLISION_AHEAD, bad input and a missing costmap get their codes, a cancel
// stops the robot, a new goal preempts, deactivating stops the robot, an inactive server
// rejects goals.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include <geometry_msgs/msg/twist.hpp>
#include <nav2_msgs/action/back_up.hpp>
#include <nav2_msgs/action/spin.hpp>
#include <nav2_msgs/action/wait.hpp>

#include "veer_core/cost_values.hpp"
#include "veer_costmap/costmap_registry.hpp"
#include "veer_costmap/costmap_snapshot.hpp"
#include "lockstep_rig.hpp"
#include "veer_runtime/action_client.hpp"
#include "veer_runtime/tf.hpp"
#include "veer_runtime/testing.hpp"

namespace {

using Spin = nav2_msgs::action::Spin;
using BackUp = nav2_msgs::action::BackUp;
using Wait = nav2_msgs::action::Wait;
namespace SC = nav2_msgs::action::Spin_Result_Constants;
namespace BC = nav2_msgs::action::BackUp_Result_Constants;
constexpr const char* kCostmap = "/test_behavior_local";

builtin_interfaces::msg::Duration secs(int s) {
  builtin_interfaces::msg::Duration d;
  d.sec(s);
  return d;
}

struct Rig {
  explicit Rig(std::vector<std::string> extra = {}, bool dds = false) {
    context = veer_navigator_test::sim_time_context(dds);
    container = std::make_unique<veer::Container>(context);
    std::vector<std::string> args{"use_sim_time:=true", std::string("local_costmap:=") + kCostmap,
                                  "max_back_up_speed:=0.3"};
    args.insert(args.end(), extra.begin(), extra.end());
    veer_navigator_test::load_linked(*container, "veer_navigator::BehaviorServer", "behavior_server",
                                     args);
    node = std::make_unique<veer::Node>(context, veer::testing::node_options("probe"));
    cmd_sub = node->create_subscription<geometry_msgs::msg::Twist>(
        "/cmd_vel", veer::qos::default_profile(), [this](const geometry_msgs::msg::Twist& m) {
          commands.push_back(m);
          v = m.linear().x();
          w = m.angular().z();
        });
    tf = std::make_unique<veer::TransformBroadcaster>(*node);
    spin = veer::create_action_client<Spin>(*node, "/spin");
    backup = veer::create_action_client<BackUp>(*node, "/backup");
    wait = veer::create_action_client<Wait>(*node, "/wait");
  }
  ~Rig() { veer::costmap::CostmapRegistry::instance().remove(kCostmap); }

  // A 10 m x 10 m local costmap in odom around the origin, a wall at x -2.0 .. -1.5.
  void offer_costmap() {
    const veer::core::GridGeometry g = veer_navigator_test::ten_metre_grid();
    std::vector<uint8_t> costs(100 * 100, veer::core::kFreeSpace);
    for (int y = 0; y < 100; ++y) {
      for (int x = 30; x < 35; ++x) costs[g.index(x, y)] = veer::core::kLethalObstacle;
    }
    veer::costmap::CostmapRegistry::instance().publish(
        kCostmap,
        veer::costmap::share_view(std::make_shared<const veer::costmap::CostmapSnapshot>(
            g, "odom", costs, std::nullopt, 1)),
        std::make_shared<const veer::core::Footprint>(veer::core::Footprint::circle(0.2)));
  }

  // Steps sim time by 10 ms at a time; the robot follows the last command.
  void advance(double seconds) {
    for (int i = 0; i < static_cast<int>(std::lround(seconds / 0.01)); ++i) {
      x += v * 0.01 * std::cos(yaw);
      y += v * 0.01 * std::sin(yaw);
      yaw = std::remainder(yaw + w * 0.01, 2.0 * M_PI);
      const veer::Time t = context->time_source()->sim_now() + veer::Duration::from_seconds(0.01);
      context->time_source()->set_sim_time(t);
      Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
      m.translation() = Eigen::Vector3d(x, y, 0.0);
      m.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      tf->send({veer::StampedTransform{t, "odom", "base_link", m}});
      context->executor().spin_until_idle();
    }
  }

  std::shared_ptr<veer::Context> context;
  std::unique_ptr<veer::Container> container;
  std::unique_ptr<veer::Node> node;
  std::shared_ptr<veer::Subscription<geometry_msgs::msg::Twist>> cmd_sub;
  std::unique_ptr<veer::TransformBroadcaster> tf;
  std::shared_ptr<veer::ActionClient<Spin>> spin;
  std::shared_ptr<veer::ActionClient<BackUp>> backup;
  std::shared_ptr<veer::ActionClient<Wait>> wait;
  std::vector<geometry_msgs::msg::Twist> commands;
  double x{0.0}, y{0.0}, yaw{0.0}, v{0.0}, w{0.0};
};

// What a client saw of one goal.
template <class A>
struct Seen {
  std::optional<typename veer::ActionClient<A>::GoalAnswer> answer;
  std::vector<typename A::Feedback> feedback;
  std::optional<typename veer::ActionClient<A>::WrappedResult> result;
};

template <class A>
veer::GoalId send(veer::ActionClient<A>& client, Seen<A>& seen, const typename A::Goal& g) {
  typename veer::ActionClient<A>::SendGoalOptions o;
  o.goal_response = [&seen](const auto& a) { seen.answer = a; };
  o.feedback = [&seen](const veer::GoalId&, const typename A::Feedback& f) { seen.feedback.push_back(f); };
  o.result = [&seen](const auto& r) { seen.result = r; };
  return client.async_send_goal(g, o);
}

Spin::Goal spin_goal(double yaw, int allowance = 10) {
  Spin::Goal g;
  g.target_yaw(static_cast<float>(yaw));
  g.time_allowance(secs(allowance));
  return g;
}

BackUp::Goal backup_goal(double distance, double speed, int allowance = 20) {
  BackUp::Goal g;
  g.target().x(distance);
  g.speed(static_cast<float>(speed));
  g.time_allowance(secs(allowance));
  return g;
}

Wait::Goal wait_goal(int seconds) {
  Wait::Goal g;
  g.time(secs(seconds));
  return g;
}

TEST(BehaviorServer, SpinBackupAndWaitSucceedWithFeedback) {
  Rig rig;
  rig.offer_costmap();
  ASSERT_TRUE(rig.spin->action_server_is_ready());
  Seen<Spin> spun;
  send(*rig.spin, spun, spin_goal(1.57));
  rig.advance(5.0);
  ASSERT_TRUE(spun.result.has_value());
  EXPECT_EQ(spun.result->status, veer::GoalStatus::Succeeded) << spun.result->result.error_msg();
  EXPECT_EQ(spun.result->result.error_code(), SC::NONE);
  EXPECT_NEAR(rig.yaw, 1.57, 0.1);
  ASSERT_FALSE(spun.feedback.empty());
  EXPECT_GT(spun.feedback.back().angular_distance_traveled(), 1.2f);
  EXPECT_GT(spun.result->result.total_elapsed_time().sec() * 1e9 +
                spun.result->result.total_elapsed_time().nanosec(), 1e9);
  for (const auto& c : rig.commands) EXPECT_LE(std::abs(c.angular().z()), 1.0 + 1e-9);
  EXPECT_EQ(rig.w, 0.0) << "it stopped";

  // Back up 0.25 m (BasicNavigator's way: a positive x and speed) from heading +pi/2.
  rig.commands.clear();
  const double x0 = rig.x, y0 = rig.y;
  Seen<BackUp> backed;
  send(*rig.backup, backed, backup_goal(0.25, 1.0));
  rig.advance(3.0);
  ASSERT_TRUE(backed.result.has_value());
  EXPECT_EQ(backed.result->status, veer::GoalStatus::Succeeded) << backed.result->result.error_msg();
  EXPECT_EQ(backed.result->result.error_code(), BC::NONE);
  EXPECT_NEAR(std::hypot(rig.x - x0, rig.y - y0), 0.25, 0.05);
  EXPECT_LT(rig.y, y0) << "backwards";
  for (const auto& c : rig.commands) EXPECT_GE(c.linear().x(), -0.3 - 1e-9) << "clipped to max_back_up_speed";
  EXPECT_EQ(rig.v, 0.0);
  ASSERT_FALSE(backed.feedback.empty());
  EXPECT_GT(backed.feedback.back().distance_traveled(), 0.1f);

  Seen<Wait> waited;
  send(*rig.wait, waited, wait_goal(2));
  rig.advance(1.0);
  EXPECT_FALSE(waited.result.has_value());
  ASSERT_FALSE(waited.feedback.empty());
  EXPECT_EQ(waited.feedback.back().time_left().sec(), 1);
  rig.advance(1.2);
  ASSERT_TRUE(waited.result.has_value());
  EXPECT_EQ(waited.result->status, veer::GoalStatus::Succeeded);
}

TEST(BehaviorServer, ABackupIntoAWallIsStoppedShortOfIt) {
  Rig rig;
  rig.offer_costmap();
  rig.x = -1.0;  // facing +x, the wall's edge 0.5 m behind
  Seen<BackUp> seen;
  send(*rig.backup, seen, backup_goal(1.0, 0.2));
  rig.advance(8.0);
  ASSERT_TRUE(seen.result.has_value());
  EXPECT_EQ(seen.result->status, veer::GoalStatus::Aborted);
  EXPECT_EQ(seen.result->result.error_code(), BC::COLLISION_AHEAD);
  EXPECT_NE(seen.result->result.error_msg().find("obstacle"), std::string::npos);
  EXPECT_GT(rig.x - 0.2, -1.5) << "its footprint stayed off the wall";
  EXPECT_EQ(rig.v, 0.0);
}

TEST(BehaviorServer, BadInputAndNoCostmapGetTheirCodes) {
  Rig rig;
  Seen<Spin> nocostmap;
  send(*rig.spin, nocostmap, spin_goal(1.0));
  rig.advance(0.3);
  ASSERT_TRUE(nocostmap.result.has_value());
  EXPECT_EQ(nocostmap.result->result.error_code(), SC::COLLISION_AHEAD);
  EXPECT_NE(nocostmap.result->result.error_msg().find("no local costmap"), std::string::npos);
  EXPECT_TRUE(rig.commands.empty() || rig.commands.back().angular().z() == 0.0);

  rig.offer_costmap();
  BackUp::Goal sideways = backup_goal(0.3, 0.1);
  sideways.target().y(0.5);
  Seen<BackUp> bad;
  send(*rig.backup, bad, sideways);
  rig.advance(0.3);
  ASSERT_TRUE(bad.result.has_value());
  EXPECT_EQ(bad.result->status, veer::GoalStatus::Aborted);
  EXPECT_EQ(bad.result->result.error_code(), BC::INVALID_INPUT);
  EXPECT_NE(bad.result->result.error_msg().find("target.y"), std::string::npos);

  Seen<Spin> nan;
  send(*rig.spin, nan, spin_goal(NAN));
  rig.advance(0.3);
  ASSERT_TRUE(nan.result.has_value());
  EXPECT_EQ(nan.result->result.error_code(), SC::UNKNOWN);
  EXPECT_NE(nan.result->result.error_msg().find("target_yaw"), std::string::npos);

  // A robot that does not turn (the probe's pose is held): TIMEOUT after time_allowance.
  Seen<Spin> slow;
  send(*rig.spin, slow, spin_goal(3.0, 1));
  for (int i = 0; i < 150 && !slow.result; ++i) {
    rig.w = 0.0;
    rig.advance(0.01);
  }
  ASSERT_TRUE(slow.result.has_value());
  EXPECT_EQ(slow.result->result.error_code(), SC::TIMEOUT);
}

TEST(BehaviorServer, ACancelStopsTheRobotAndANewGoalPreempts) {
  Rig rig;
  rig.offer_costmap();
  Seen<Spin> first;
  const veer::GoalId id = send(*rig.spin, first, spin_goal(6.0, 30));
  rig.advance(0.5);
  ASSERT_NE(rig.w, 0.0);
  rig.spin->async_cancel_goal(id, {});
  rig.advance(0.5);
  ASSERT_TRUE(first.result.has_value());
  EXPECT_EQ(first.result->status, veer::GoalStatus::Canceled);
  EXPECT_EQ(rig.w, 0.0);

  Seen<Spin> second;
  send(*rig.spin, second, spin_goal(6.0, 30));
  rig.advance(0.5);
  Seen<Wait> third;
  send(*rig.wait, third, wait_goal(1));
  rig.advance(0.3);
  ASSERT_TRUE(second.result.has_value());
  EXPECT_EQ(second.result->status, veer::GoalStatus::Aborted);
  EXPECT_NE(second.result->result.error_msg().find("preempted"), std::string::npos);
  EXPECT_EQ(rig.w, 0.0) << "the preempted spin stopped";
  rig.advance(1.0);
  ASSERT_TRUE(third.result.has_value());
  EXPECT_EQ(third.result->status, veer::GoalStatus::Succeeded);
}

TEST(BehaviorServer, DeactivatedItStopsTheRobotAndRejectsGoals) {
  veer::testing::DomainLease domain;
  Rig rig({}, true);  // the lifecycle services need DDS
  rig.offer_costmap();
  Seen<Spin> seen;
  send(*rig.spin, seen, spin_goal(6.0, 30));
  rig.advance(0.5);
  ASSERT_NE(rig.w, 0.0);
  ASSERT_TRUE(veer_navigator_test::change_state("/behavior_server", 4, [&] { rig.advance(0.01); }));
  ASSERT_TRUE(seen.result.has_value());
  EXPECT_EQ(seen.result->status, veer::GoalStatus::Aborted);
  EXPECT_EQ(seen.result->result.error_msg(), "the behavior server was deactivated");
  EXPECT_EQ(rig.w, 0.0);
  Seen<Wait> refused;
  send(*rig.wait, refused, wait_goal(1));
  rig.advance(0.1);
  ASSERT_TRUE(refused.answer.has_value());
  EXPECT_FALSE(refused.answer->accepted);
}

TEST(BehaviorServer, AnInactiveServerRejectsGoals) {
  Rig rig({"autostart:=false"});
  rig.offer_costmap();
  Seen<Wait> seen;
  send(*rig.wait, seen, wait_goal(1));
  rig.advance(0.3);
  ASSERT_TRUE(seen.answer.has_value());
  EXPECT_FALSE(seen.answer->accepted);
}

}  // namespace
