// The Navigator component on sim time, in one process, against a probe that plays planner,
// controller and robot: every rejected goal says why, an accepted goal goes planning ->
// controlling -> succeeded, a new goal preempts, a stuck robot gets the recoveries in order
// (a clear on local_costmap/clear, then cmd_vel from the rotate), a planner failure aborts.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include <geometry_msgs/msg/pose_stamped.hpp>
#include <geometry_msgs/msg/twist.hpp>
#include <nav2_msgs/action/follow_waypoints.hpp>
#include <nav2_msgs/action/navigate_through_poses.hpp>
#include <nav2_msgs/action/navigate_to_pose.hpp>
#include <nav_msgs/msg/path.hpp>
#include <std_msgs/msg/empty.hpp>
#include <veer_msgs/msg/dwa_diagnostics.hpp>
#include <veer_msgs/msg/navigation_status.hpp>
#include <veer_msgs/msg/planner_status.hpp>

#include "veer_core/cost_values.hpp"
#include "veer_costmap/costmap_registry.hpp"
#include "veer_costmap/costmap_snapshot.hpp"
#include "veer_navigator/nav2_error_codes.hpp"
#include "lockstep_rig.hpp"
#include "veer_runtime/action_client.hpp"
#include "veer_runtime/component_loader.hpp"
#include "lifecycle_msgs/srv/get_state.hpp"
#include "veer_runtime/container.hpp"
#include "veer_runtime/tf.hpp"
#include "veer_runtime/testing.hpp"

namespace {

namespace C = veer_msgs::msg::NavigationStatus_Constants;
using Status = veer_msgs::msg::NavigationStatus;

struct Rig {
  explicit Rig(std::vector<std::string> extra = {}, bool dds = false) {
    context = veer_navigator_test::sim_time_context(dds);
    container = std::make_unique<veer::Container>(context);
    std::vector<std::string> args{"use_sim_time:=true", "global_costmap:=/test_global",
                                  "local_costmap:=/test_local", "goal_wait_s:=0.5",
                                  "progress_time:=2.0", "plan_timeout:=3.0"};
    args.insert(args.end(), extra.begin(), extra.end());
    veer_navigator_test::load_linked(*container, "veer_navigator::Navigator", "navigator", args);
    node = std::make_unique<veer::Node>(context, veer::testing::node_options("probe"));
    status_sub = node->create_subscription<Status>(
        "/navigation/status", veer::qos::default_profile(),
        [this](const Status& m) { statuses.push_back(m); });
    cmd_sub = node->create_subscription<geometry_msgs::msg::Twist>(
        "/cmd_vel", veer::qos::default_profile(), [this](const geometry_msgs::msg::Twist& m) {
          commands.push_back(m);
          pose.yaw += m.angular().z() * 0.01;  // applied until the next command, roughly
        });
    clear_sub = node->create_subscription<std_msgs::msg::Empty>(
        "/local_costmap/clear", veer::qos::default_profile(),
        [this](const std_msgs::msg::Empty&) { ++clears; });
    goal_pub = node->create_publisher<geometry_msgs::msg::PoseStamped>("/goal_pose",
                                                                       veer::qos::default_profile());
    plan_pub = node->create_publisher<nav_msgs::msg::Path>("/plan", veer::qos::default_profile());
    planner_pub = node->create_publisher<veer_msgs::msg::PlannerStatus>("/planner/status",
                                                                        veer::qos::default_profile());
    diag_pub = node->create_publisher<veer_msgs::msg::DwaDiagnostics>("/dwa/diagnostics",
                                                                      veer::qos::default_profile());
    tf = std::make_unique<veer::TransformBroadcaster>(*node);
  }
  ~Rig() {
    veer::costmap::CostmapRegistry::instance().remove("/test_global");
    veer::costmap::CostmapRegistry::instance().remove("/test_local");
  }

  // A 10 m x 10 m map around the origin, an obstacle at x 2..3, unknown at x -3..-2.
  void offer_costmaps() {
    const veer::core::GridGeometry g = veer_navigator_test::ten_metre_grid();
    std::vector<uint8_t> costs(100 * 100, veer::core::kFreeSpace);
    for (int y = 0; y < 100; ++y) {
      for (int x = 70; x < 80; ++x) costs[g.index(x, y)] = veer::core::kLethalObstacle;
      for (int x = 20; x < 30; ++x) costs[g.index(x, y)] = veer::core::kNoInformation;
    }
    auto& registry = veer::costmap::CostmapRegistry::instance();
    const auto footprint = std::make_shared<const veer::core::Footprint>(veer::core::Footprint::circle(0.2));
    registry.publish("/test_global",
                     veer::costmap::share_view(std::make_shared<const veer::costmap::CostmapSnapshot>(
                         g, "map", costs, std::nullopt, 1)),
                     footprint);
    registry.publish("/test_local",
                     veer::costmap::share_view(std::make_shared<const veer::costmap::CostmapSnapshot>(
                         g, "map", std::vector<uint8_t>(100 * 100, 0), std::nullopt, 1)),
                     footprint);
  }

