// Kidnapping the robot: Simulation::teleport and the Simulator's sim/teleport topic.
#include <gtest/gtest.h>

#include <cmath>

#include "simulator.hpp"
#include "veer_runtime/parameter_file.hpp"
#include "veer_runtime/testing.hpp"
#include "veer_sim/simulation.hpp"
#include "veer_sim/world_loader.hpp"

namespace veer::sim {
namespace {

// A 10 m x 6 m room with walls and a post at (5, 3); start (1, 3), goal (8, 3).
World room() {
  return parse_world("name: room\nbounds: {xmin: 0, ymin: 0, xmax: 10, ymax: 6}\nwalls: true\n"
                     "robot: {start: {x: 1.0, y: 3.0, yaw: 0.0}}\n"
                     "goal: {x: 8.0, y: 3.0, xy_tolerance: 0.25}\n"
                     "limits: {time_s: 60}\n"
                     "obstacles:\n  - {type: circle, x: 5.0, y: 3.0, radius: 0.5}\n",
                     "room.yaml");
}

SimulationConfig quiet_config() {
  SimulationConfig c;
  c.laser.noise_stddev = 0.0;
  return c;
}

void drive(Simulation& sim, double v, double w, int steps) {
  for (int i = 0; i < steps && !sim.finished(); ++i) {
    sim.set_command(v, w);
    sim.step();
  }
}

TEST(Teleport, MovesTheTruthButNotTheOdometry) {
  Simulation sim(room(), quiet_config());
  drive(sim, 0.3, 0.0, 200);  // 2 s forward.
  const Pose2D odom_before = sim.odometry().pose();
  const double path_before = sim.path_length();
  ASSERT_GT(odom_before.x, 0.3);
  std::string why = "stale";
  ASSERT_TRUE(sim.teleport({3.0, 1.5, 1.0}, &why)) << why;
  EXPECT_TRUE(why.empty());
  EXPECT_EQ(sim.teleports(), 1);
  ASSERT_TRUE(sim.last_teleport_time());
  EXPECT_DOUBLE_EQ(*sim.last_teleport_time(), sim.time());
  EXPECT_DOUBLE_EQ(sim.ground_truth().x, 3.0);
  EXPECT_DOUBLE_EQ(sim.ground_truth().y, 1.5);
  EXPECT_DOUBLE_EQ(sim.ground_truth().yaw, 1.0);
  EXPECT_EQ(sim.robot().v(), 0.0) << "set down at rest";
  // Odometry does not see the jump, nor does the path length.
  EXPECT_EQ(sim.odometry().pose().x, odom_before.x);
  EXPECT_EQ(sim.odometry().pose().y, odom_before.y);
  EXPECT_EQ(sim.path_length(), path_before);
  // Driving on, the truth moves from the new pose (heading 1 rad) while odometry integrates
  // the same motion on from where it was (heading 0).
  drive(sim, 0.3, 0.0, 200);
  EXPECT_GT(sim.ground_truth().y, 1.5 + 0.2);
  EXPECT_NEAR(sim.odometry().pose().y, odom_before.y, 1e-9);
  EXPECT_GT(sim.odometry().pose().x, odom_before.x + 0.2);
  // The laser sees the new place: straight up from (x, 1.5) towards the top wall.
  EXPECT_FALSE(sim.finished());
}

TEST(Teleport, IntoAnObstacleOrOutsideIsRefused) {
  Simulation sim(room(), quiet_config());
  std::string why;
  EXPECT_FALSE(sim.teleport({5.0, 3.0, 0.0}, &why));
  EXPECT_NE(why.find("obstacle 0"), std::string::npos) << why;
  EXPECT_FALSE(sim.teleport({5.6, 3.0, 0.0}, &why)) << "the footprint reaches the post";
  EXPECT_NE(why.find("obstacle 0"), std::string::npos) << why;
  EXPECT_FALSE(sim.teleport({0.1, 3.0, 0.0}, &why));
  EXPECT_NE(why.find("left wall"), std::string::npos) << why;
  EXPECT_FALSE(sim.teleport({12.0, 3.0, 0.0}, &why));
  EXPECT_NE(why.find("outside the world"), std::string::npos) << why;
  EXPECT_FALSE(sim.teleport({std::nan(""), 3.0, 0.0}, &why));
  EXPECT_NE(why.find("not finite"), std::string::npos) << why;
  EXPECT_EQ(sim.teleports(), 0);
  EXPECT_FALSE(sim.last_teleport_time());
  EXPECT_DOUBLE_EQ(sim.ground_truth().x, 1.0) << "a refused teleport leaves the robot";
  EXPECT_FALSE(sim.finished());
}

TEST(Teleport, OntoTheGoalSucceedsAndAfterTheEndIsRefused) {
  Simulation sim(room(), quiet_config());
  ASSERT_TRUE(sim.teleport({8.0, 3.1, 0.0}));
  EXPECT_EQ(sim.outcome(), Outcome::Succeeded);
  std::string why;
  EXPECT_FALSE(sim.teleport({2.0, 2.0, 0.0}, &why));
  EXPECT_NE(why.find("over"), std::string::npos) << why;
}

TEST(Teleport, TheYawIsWrapped) {
  Simulation sim(room(), quiet_config());
  ASSERT_TRUE(sim.teleport({2.0, 2.0, 7.0}));
  EXPECT_NEAR(sim.ground_truth().yaw, 7.0 - 2.0 * M_PI, 1e-12);
}

}  // namespace
}  // namespace veer::sim

