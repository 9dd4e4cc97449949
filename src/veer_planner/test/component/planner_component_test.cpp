// The Planner component's compute_path_to_pose action (Nav2's planner_server interface), on sim
// time in one process with DDS off: a path from the robot to the goal, from a given start, and
// each refusal with ComputePathToPose's error code.
#include <gtest/gtest.h>

#include <cmath>
#include <nav2_msgs/action/compute_path_through_poses.hpp>
#include <nav2_msgs/action/compute_path_to_pose.hpp>
#include <optional>

#include "lifecycle_msgs/srv/change_state.hpp"
#include "veer_core/cost_values.hpp"
#include "veer_costmap/costmap_registry.hpp"
#include "veer_costmap/costmap_snapshot.hpp"
#include "veer_runtime/action_client.hpp"
#include "veer_runtime/component_loader.hpp"
#include "veer_runtime/container.hpp"
#include "veer_runtime/tf.hpp"
#include "veer_runtime/testing.hpp"

namespace {

using ComputePathToPose = nav2_msgs::action::ComputePathToPose;
using Client = veer::ActionClient<ComputePathToPose>;
namespace Code = nav2_msgs::action::ComputePathToPose_Result_Constants;

struct Rig {
  explicit Rig(bool dds = false) {
    veer::ContextOptions o = dds ? veer::ContextOptions::from_environment() : veer::ContextOptions{};
    o.dds_enabled = dds;
    context = veer::Context::create(o);
    context->time_source()->set_active(true);
    context->time_source()->set_sim_time(veer::Time::from_seconds(1.0));
    container = std::make_unique<veer::Container>(context);
    veer::ComponentSpec spec;
    spec.package = "";  // linked into the test: the class is registered already
    spec.plugin = "veer_planner::Planner";
    spec.name = "planner";
    spec.parameters = veer::parse_command_line_overrides(
        {"use_sim_time:=true", "costmap:=/test_planner_global", "planner:=astar"});
    container->load(spec);
    node = std::make_unique<veer::Node>(context, veer::testing::node_options("probe"));
    tf = std::make_unique<veer::TransformBroadcaster>(*node);
    client = veer::create_action_client<ComputePathToPose>(*node, "/compute_path_to_pose");
    // A 10 m x 10 m map around the origin with a wall at x 2..3 from y -5 to 3.
    veer::core::GridGeometry g;
    g.size_x = g.size_y = 100;
    g.resolution = 0.1;
    g.origin = {-5.0, -5.0};
    std::vector<uint8_t> costs(100 * 100, veer::core::kFreeSpace);
    for (int y = 0; y < 80; ++y) {
      for (int x = 70; x < 80; ++x) costs[g.index(x, y)] = veer::core::kLethalObstacle;
    }
    veer::costmap::CostmapRegistry::instance().publish(
        "/test_planner_global",
        veer::costmap::share_view(std::make_shared<const veer::costmap::CostmapSnapshot>(
            g, "map", costs, std::nullopt, 1)),
        std::make_shared<const veer::core::Footprint>(veer::core::Footprint::circle(0.2)));
  }
  ~Rig() { veer::costmap::CostmapRegistry::instance().remove("/test_planner_global"); }

  // The robot at the origin of map, then runs everything pending.
  void settle() {
    const veer::Time t = context->time_source()->sim_now() + veer::Duration::from_seconds(0.01);
    context->time_source()->set_sim_time(t);
    tf->send({veer::StampedTransform{t, "map", "base_link", Eigen::Isometry3d::Identity()}});
    for (int i = 0; i < 10; ++i) context->executor().spin_until_idle();
  }