  void advance(double seconds) {
    const int steps = static_cast<int>(std::lround(seconds / 0.01));
    for (int i = 0; i < steps; ++i) {
      const veer::Time t = context->time_source()->sim_now() + veer::Duration::from_seconds(0.01);
      context->time_source()->set_sim_time(t);
      Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
      m.translation() = Eigen::Vector3d(pose.x, pose.y, 0.0);
      m.linear() = Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      tf->send({veer::StampedTransform{t, "map", "base_link", m}});
      context->executor().spin_until_idle();
    }
  }

  void send_goal(double x, double y, const std::string& frame = "map", double qw = 1.0) {
    geometry_msgs::msg::PoseStamped g;
    g.header().frame_id(frame);
    g.pose().position().x(x);
    g.pose().position().y(y);
    g.pose().orientation().w(qw);
    goal_pub->publish(g);
  }

  void send_plan(double x, double y) {
    nav_msgs::msg::Path p;
    const veer::Time now = node->now();
    veer::set_header(p.header(), now, "map");
    for (int i = 0; i <= 10; ++i) {
      geometry_msgs::msg::PoseStamped ps;
      ps.pose().position().x(pose.x + (x - pose.x) * i / 10.0);
      ps.pose().position().y(pose.y + (y - pose.y) * i / 10.0);
      p.poses().push_back(ps);
    }
    plan_pub->publish(p);
  }

  // Plays the controller for `seconds`: one dwa/diagnostics a cycle (20 Hz) with these fields.
  void report(double seconds, uint8_t state, uint32_t candidates, uint32_t admissible,
              const std::string& why) {
    for (int i = 0; i < static_cast<int>(std::lround(seconds / 0.05)); ++i) {
      veer_msgs::msg::DwaDiagnostics d;
      d.state(state);
      d.candidates(candidates);
      d.admissible(admissible);
      d.stop_reason(why);
      diag_pub->publish(d);
      advance(0.05);
    }
  }

  const Status& last() const { return statuses.back(); }
  bool saw(uint8_t state) const {
    for (const auto& s : statuses) {
      if (s.state() == state) return true;
    }
    return false;
  }

