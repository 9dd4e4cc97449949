// The Simulator component: what it publishes in lockstep and in real time, how it takes
// commands, and how it reports bad parameters and bad worlds.
#include "simulator.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>

#include "veer_runtime/error.hpp"
#include "veer_runtime/parameter_file.hpp"
#include "veer_runtime/testing.hpp"

namespace veer_sim {
namespace {

const std::string kRoom = std::string(VEER_SIM_TEST_DATA_DIR) + "/room.yaml";

std::shared_ptr<veer::Context> local_context() {
  veer::ContextOptions o;
  o.dds_enabled = false;
  return veer::Context::create(o);
}

veer::ComponentOptions options(const std::shared_ptr<veer::Context>& context,
                               std::vector<std::string> params) {
  veer::ComponentOptions o;
  o.context = context;
  o.node = veer::testing::node_options("simulator");
  o.node.parameter_overrides = veer::parse_command_line_overrides(params);
  return o;
}

// Counts what the simulator publishes, in the same process.
struct Probe {
  explicit Probe(const std::shared_ptr<veer::Context>& context)
      : node(context, veer::testing::node_options("probe")) {
    scan = node.create_subscription<sensor_msgs::msg::LaserScan>(
        "/scan", veer::qos::sensor_data(), [this](const sensor_msgs::msg::LaserScan& m) {
          std::lock_guard<std::mutex> lock(mutex);
          ++scans;
          last_scan = m;
        });
    odom = node.create_subscription<nav_msgs::msg::Odometry>(
        "/odom", veer::qos::default_profile(), [this](const nav_msgs::msg::Odometry& m) {
          last_odom_v = m.twist().twist().linear().x();
          ++odoms;
        });
    clock = node.create_subscription<rosgraph_msgs::msg::Clock>(
        "/clock", veer::qos::clock(), [this](const rosgraph_msgs::msg::Clock& m) {
          last_clock_ns = veer::Time::from_msg(m.clock().sec(), m.clock().nanosec()).ns;
        });
    status = node.create_subscription<veer_msgs::msg::SimulationStatus>(
        "/sim/status", veer::QoS{}.transient_local().keep_last(1),
        [this](const veer_msgs::msg::SimulationStatus& m) {
          last_outcome = m.outcome();
          ++statuses;
        });
    markers = node.create_subscription<visualization_msgs::msg::MarkerArray>(
        "/sim/obstacles", veer::qos::default_profile(),
        [this](const visualization_msgs::msg::MarkerArray& m) { marker_count = m.markers().size(); });
    listener = std::make_unique<veer::TransformListener>(node, buffer);
    cmd = node.create_publisher<geometry_msgs::msg::Twist>("/cmd_vel", veer::qos::default_profile());
    nav = node.create_publisher<veer_msgs::msg::NavigationStatus>("/navigation/status",
                                                                  veer::qos::default_profile());
  }
  void send(double v, double w) {
    geometry_msgs::msg::Twist m;
    m.linear().x(v);
    m.angular().z(w);
    cmd->publish(m);
  }