namespace veer_sim {
namespace {

const std::string kRoom = std::string(VEER_SIM_TEST_DATA_DIR) + "/room.yaml";

geometry_msgs::msg::PoseStamped pose_msg(const std::string& frame, double x, double y,
                                         double yaw) {
  geometry_msgs::msg::PoseStamped m;
  m.header().frame_id(frame);
  m.pose().position().x(x);
  m.pose().position().y(y);
  m.pose().orientation().z(std::sin(0.5 * yaw));
  m.pose().orientation().w(std::cos(0.5 * yaw));
  return m;
}

TEST(SimulatorTeleport, TheTopicKidnapsTheRobot) {
  veer::ContextOptions co;
  co.dds_enabled = false;
  auto context = veer::Context::create(co);
  veer::Node probe(context, veer::testing::node_options("probe"));
  auto pub = probe.create_publisher<geometry_msgs::msg::PoseStamped>(
      "/sim/teleport", veer::qos::default_profile());
  veer::TransformBuffer buffer;
  veer::TransformListener listener(probe, buffer);
  veer::ComponentOptions o;
  o.context = context;
  o.node = veer::testing::node_options("simulator");
  o.node.parameter_overrides = veer::parse_command_line_overrides(
      {"world_file:=" + kRoom, "lockstep:=true", "fake_localization:=true"});
  Simulator sim(o);
  for (int i = 0; i < 10; ++i) {
    sim.step();
    context->executor().spin_until_idle();
  }
  // Into the post at (5, 5), outside the world, in the wrong frame: refused.
  pub->publish(pose_msg("map", 5.0, 5.0, 0.0));
  pub->publish(pose_msg("map", 20.0, 3.0, 0.0));
  pub->publish(pose_msg("odom", 3.0, 2.0, 0.0));
  context->executor().spin_until_idle();
  EXPECT_EQ(sim.simulation().teleports(), 0);
  EXPECT_DOUBLE_EQ(sim.simulation().ground_truth().x, 1.0);
  // A free place: taken, and odometry still at the start.
  pub->publish(pose_msg("map", 3.0, 2.0, 0.5));
  context->executor().spin_until_idle();
  EXPECT_EQ(sim.simulation().teleports(), 1);
  EXPECT_NEAR(sim.simulation().ground_truth().x, 3.0, 1e-12);
  EXPECT_NEAR(sim.simulation().ground_truth().y, 2.0, 1e-12);
  EXPECT_NEAR(sim.simulation().ground_truth().yaw, 0.5, 1e-12);
  for (int i = 0; i < 2; ++i) {
    sim.step();
    context->executor().spin_until_idle();
  }
  const auto odom = buffer.lookup("odom", "base_link", veer::Time{0});
  EXPECT_NEAR(odom.transform.translation().norm(), 0.0, 1e-9) << "odometry did not move";
  // Fake localization follows the truth (it is the ground truth by definition).
  const auto map_base = buffer.lookup("map", "base_link", veer::Time{0});
  EXPECT_NEAR(map_base.transform.translation().x(), 3.0, 1e-6);
  // The public call says why it refuses.
  std::string why;
  EXPECT_FALSE(sim.teleport({0.05, 3.0, 0.0}, &why));
  EXPECT_NE(why.find("wall"), std::string::npos) << why;
}

}  // namespace
}  // namespace veer_sim