  std::shared_ptr<veer::Context> context;
  std::unique_ptr<veer::Container> container;
  std::unique_ptr<veer::Node> node;
  std::shared_ptr<veer::Subscription<Status>> status_sub;
  std::shared_ptr<veer::Subscription<geometry_msgs::msg::Twist>> cmd_sub;
  std::shared_ptr<veer::Subscription<std_msgs::msg::Empty>> clear_sub;
  std::shared_ptr<veer::Publisher<geometry_msgs::msg::PoseStamped>> goal_pub;
  std::shared_ptr<veer::Publisher<nav_msgs::msg::Path>> plan_pub;
  std::shared_ptr<veer::Publisher<veer_msgs::msg::PlannerStatus>> planner_pub;
  std::shared_ptr<veer::Publisher<veer_msgs::msg::DwaDiagnostics>> diag_pub;
  std::unique_ptr<veer::TransformBroadcaster> tf;
  std::vector<Status> statuses;
  std::vector<geometry_msgs::msg::Twist> commands;
  int clears{0};
  struct {
    double x{0.0}, y{0.0}, yaw{0.0};
  } pose;
};

// Sends a goal and returns the REJECTED reason (empty when it was not rejected).
std::string rejection(Rig& rig, double x, double y, const std::string& frame = "map",
                      double qw = 1.0) {
  rig.statuses.clear();
  rig.send_goal(x, y, frame, qw);
  rig.advance(0.8);  // past goal_wait_s
  for (const auto& s : rig.statuses) {
    if (s.state() == C::REJECTED) return s.reason();
  }
  return {};
}

constexpr uint8_t kDriving = veer_msgs::msg::DwaDiagnostics_Constants::STATE_DRIVING;
constexpr uint8_t kInputStop = veer_msgs::msg::DwaDiagnostics_Constants::STATE_INPUT_STOP;
constexpr uint8_t kBlocked = veer_msgs::msg::DwaDiagnostics_Constants::STATE_BLOCKED;

TEST(NavigatorComponent, RejectsEveryBadGoalAndSaysWhy) {
  Rig rig;
  // No global costmap at all: after goal_wait_s the goal is refused.
  EXPECT_NE(rejection(rig, 1.0, 0.0).find("no global costmap '/test_global'"), std::string::npos);
  rig.offer_costmaps();
  EXPECT_NE(rejection(rig, std::nan(""), 0.0).find("position is not finite"), std::string::npos);
  EXPECT_NE(rejection(rig, 1.0, 0.0, "map", std::nan("")).find("orientation is not finite"),
            std::string::npos);
  EXPECT_NE(rejection(rig, 1.0, 0.0, "map", 0.5).find("not a unit quaternion"), std::string::npos);
  const std::string frame = rejection(rig, 1.0, 0.0, "no_such_frame");
  EXPECT_NE(frame.find("frame 'no_such_frame' has no transform to 'map'"), std::string::npos) << frame;
  EXPECT_NE(rejection(rig, 9.0, 0.0).find("outside the global costmap"), std::string::npos);
  EXPECT_NE(rejection(rig, 2.5, 0.0).find("is in an obstacle"), std::string::npos);
  EXPECT_NE(rejection(rig, -2.5, 0.0).find("in unknown space"), std::string::npos);
  // None of them started anything.
  EXPECT_FALSE(rig.saw(C::PLANNING));
  // A good one does; the base_link frame works too (the goal 1 m ahead of the robot).
  EXPECT_EQ(rejection(rig, 1.0, 0.0, "base_link"), "");
  EXPECT_EQ(rig.last().state(), C::PLANNING);
  EXPECT_DOUBLE_EQ(rig.last().goal().pose().position().x(), 1.0);
  EXPECT_EQ(rig.last().goal().header().frame_id(), "map");
}

TEST(NavigatorComponent, PlanningControllingSucceeded) {
  Rig rig;
  rig.offer_costmaps();
  rig.send_goal(1.5, 0.0, "map", 0.0);  // all zeros: any heading
  rig.advance(0.2);
  ASSERT_FALSE(rig.statuses.empty());
  EXPECT_EQ(rig.last().state(), C::PLANNING);
  rig.send_plan(1.5, 0.0);
  rig.advance(0.2);
  EXPECT_EQ(rig.last().state(), C::CONTROLLING);
  EXPECT_NEAR(rig.last().distance_remaining(), 1.5, 1e-6);
  // The robot drives there (the controller's job, played by the probe).
  for (int i = 0; i < 14; ++i) {
    rig.pose.x += 0.1;
    rig.advance(0.1);
  }
  EXPECT_EQ(rig.last().state(), C::SUCCEEDED) << rig.last().reason();
  EXPECT_GT(rig.last().time_elapsed(), 1.0);
  EXPECT_EQ(rig.last().recoveries(), 0);
  EXPECT_TRUE(rig.commands.empty()) << "the navigator drove nothing itself";
}

TEST(NavigatorComponent, ANewGoalPreemptsAndABadOneLeavesTheOldRunning) {
  Rig rig;
  rig.offer_costmaps();
  rig.send_goal(3.5, 1.0);
  rig.advance(0.2);
  rig.send_plan(3.5, 1.0);
  rig.advance(0.2);
  ASSERT_EQ(rig.last().state(), C::CONTROLLING);
  // A bad goal: refused, and the running one goes on.
  rig.send_goal(2.5, 0.0);
  rig.advance(0.3);
  EXPECT_TRUE(rig.saw(C::REJECTED));
  EXPECT_EQ(rig.last().state(), C::CONTROLLING);
  EXPECT_DOUBLE_EQ(rig.last().goal().pose().position().x(), 3.5);
  // A good one replaces it.
  rig.send_goal(-1.0, 1.0);
  rig.advance(0.2);
  EXPECT_EQ(rig.last().state(), C::PLANNING);
  EXPECT_DOUBLE_EQ(rig.last().goal().pose().position().x(), -1.0);
  // A late plan for the old goal does not count.
  rig.send_plan(3.5, 1.0);
  rig.advance(0.2);
  EXPECT_EQ(rig.last().state(), C::PLANNING);
  rig.send_plan(-1.0, 1.0);
  rig.advance(0.2);
  EXPECT_EQ(rig.last().state(), C::CONTROLLING);
}

TEST(NavigatorComponent, AStuckRobotGetsTheRecoveriesInOrder) {
  Rig rig;
  rig.offer_costmaps();
  rig.send_goal(1.5, 1.5, "map", 0.0);
  rig.advance(0.1);
  rig.send_plan(1.5, 1.5);
  rig.advance(0.1);
  ASSERT_EQ(rig.last().state(), C::CONTROLLING);
  // The robot does not move: after progress_time (2 s) the first recovery clears the local
  // costmap and the navigator asks for a plan again.
  rig.advance(2.5);
  EXPECT_EQ(rig.clears, 1);
  EXPECT_TRUE(rig.saw(C::RECOVERING));
  EXPECT_EQ(rig.last().state(), C::PLANNING);
  EXPECT_EQ(rig.last().recoveries(), 1);
  rig.send_plan(1.5, 1.5);
  rig.advance(2.5);
  // Second: the rotate recovery drives cmd_vel itself, towards the goal (left).
  EXPECT_EQ(rig.last().state(), C::RECOVERING);
  EXPECT_NE(rig.last().reason().find("rotate"), std::string::npos) << rig.last().reason();
  ASSERT_FALSE(rig.commands.empty());
  EXPECT_GT(rig.commands.back().angular().z(), 0.0);
  EXPECT_EQ(rig.commands.back().linear().x(), 0.0);
}

TEST(NavigatorComponent, APlannerFailureAbortsWithItsReason) {
  Rig rig;
  rig.offer_costmaps();
  rig.send_goal(1.5, 1.5);
  rig.advance(0.1);
  veer_msgs::msg::PlannerStatus f;
  f.succeeded(false);
  f.reason("no path between start and goal");
  rig.planner_pub->publish(f);
  rig.advance(0.1);
  EXPECT_EQ(rig.last().state(), C::ABORTED);
  EXPECT_EQ(rig.last().reason(), "the planner gave up: no path between start and goal");
}

TEST(NavigatorComponent, NoPlannerAbortsAfterPlanTimeout) {
  Rig rig;
  rig.offer_costmaps();
  rig.send_goal(1.5, 1.5);
  rig.advance(3.5);
  EXPECT_EQ(rig.last().state(), C::ABORTED);
  EXPECT_NE(rig.last().reason().find("no plan from the planner within 3 s"), std::string::npos)
      << rig.last().reason();
}

TEST(NavigatorComponent, TheStatusSaysWhyTheControllerStoppedAndASensorFaultRunsNoRecovery) {
  Rig rig({"input_fault_timeout:=6.0"});
  rig.offer_costmaps();
  rig.send_goal(1.5, 1.5, "map", 0.0);
  rig.advance(0.1);
  rig.send_plan(1.5, 1.5);
  rig.report(0.2, kDriving, 861, 300, "");
  ASSERT_EQ(rig.last().state(), C::CONTROLLING);
  EXPECT_EQ(rig.last().reason(), "following the plan");
  // The controller stops on frozen odometry; the robot stands twice progress_time (2 s).
  const std::string why = "odometry on '/odom' is frozen: its stamp has not advanced for 0.500000 s";
  rig.report(4.0, kInputStop, 0, 0, why);
  EXPECT_EQ(rig.last().state(), C::CONTROLLING);
  EXPECT_EQ(rig.last().reason(), "controller stopped: " + why);
  EXPECT_FALSE(rig.saw(C::RECOVERING));
  EXPECT_EQ(rig.clears, 0);
  // The odometry returns: the reason goes.
  rig.report(0.1, kDriving, 861, 300, "");
  EXPECT_EQ(rig.last().reason(), "following the plan");
  // A blocked controller is shown too, and still leads to the recoveries.
  rig.report(0.1, kBlocked, 861, 0, "no admissible velocity: every arc of the window meets an obstacle");
  EXPECT_EQ(rig.last().reason(), "controller: no admissible velocity: every arc of the window meets an obstacle");
  rig.report(3.0, kBlocked, 861, 0, "no admissible velocity: every arc of the window meets an obstacle");
  EXPECT_TRUE(rig.saw(C::RECOVERING));
  EXPECT_EQ(rig.clears, 1);
}

TEST(NavigatorComponent, ASensorFaultLongerThanInputFaultTimeoutAbortsTheGoal) {
  Rig rig({"input_fault_timeout:=1.5", "progress_time:=10.0"});
  rig.offer_costmaps();
  rig.send_goal(1.5, 1.5, "map", 0.0);
  rig.advance(0.1);
  rig.send_plan(1.5, 1.5);
  rig.report(0.2, kDriving, 861, 300, "");
  ASSERT_EQ(rig.last().state(), C::CONTROLLING);
  rig.report(1.4, kInputStop, 0, 0, "no odometry for 0.500000 s");
  EXPECT_EQ(rig.last().state(), C::CONTROLLING);
  rig.report(0.2, kInputStop, 0, 0, "no odometry for 0.500000 s");
  EXPECT_EQ(rig.last().state(), C::ABORTED);
  EXPECT_EQ(rig.last().reason(), "a sensor fault stopped the controller for 1.5 s: no odometry for 0.500000 s");
  EXPECT_EQ(rig.last().recoveries(), 0);
}

TEST(NavigatorComponent, ABadInputFaultTimeoutIsAConfigError) {
  for (const char* bad : {"input_fault_timeout:=0.0", "input_fault_timeout:=-3.0"}) {
    try {
      Rig rig({bad});
      FAIL() << "loaded with " << bad;
    } catch (const std::exception& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("input_fault_timeout"), std::string::npos) << what;
    }
  }
}