  veer::Node node;
  std::mutex mutex;
  std::atomic<int> scans{0}, odoms{0}, statuses{0};
  std::atomic<double> last_odom_v{-1.0};
  std::atomic<int64_t> last_clock_ns{-1};
  std::atomic<int> last_outcome{-1};
  std::atomic<size_t> marker_count{0};
  sensor_msgs::msg::LaserScan last_scan;
  veer::TransformBuffer buffer;
  std::unique_ptr<veer::TransformListener> listener;
  std::shared_ptr<veer::Subscription<sensor_msgs::msg::LaserScan>> scan;
  std::shared_ptr<veer::Subscription<nav_msgs::msg::Odometry>> odom;
  std::shared_ptr<veer::Subscription<rosgraph_msgs::msg::Clock>> clock;
  std::shared_ptr<veer::Subscription<veer_msgs::msg::SimulationStatus>> status;
  std::shared_ptr<veer::Subscription<visualization_msgs::msg::MarkerArray>> markers;
  std::shared_ptr<veer::Publisher<geometry_msgs::msg::Twist>> cmd;
  std::shared_ptr<veer::Publisher<veer_msgs::msg::NavigationStatus>> nav;
};

void step(Simulator& sim, veer::Context& context, int n) {
  for (int i = 0; i < n; ++i) {
    sim.step();
    context.executor().spin_until_idle();
  }
}

TEST(SimulatorComponent, LockstepPublishesAtTheConfiguredRates) {
  auto context = local_context();
  Probe probe(context);
  Simulator sim(options(context, {"world_file:=" + kRoom, "lockstep:=true"}));
  context->executor().spin_until_idle();
  EXPECT_EQ(probe.scans, 1) << "the data of time zero";
  step(sim, *context, 100);  // One second.
  EXPECT_EQ(probe.last_clock_ns, 1'000'000'000);
  EXPECT_EQ(probe.scans, 26);
  EXPECT_EQ(probe.odoms, 51);
  EXPECT_EQ(context->time_source()->sim_now().ns, 1'000'000'000);
  EXPECT_EQ(probe.last_outcome, veer_msgs::msg::SimulationStatus_Constants::RUNNING);
  EXPECT_EQ(probe.marker_count, 6u) << "post, 4 walls, the moving box";
  {
    std::lock_guard<std::mutex> lock(probe.mutex);
    EXPECT_EQ(probe.last_scan.header().frame_id(), "laser");
    EXPECT_EQ(probe.last_scan.ranges().size(), 1440u);
    EXPECT_FLOAT_EQ(probe.last_scan.range_min(), 0.5f);
    EXPECT_FLOAT_EQ(probe.last_scan.range_max(), 35.0f);
  }
  // tf: odom -> base_link (identity at rest) and the static base_link -> laser.
  const auto laser = probe.buffer.lookup("base_link", "laser", veer::Time{0});
  EXPECT_NEAR(laser.transform.translation().z(), 0.2, 1e-12);
  const auto odom = probe.buffer.lookup("odom", "base_link", veer::Time{0});
  EXPECT_NEAR(odom.transform.translation().norm(), 0.0, 1e-12);
  EXPECT_FALSE(probe.buffer.can_transform("map", "base_link", veer::Time{0}))
      << "no map -> odom without fake_localization";
}

TEST(SimulatorComponent, FollowsCommandsAndBrakesAfterTheTimeout) {
  auto context = local_context();
  Probe probe(context);
  Simulator sim(options(context, {"world_file:=" + kRoom, "lockstep:=true",
                                  "fake_localization:=true", "laser.noise_stddev:=0.0"}));
  for (int i = 0; i < 20; ++i) {  // 2 s of commands at 10 Hz.
    probe.send(0.3, 0.0);
    step(sim, *context, 10);
  }
  const double v = sim.simulation().robot().v();
  EXPECT_NEAR(v, 0.3, 1e-9);
  step(sim, *context, 150);  // No command for 1.5 s: after 0.5 s it brakes at 0.3 m/s^2.
  EXPECT_EQ(sim.simulation().robot().v(), 0.0);
  // map -> base_link is the ground truth.
  const auto truth = sim.simulation().ground_truth();
  const auto map_base = probe.buffer.lookup("map", "base_link", veer::Time{0});
  EXPECT_NEAR(map_base.transform.translation().x(), truth.x, 1e-6);
  EXPECT_NEAR(map_base.transform.translation().y(), truth.y, 1e-6);
  EXPECT_GT(truth.x, 1.5);
}

TEST(SimulatorComponent, ANavigatorAbortEndsTheRun) {
  auto context = local_context();
  Probe probe(context);
  Simulator sim(options(context, {"world_file:=" + kRoom, "lockstep:=true"}));
  step(sim, *context, 10);
  veer_msgs::msg::NavigationStatus m;
  m.state(veer_msgs::msg::NavigationStatus_Constants::ABORTED);
  m.reason("no path to the goal");
  probe.nav->publish(m);
  context->executor().spin_until_idle();
  EXPECT_EQ(sim.simulation().outcome(), veer::sim::Outcome::Aborted);
  EXPECT_NE(sim.simulation().outcome_reason().find("no path to the goal"), std::string::npos);
  EXPECT_EQ(probe.last_outcome, veer_msgs::msg::SimulationStatus_Constants::ABORTED);
  EXPECT_FALSE(sim.step());
}

TEST(SimulatorComponent, TheBarnLaserByParameters) {
  auto context = local_context();
  Probe probe(context);
  Simulator sim(options(context, {"world_file:=" + kRoom, "lockstep:=true", "laser.beams:=720",
                                  "laser.angle_min:=-2.356194490192345",
                                  "laser.angle_max:=2.356194490192345", "laser.range_min:=0.1",
                                  "laser.range_max:=30.0", "laser.rate_hz:=10.0"}));
  step(sim, *context, 100);
  EXPECT_EQ(probe.scans, 11);
  std::lock_guard<std::mutex> lock(probe.mutex);
  EXPECT_EQ(probe.last_scan.ranges().size(), 720u);
  EXPECT_NEAR(probe.last_scan.angle_increment(), 4.71238898 / 719, 1e-6);
}

TEST(SimulatorComponent, RealTimeStepsOnItsOwnOverDds) {
  veer::testing::DomainLease lease;
  auto sim_context = veer::Context::create();
  auto observer_context = veer::Context::create();
  Probe probe(observer_context);
  veer::testing::Spinner observer_spinner(*observer_context);
  Simulator sim(options(sim_context, {"world_file:=" + kRoom, "real_time_factor:=2.0"}));
  veer::testing::Spinner sim_spinner(*sim_context);
  // Another process-like participant sees sim time move and scans arrive.
  EXPECT_TRUE(veer::testing::wait_until([&] { return probe.last_clock_ns > 500'000'000; }));
  EXPECT_TRUE(veer::testing::wait_until([&] { return probe.scans >= 5; }));
}

TEST(SimulatorComponent, RealTimeGoesOnAfterTheOutcome) {
  auto context = local_context();
  Probe probe(context);
  Simulator sim(options(context, {"world_file:=" + kRoom, "real_time_factor:=4.0"}));
  veer::testing::Spinner spinner(*context);
  // The navigator gives up before the robot moves.
  veer_msgs::msg::NavigationStatus m;
  m.state(veer_msgs::msg::NavigationStatus_Constants::ABORTED);
  m.reason("no path to the goal");
  probe.nav->publish(m);
  ASSERT_TRUE(veer::testing::wait_until([&] {
    return probe.last_outcome == veer_msgs::msg::SimulationStatus_Constants::ABORTED;
  }));
  const int64_t end_ns = probe.last_clock_ns;
  const int statuses = probe.statuses;
  const int odoms = probe.odoms;
  const int scans = probe.scans;
  // Sim time, odometry, scans and the status go on, and the robot follows commands, so a
  // stack can end its own goal.
  EXPECT_TRUE(veer::testing::wait_until([&] {
    probe.send(0.3, 0.0);
    return probe.last_odom_v > 0.2 && probe.last_clock_ns > end_ns + 2'500'000'000;
  }));
  EXPECT_GE(probe.statuses, statuses + 2) << "sim/status at 1 Hz";
  EXPECT_GE(probe.odoms, odoms + 50);
  EXPECT_GE(probe.scans, scans + 25);
  EXPECT_EQ(probe.last_outcome, veer_msgs::msg::SimulationStatus_Constants::ABORTED);
  EXPECT_TRUE(probe.buffer.can_transform("odom", "base_link", veer::Time{end_ns + 2'000'000'000}))
      << "tf goes on";
}

void expect_config_error(std::vector<std::string> params, const std::string& fragment) {
  auto context = local_context();
  try {
    Simulator sim(options(context, std::move(params)));
    ADD_FAILURE() << "no error; expected one mentioning " << fragment;
  } catch (const veer::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(SimulatorComponent, BadParametersAndWorldsAreNamed) {
  expect_config_error({}, "'world_file' is required");
  expect_config_error({"world_file:=/nonexistent/world.yaml"}, "/nonexistent/world.yaml");
  expect_config_error({"world_file:=" + std::string(VEER_SIM_TEST_DATA_DIR) + "/bad_world.yaml"},
                      "bad_world.yaml:6: 'obstacles[0].radius'");
  expect_config_error({"world_file:=" + kRoom, "robot.footprint:=[0.1, 0.2, 0.3]"},
                      "robot.footprint");
  expect_config_error({"world_file:=" + kRoom, "physics_rate_hz:=0.0"}, "physics_rate_hz");
  expect_config_error({"world_file:=" + kRoom, "physics_rate_hz:=20.0", "odometry.rate_hz:=10.0"},
                      "laser.rate_hz");
  expect_config_error({"world_file:=" + kRoom, "laser.angle_min:=1.0", "laser.angle_max:=0.5"},
                      "angle_max");
}

}  // namespace
}  // namespace veer_sim