  std::optional<Client::WrappedResult> ask(double x, double y, const std::string& frame = "map",
                                           const std::string& planner_id = "",
                                           std::optional<std::pair<double, double>> start = {}) {
    ComputePathToPose::Goal goal;
    goal.goal().header().frame_id(frame);
    goal.goal().pose().position().x(x);
    goal.goal().pose().position().y(y);
    goal.goal().pose().orientation().w(1.0);
    goal.planner_id(planner_id);
    if (start) {
      goal.use_start(true);
      goal.start().header().frame_id("map");
      goal.start().pose().position().x(start->first);
      goal.start().pose().position().y(start->second);
      goal.start().pose().orientation().w(1.0);
    }
    std::optional<Client::WrappedResult> result;
    Client::SendGoalOptions o;
    o.result = [&result](const Client::WrappedResult& r) { result = r; };
    client->async_send_goal(goal, o);
    settle();
    return result;
  }

  std::shared_ptr<veer::Context> context;
  std::unique_ptr<veer::Container> container;
  std::unique_ptr<veer::Node> node;
  std::unique_ptr<veer::TransformBroadcaster> tf;
  std::shared_ptr<Client> client;
};

TEST(PlannerComputePathToPose, APathFromTheRobotAroundTheWall) {
  Rig rig;
  rig.settle();
  const auto r = rig.ask(4.0, 0.0);
  ASSERT_TRUE(r.has_value());
  ASSERT_EQ(r->status, veer::GoalStatus::Succeeded) << r->result.error_msg();
  EXPECT_EQ(r->result.error_code(), Code::NONE);
  const auto& poses = r->result.path().poses();
  ASSERT_GE(poses.size(), 2u);
  EXPECT_EQ(r->result.path().header().frame_id(), "map");
  EXPECT_NEAR(poses.front().pose().position().x(), 0.0, 0.11);
  EXPECT_NEAR(poses.back().pose().position().x(), 4.0, 0.11);
  // Around the wall's end at y 3: the path goes above it.
  double top = -1e9;
  for (const auto& p : poses) top = std::max(top, p.pose().position().y());
  EXPECT_GT(top, 3.0);
}

TEST(PlannerComputePathToPose, FromAGivenStart) {
  Rig rig;
  rig.settle();
  const auto r = rig.ask(1.0, -3.0, "map", "", std::make_pair(-3.0, -3.0));
  ASSERT_TRUE(r.has_value());
  ASSERT_EQ(r->status, veer::GoalStatus::Succeeded) << r->result.error_msg();
  EXPECT_NEAR(r->result.path().poses().front().pose().position().x(), -3.0, 0.11);
}

TEST(PlannerComputePathToPose, RefusalsCarryNav2sCodes) {
  Rig rig;
  rig.settle();
  const struct {
    double x, y;
    const char* frame;
    const char* planner_id;
    uint16_t code;
  } cases[] = {{20.0, 0.0, "map", "", Code::GOAL_OUTSIDE_MAP},
               {std::nan(""), 0.0, "map", "", Code::GOAL_OUTSIDE_MAP},
               {2.5, -2.0, "map", "", Code::GOAL_OCCUPIED},
               {1.0, 0.0, "no_such_frame", "", Code::TF_ERROR},
               {1.0, 0.0, "map", "GridBased", Code::INVALID_PLANNER}};
  for (const auto& c : cases) {
    const auto r = rig.ask(c.x, c.y, c.frame, c.planner_id);
    ASSERT_TRUE(r.has_value()) << c.x << " " << c.frame;
    EXPECT_EQ(r->status, veer::GoalStatus::Aborted) << c.x << " " << c.frame;
    EXPECT_EQ(r->result.error_code(), c.code) << c.x << " " << c.frame << ": "
                                              << r->result.error_msg();
    EXPECT_FALSE(r->result.error_msg().empty());
  }
}

TEST(PlannerComputePathThroughPoses, OnePathThroughTheGoalsInTurn) {
  Rig rig;
  using Through = nav2_msgs::action::ComputePathThroughPoses;
  namespace TC = nav2_msgs::action::ComputePathThroughPoses_Result_Constants;
  auto client = veer::create_action_client<Through>(*rig.node, "/compute_path_through_poses");
  rig.settle();
  auto ask = [&](const std::vector<std::pair<double, double>>& xy) {
    Through::Goal goal;
    for (const auto& [x, y] : xy) {
      geometry_msgs::msg::PoseStamped p;
      p.header().frame_id("map");
      p.pose().position().x(x);
      p.pose().position().y(y);
      p.pose().orientation().w(1.0);
      goal.goals().push_back(p);
    }
    std::optional<veer::ActionClient<Through>::WrappedResult> result;
    veer::ActionClient<Through>::SendGoalOptions o;
    o.result = [&result](const auto& r) { result = r; };
    client->async_send_goal(goal, o);
    rig.settle();
    return result;
  };
  // Down to (0, -4), then round the wall's end at y 3 to (4, 0).
  const auto r = ask({{0.0, -4.0}, {4.0, 0.0}});
  ASSERT_TRUE(r.has_value());
  ASSERT_EQ(r->status, veer::GoalStatus::Succeeded) << r->result.error_msg();
  const auto& poses = r->result.path().poses();
  double bottom = 1e9, top = -1e9;
  for (const auto& p : poses) {
    bottom = std::min(bottom, p.pose().position().y());
    top = std::max(top, p.pose().position().y());
  }
  EXPECT_LT(bottom, -3.8) << "through the first goal";
  EXPECT_GT(top, 3.0) << "round the wall to the second";
  EXPECT_NEAR(poses.back().pose().position().x(), 4.0, 0.11);
  for (size_t i = 1; i < poses.size(); ++i) {
    EXPECT_FALSE(poses[i].pose().position().x() == poses[i - 1].pose().position().x() &&
                 poses[i].pose().position().y() == poses[i - 1].pose().position().y())
        << "no pose twice where the legs meet (" << i << ")";
  }
  const auto none = ask({});
  ASSERT_TRUE(none.has_value());
  EXPECT_EQ(none->status, veer::GoalStatus::Aborted);
  EXPECT_EQ(none->result.error_code(), TC::NO_VIAPOINTS_GIVEN);
  const auto occupied = ask({{0.0, -4.0}, {2.5, -2.0}});
  ASSERT_TRUE(occupied.has_value());
  EXPECT_EQ(occupied->result.error_code(), TC::GOAL_OCCUPIED) << occupied->result.error_msg();
  EXPECT_NE(occupied->result.error_msg().find("goal 1"), std::string::npos);
  const auto off = ask({{20.0, 0.0}});
  ASSERT_TRUE(off.has_value());
  EXPECT_EQ(off->result.error_code(), TC::GOAL_OUTSIDE_MAP);
}

TEST(PlannerLifecycle, DeactivatedItRejectsPathRequests) {
  veer::testing::DomainLease domain;
  Rig rig(true);  // the lifecycle services need DDS
  rig.settle();
  auto other = veer::Context::create();
  veer::Node cli(other, veer::testing::node_options("cli"));
  auto change = cli.create_client<lifecycle_msgs::srv::ChangeState>("/planner/change_state");
  ASSERT_TRUE(change->wait_for_service(std::chrono::seconds(20)));
  lifecycle_msgs::srv::ChangeState_Request deactivate;
  deactivate.transition().id(4);
  auto answer = change->async_send_request(deactivate);
  for (int i = 0; i < 2000 && answer.wait_for(std::chrono::milliseconds(0)) !=
                                  std::future_status::ready;
       ++i) {
    rig.settle();
  }
  ASSERT_EQ(answer.wait_for(std::chrono::seconds(5)), std::future_status::ready);
  EXPECT_TRUE(answer.get().success());
  std::optional<Client::GoalAnswer> refused;
  ComputePathToPose::Goal goal;
  goal.goal().header().frame_id("map");
  goal.goal().pose().position().x(1.0);
  Client::SendGoalOptions o;
  o.goal_response = [&refused](const Client::GoalAnswer& a) { refused = a; };
  rig.client->async_send_goal(goal, o);
  rig.settle();
  ASSERT_TRUE(refused.has_value());
  EXPECT_FALSE(refused->accepted);
}

}  // namespace