TEST(NavigatorComponent, UnknownRecoveryNamesAreAConfigError) {
  try {
    Rig rig({"recoveries:=[clear_local_costmap, dance]"});
    FAIL() << "loaded";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'recoveries'"), std::string::npos) << what;
    EXPECT_NE(what.find("'dance'"), std::string::npos) << what;
  }
}

// ------------------------------------------------------------------ navigate_to_pose

using NavigateToPose = nav2_msgs::action::NavigateToPose;
using NavClient = veer::ActionClient<NavigateToPose>;
namespace E = veer::nav::nav2_error;

// What a navigate_to_pose client saw of one goal.
struct GoalSeen {
  std::optional<NavClient::GoalAnswer> answer;
  std::vector<NavigateToPose::Feedback> feedback;
  std::optional<NavClient::WrappedResult> result;
};

veer::GoalId send_action_goal(NavClient& client, GoalSeen& seen, double x, double y,
                              const std::string& frame = "map", double qw = 1.0) {
  NavigateToPose::Goal g;
  g.pose().header().frame_id(frame);
  g.pose().pose().position().x(x);
  g.pose().pose().position().y(y);
  g.pose().pose().orientation().w(qw);
  NavClient::SendGoalOptions o;
  o.goal_response = [&seen](const NavClient::GoalAnswer& a) { seen.answer = a; };
  o.feedback = [&seen](const veer::GoalId&, const NavigateToPose::Feedback& f) {
    seen.feedback.push_back(f);
  };
  o.result = [&seen](const NavClient::WrappedResult& r) { seen.result = r; };
  return client.async_send_goal(g, o);
}

TEST(NavigatorAction, GoalFeedbackAndSuccess) {
  Rig rig;
  rig.offer_costmaps();
  auto client = veer::create_action_client<NavigateToPose>(*rig.node, "/navigate_to_pose");
  ASSERT_TRUE(client->action_server_is_ready());
  GoalSeen seen;
  send_action_goal(*client, seen, 1.5, 0.0, "map", 0.0);
  rig.advance(0.2);
  ASSERT_TRUE(seen.answer.has_value());
  EXPECT_TRUE(seen.answer->accepted);
  EXPECT_EQ(rig.last().state(), C::PLANNING);
  rig.send_plan(1.5, 0.0);
  rig.advance(0.5);
  ASSERT_FALSE(seen.feedback.empty());
  EXPECT_NEAR(seen.feedback.back().distance_remaining(), 1.5, 1e-3);
  EXPECT_EQ(seen.feedback.back().current_pose().header().frame_id(), "map");
  for (int i = 0; i < 14; ++i) {
    rig.pose.x += 0.1;
    rig.advance(0.1);
  }
  ASSERT_TRUE(seen.result.has_value());
  EXPECT_EQ(seen.result->status, veer::GoalStatus::Succeeded);
  EXPECT_EQ(seen.result->result.error_code(), E::kNone);
  // While driving (1 m/s here) the feedback estimated the time left, counted the time spent,
  // and the distance shrank.
  bool estimated = false;
  for (const auto& f : seen.feedback) estimated |= f.estimated_time_remaining().sec() > 0 ||
                                                   f.estimated_time_remaining().nanosec() > 0;
  EXPECT_TRUE(estimated);
  EXPECT_LT(seen.feedback.back().distance_remaining(), 0.5f);
  EXPECT_GT(seen.feedback.back().navigation_time().sec(), 0);
  EXPECT_EQ(seen.feedback.back().number_of_recoveries(), 0);
}

TEST(NavigatorAction, CancelStopsTheRobotAndEndsCanceled) {
  Rig rig;
  rig.offer_costmaps();
  auto client = veer::create_action_client<NavigateToPose>(*rig.node, "/navigate_to_pose");
  GoalSeen seen;
  const veer::GoalId id = send_action_goal(*client, seen, 1.5, 0.0);
  rig.advance(0.1);
  rig.send_plan(1.5, 0.0);
  rig.advance(0.2);
  ASSERT_EQ(rig.last().state(), C::CONTROLLING);
  std::optional<int8_t> code;
  client->async_cancel_goal(id, [&code](const action_msgs::srv::CancelGoal_Response& r) {
    code = r.return_code();
  });
  rig.advance(0.1);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 0);
  // The status leaves CONTROLLING, so the controller stops driving.
  EXPECT_EQ(rig.last().state(), C::STOPPED);
  ASSERT_TRUE(seen.result.has_value());
  EXPECT_EQ(seen.result->status, veer::GoalStatus::Canceled);
}

TEST(NavigatorAction, BadGoalsEndAbortedWithNav2sCodes) {
  Rig rig;
  rig.offer_costmaps();
  auto client = veer::create_action_client<NavigateToPose>(*rig.node, "/navigate_to_pose");
  const struct {
    double x;
    const char* frame;
    uint16_t code;
  } cases[] = {{std::nan(""), "map", E::kGoalOutsideMap},
               {1.0, "no_such_frame", E::kTfError},
               {9.0, "map", E::kGoalOutsideMap},
               {2.5, "map", E::kGoalOccupied},
               {-2.5, "map", E::kGoalOccupied}};
  for (const auto& c : cases) {
    GoalSeen seen;
    send_action_goal(*client, seen, c.x, 0.0, c.frame);
    rig.advance(0.8);  // past goal_wait_s
    ASSERT_TRUE(seen.result.has_value()) << c.x << " " << c.frame;
    EXPECT_EQ(seen.result->status, veer::GoalStatus::Aborted) << c.x << " " << c.frame;
    EXPECT_EQ(seen.result->result.error_code(), c.code) << c.x << " " << c.frame;
    EXPECT_NE(seen.result->result.error_msg().find("goal rejected"), std::string::npos)
        << seen.result->result.error_msg();
  }
  EXPECT_FALSE(rig.saw(C::PLANNING));
}

TEST(NavigatorAction, ANewGoalPreemptsAndGoalPoseIsTheSameAsAGoal) {
  Rig rig;
  rig.offer_costmaps();
  auto client = veer::create_action_client<NavigateToPose>(*rig.node, "/navigate_to_pose");
  GoalSeen first;
  send_action_goal(*client, first, 3.5, 1.0);
  rig.advance(0.2);
  GoalSeen second;
  const veer::GoalId id = send_action_goal(*client, second, -1.0, 1.0);
  rig.advance(0.2);
  ASSERT_TRUE(first.result.has_value());
  EXPECT_EQ(first.result->status, veer::GoalStatus::Aborted);
  EXPECT_EQ(client->last_status(id), veer::GoalStatus::Executing);
  // A pose on goal_pose becomes a navigate_to_pose goal too: it preempts the action's goal.
  rig.send_goal(1.0, -1.0);
  rig.advance(0.2);
  ASSERT_TRUE(second.result.has_value());
  EXPECT_EQ(second.result->status, veer::GoalStatus::Aborted);
  EXPECT_EQ(second.result->result.error_msg(), "preempted by a new goal");
  EXPECT_DOUBLE_EQ(rig.last().goal().pose().position().x(), 1.0);
  EXPECT_EQ(rig.last().state(), C::PLANNING);
}

TEST(NavigatorAction, AbortsCarryTheCodeOfWhy) {
  Rig rig;
  rig.offer_costmaps();
  auto client = veer::create_action_client<NavigateToPose>(*rig.node, "/navigate_to_pose");
  GoalSeen seen;
  send_action_goal(*client, seen, 1.5, 1.5);
  rig.advance(3.5);  // plan_timeout 3 s and no planner
  ASSERT_TRUE(seen.result.has_value());
  EXPECT_EQ(seen.result->status, veer::GoalStatus::Aborted);
  EXPECT_EQ(seen.result->result.error_code(), E::kPlannerTimeout);
  EXPECT_NE(seen.result->result.error_msg().find("no plan from the planner"), std::string::npos);
}

TEST(Nav2ErrorCodes, EveryReasonOfTheNavigatorMapsToItsCode) {
  EXPECT_EQ(veer::nav::abort_error_code("the planner gave up: no path"), E::kNoValidPath);
  EXPECT_EQ(veer::nav::abort_error_code("no plan from the planner within 3 s"), E::kPlannerTimeout);
  EXPECT_EQ(veer::nav::abort_error_code(
                "the controller found no admissible velocity for 3 s; gave up after 4 recoveries"),
            E::kPatienceExceeded);
  EXPECT_EQ(veer::nav::abort_error_code(
                "no progress: the robot moved less than 0.5 m in 10 s; gave up after 4 recoveries"),
            E::kFailedToMakeProgress);
  EXPECT_EQ(veer::nav::abort_error_code("a sensor fault stopped the controller for 30 s: x"),
            E::kNoValidControl);
  EXPECT_EQ(veer::nav::goal_error_code("there is no global costmap '/g' to check the goal against"),
            E::kPlannerUnknown);
}

TEST(NavigatorLifecycle, DeactivatedItStopsTheRobotAndRejectsGoals) {
  veer::testing::DomainLease domain;
  Rig rig({}, true);  // the lifecycle services need DDS
  rig.offer_costmaps();
  auto client = veer::create_action_client<NavigateToPose>(*rig.node, "/navigate_to_pose");
  GoalSeen seen;
  send_action_goal(*client, seen, 1.5, 0.0);
  rig.advance(0.1);
  rig.send_plan(1.5, 0.0);
  rig.advance(0.2);
  ASSERT_EQ(rig.last().state(), C::CONTROLLING);

  // Deactivate (transition 4); the rig's executor runs the service while sim time advances.
  ASSERT_TRUE(veer_navigator_test::change_state("/navigator", 4, [&] { rig.advance(0.01); }));
  rig.advance(0.1);
  // The status left CONTROLLING at once: the controller stops the robot on it.
  EXPECT_EQ(rig.last().state(), C::STOPPED);
  ASSERT_TRUE(seen.result.has_value());
  EXPECT_EQ(seen.result->status, veer::GoalStatus::Aborted);
  EXPECT_EQ(seen.result->result.error_msg(), "the navigator was deactivated");
  GoalSeen refused;
  send_action_goal(*client, refused, 1.0, 0.0);
  rig.advance(0.1);
  ASSERT_TRUE(refused.answer.has_value());
  EXPECT_FALSE(refused.answer->accepted);
}

// ------------------------------------------------------------------ pose sequences

// Poses at each (x, y) in map, orientation all zeros: any heading.
std::vector<geometry_msgs::msg::PoseStamped> map_poses(
    std::initializer_list<std::pair<double, double>> xy) {
  std::vector<geometry_msgs::msg::PoseStamped> poses;
  for (const auto& [x, y] : xy) {
    geometry_msgs::msg::PoseStamped p;
    p.header().frame_id("map");
    p.pose().position().x(x);
    p.pose().position().y(y);
    poses.push_back(p);
  }
  return poses;
}

// The planner's plan to (x, y) comes, and the robot gets there.
void arrive(Rig& rig, double x, double y) {
  rig.send_plan(x, y);
  rig.advance(0.2);
  rig.pose.x = x;
  rig.pose.y = y;
  rig.advance(0.3);
}

TEST(NavigatorFollowWaypoints, DrivesEachInTurnAndRecordsTheMissedOnes) {
  using FollowWaypoints = nav2_msgs::action::FollowWaypoints;
  Rig rig;
  rig.offer_costmaps();
  auto client = veer::create_action_client<FollowWaypoints>(*rig.node, "/follow_waypoints");
  ASSERT_TRUE(client->action_server_is_ready());
  FollowWaypoints::Goal goal;
  goal.poses(map_poses({{1.0, 0.0}, {2.5, 0.0}, {1.0, 1.0}}));
  std::vector<uint32_t> waypoints;
  std::optional<veer::ActionClient<FollowWaypoints>::WrappedResult> result;
  veer::ActionClient<FollowWaypoints>::SendGoalOptions o;
  o.feedback = [&](const veer::GoalId&, const FollowWaypoints::Feedback& f) {
    if (waypoints.empty() || waypoints.back() != f.current_waypoint()) {
      waypoints.push_back(f.current_waypoint());
    }
  };
  o.result = [&](const veer::ActionClient<FollowWaypoints>::WrappedResult& r) { result = r; };
  client->async_send_goal(goal, o);
  rig.advance(0.2);
  ASSERT_EQ(rig.last().state(), C::PLANNING);
  arrive(rig, 1.0, 0.0);
  // Waypoint 1 is in the obstacle: refused (missed), and waypoint 2 follows.
  rig.advance(0.8);
  ASSERT_EQ(rig.last().state(), C::PLANNING) << rig.last().reason();
  EXPECT_DOUBLE_EQ(rig.last().goal().pose().position().y(), 1.0);
  arrive(rig, 1.0, 1.0);
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->status, veer::GoalStatus::Succeeded);
  ASSERT_EQ(result->result.missed_waypoints().size(), 1u);
  EXPECT_EQ(result->result.missed_waypoints()[0].index(), 1u);
  EXPECT_EQ(result->result.missed_waypoints()[0].error_code(), E::kGoalOccupied);
  EXPECT_EQ(waypoints, (std::vector<uint32_t>{0, 1, 2}));
}

TEST(NavigatorFollowWaypoints, ACancelStopsTheWaypointAndEndsCanceled) {
  using FollowWaypoints = nav2_msgs::action::FollowWaypoints;
  Rig rig;
  rig.offer_costmaps();
  auto client = veer::create_action_client<FollowWaypoints>(*rig.node, "/follow_waypoints");
  FollowWaypoints::Goal goal;
  geometry_msgs::msg::PoseStamped p;
  p.header().frame_id("map");
  p.pose().position().x(1.5);
  goal.poses().push_back(p);
  std::optional<veer::ActionClient<FollowWaypoints>::WrappedResult> result;
  veer::ActionClient<FollowWaypoints>::SendGoalOptions o;
  o.result = [&](const veer::ActionClient<FollowWaypoints>::WrappedResult& r) { result = r; };
  const veer::GoalId id = client->async_send_goal(goal, o);
  rig.advance(0.1);
  rig.send_plan(1.5, 0.0);
  rig.advance(0.2);
  ASSERT_EQ(rig.last().state(), C::CONTROLLING);
  client->async_cancel_goal(id, nullptr);
  rig.advance(0.3);
  EXPECT_EQ(rig.last().state(), C::STOPPED);
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->status, veer::GoalStatus::Canceled);

  FollowWaypoints::Goal empty;
  std::optional<veer::ActionClient<FollowWaypoints>::WrappedResult> refused;
  o.result = [&](const veer::ActionClient<FollowWaypoints>::WrappedResult& r) { refused = r; };
  client->async_send_goal(empty, o);
  rig.advance(0.1);
  ASSERT_TRUE(refused.has_value());
  EXPECT_EQ(refused->status, veer::GoalStatus::Aborted);
  EXPECT_EQ(refused->result.error_code(), 600);  // FollowWaypoints' UNKNOWN
}

TEST(NavigatorThroughPoses, DrivesToEachInTurnWithFeedbackAndAbortsOnAFailure) {
  using Through = nav2_msgs::action::NavigateThroughPoses;
  Rig rig;
  rig.offer_costmaps();
  auto client = veer::create_action_client<Through>(*rig.node, "/navigate_through_poses");
  ASSERT_TRUE(client->action_server_is_ready());
  auto goal_of = [](std::initializer_list<std::pair<double, double>> xy) {
    Through::Goal goal;
    goal.poses(map_poses(xy));
    return goal;
  };
  std::vector<int16_t> remaining;
  std::optional<veer::ActionClient<Through>::WrappedResult> result;
  veer::ActionClient<Through>::SendGoalOptions o;
  o.feedback = [&](const veer::GoalId&, const Through::Feedback& f) {
    if (remaining.empty() || remaining.back() != f.number_of_poses_remaining()) {
      remaining.push_back(f.number_of_poses_remaining());
    }
  };
  o.result = [&](const veer::ActionClient<Through>::WrappedResult& r) { result = r; };
  client->async_send_goal(goal_of({{1.0, 0.0}, {1.0, 1.0}}), o);
  rig.advance(0.2);
  ASSERT_EQ(rig.last().state(), C::PLANNING);
  arrive(rig, 1.0, 0.0);
  ASSERT_EQ(rig.last().state(), C::PLANNING) << rig.last().reason();
  EXPECT_DOUBLE_EQ(rig.last().goal().pose().position().y(), 1.0);
  arrive(rig, 1.0, 1.0);
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->status, veer::GoalStatus::Succeeded) << result->result.error_msg();
  EXPECT_EQ(remaining, (std::vector<int16_t>{1, 0}));

  // The second pose is in the obstacle: the goal ends there, with its code.
  result.reset();
  client->async_send_goal(goal_of({{1.0, 0.5}, {2.5, 0.0}, {1.0, 1.0}}), o);
  rig.advance(0.2);
  arrive(rig, 1.0, 0.5);
  rig.advance(0.8);
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->status, veer::GoalStatus::Aborted);
  EXPECT_EQ(result->result.error_code(), E::kGoalOccupied);
  EXPECT_EQ(result->result.error_msg().rfind("pose 1: ", 0), 0u) << result->result.error_msg();

  result.reset();
  client->async_send_goal(Through::Goal{}, o);
  rig.advance(0.1);
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->status, veer::GoalStatus::Aborted);
}

}  // namespace
