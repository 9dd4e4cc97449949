// The DwaController component on sim time, in one process: it stops and says why when an
// input is missing or stale, and drives once everything is there.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <geometry_msgs/msg/pose_stamped.hpp>
#include <geometry_msgs/msg/twist.hpp>
#include <nav_msgs/msg/odometry.hpp>
#include <sensor_msgs/msg/laser_scan.hpp>
#include <veer_msgs/msg/dwa_diagnostics.hpp>

#include "veer_costmap/costmap_registry.hpp"
#include "veer_costmap/costmap_snapshot.hpp"
#include "veer_runtime/component_loader.hpp"
#include "veer_runtime/container.hpp"
#include "veer_runtime/tf.hpp"
#include "veer_runtime/testing.hpp"

namespace {

struct Rig {
  Rig() {
    veer::ContextOptions o;
    o.dds_enabled = false;
    context = veer::Context::create(o);
    context->time_source()->set_active(true);
    context->time_source()->set_sim_time(veer::Time::from_seconds(1.0));
    container = std::make_unique<veer::Container>(context);
    veer::ComponentSpec spec;
    spec.package = "";  // linked into the test: the class is registered already
    spec.plugin = "veer_dwa::DwaController";
    spec.name = "dwa_controller";
    spec.parameters = veer::parse_command_line_overrides({"use_sim_time:=true", "costmap:=/test_costmap"});
    container->load(spec);
    node = std::make_unique<veer::Node>(context, veer::testing::node_options("probe"));
    cmd = node->create_subscription<geometry_msgs::msg::Twist>(
        "/cmd_vel", veer::qos::default_profile(), [this](const geometry_msgs::msg::Twist& m) {
          ++commands;
          last_v = m.linear().x();
        });
    diag = node->create_subscription<veer_msgs::msg::DwaDiagnostics>(
        "/dwa/diagnostics", veer::qos::default_profile(),
        [this](const veer_msgs::msg::DwaDiagnostics& m) { reason = m.stop_reason(); });
    odom = node->create_publisher<nav_msgs::msg::Odometry>("/odom", veer::qos::default_profile());
    scan = node->create_publisher<sensor_msgs::msg::LaserScan>("/scan", veer::qos::sensor_data());
    goal = node->create_publisher<geometry_msgs::msg::PoseStamped>("/goal_pose", veer::qos::default_profile());
    tf = std::make_unique<veer::TransformBroadcaster>(*node);
  }
  ~Rig() { veer::costmap::CostmapRegistry::instance().remove("/test_costmap"); }

  void advance(double seconds, bool feed) {
    const int steps = static_cast<int>(seconds / 0.01);
    for (int i = 0; i < steps; ++i) {
      const veer::Time t = context->time_source()->sim_now() + veer::Duration::from_seconds(0.01);
      context->time_source()->set_sim_time(t);
      if (feed) {
        nav_msgs::msg::Odometry o;
        o.header().stamp().sec(t.sec());
        o.header().stamp().nanosec(t.nanosec());
        odom->publish(o);
        sensor_msgs::msg::LaserScan s;
        s.header().stamp().sec(t.sec());
        s.header().stamp().nanosec(t.nanosec());
        s.header().frame_id("base_link");
        s.range_min(0.1f);
        s.range_max(10.0f);
        s.ranges(std::vector<float>(8, scan_range));
        s.angle_min(0.0f);
        s.angle_increment(0.5f);
        s.angle_max(3.5f);
        scan->publish(s);
        veer::StampedTransform a{t, "map", "odom", Eigen::Isometry3d::Identity()};
        veer::StampedTransform b{t, "odom", "base_link", Eigen::Isometry3d::Identity()};
        if (localized) {
          tf->send({a, b});
        } else {
          tf->send(b);
        }
        if (costmap_sees) veer::costmap::CostmapRegistry::instance().observed("/test_costmap", t.ns);
      }
      context->executor().spin_until_idle();
    }
  }

  void offer_costmap() {
    veer::core::GridGeometry g;
    g.size_x = g.size_y = 100;
    g.resolution = 0.05;
    g.origin = {-2.5, -2.5};
    auto snap = std::make_shared<const veer::costmap::CostmapSnapshot>(
        g, "odom", std::vector<uint8_t>(100 * 100, 0), std::nullopt, 1);
    veer::costmap::CostmapRegistry::instance().publish(
        "/test_costmap", veer::costmap::share_view(snap),
        std::make_shared<const veer::core::Footprint>(veer::core::Footprint::circle(0.2)));
  }

  std::shared_ptr<veer::Context> context;
  std::unique_ptr<veer::Container> container;
  std::unique_ptr<veer::Node> node;
  std::shared_ptr<veer::Subscription<geometry_msgs::msg::Twist>> cmd;
  std::shared_ptr<veer::Subscription<veer_msgs::msg::DwaDiagnostics>> diag;
  std::shared_ptr<veer::Publisher<nav_msgs::msg::Odometry>> odom;
  std::shared_ptr<veer::Publisher<sensor_msgs::msg::LaserScan>> scan;
  std::shared_ptr<veer::Publisher<geometry_msgs::msg::PoseStamped>> goal;
  std::unique_ptr<veer::TransformBroadcaster> tf;
  int commands{0};
  double last_v{-1.0};
  float scan_range{5.0f};  // every beam of the fed scans
  bool localized{true};      // map -> odom is fed
  bool costmap_sees{false};  // the costmap reports taking in each scan
  std::string reason;
};

void send_goal(Rig& rig, double x) {
  geometry_msgs::msg::PoseStamped g;
  g.header().frame_id("map");
  g.pose().position().x(x);
  g.pose().orientation().w(1.0);
  rig.goal->publish(g);
}

TEST(DwaController, StopsAndSaysWhyWhenInputsAreMissingOrStale) {
  Rig rig;
  send_goal(rig, 2.0);
  rig.advance(0.3, /*feed=*/false);
  EXPECT_GT(rig.commands, 0);
  EXPECT_EQ(rig.last_v, 0.0);
  EXPECT_NE(rig.reason.find("no odometry"), std::string::npos) << rig.reason;
  // Odometry and scans, but no costmap yet.
  rig.advance(0.3, true);
  EXPECT_EQ(rig.last_v, 0.0);
  EXPECT_NE(rig.reason.find("no local costmap"), std::string::npos) << rig.reason;
  // Everything: it drives.
  rig.offer_costmap();
  rig.advance(0.5, true);
  EXPECT_GT(rig.last_v, 0.0);
  EXPECT_EQ(rig.reason, "");
  // The inputs stop: after input_timeout_s (0.5 s) it stops.
  rig.advance(0.8, false);
  EXPECT_EQ(rig.last_v, 0.0);
  EXPECT_NE(rig.reason.find("no odometry"), std::string::npos) << rig.reason;
}

TEST(DwaController, AScanOfOnlyInfOrNaNIsNoScanAndStopsTheRobotUntilValidScansReturn) {
  Rig rig;
  rig.offer_costmap();
  send_goal(rig, 2.0);
  rig.advance(0.5, true);
  ASSERT_GT(rig.last_v, 0.0);
  for (const float bad : {std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN()}) {
    rig.scan_range = bad;
    rig.advance(0.8, true);  // past input_timeout_s (0.5 s)
    EXPECT_EQ(rig.last_v, 0.0);
    EXPECT_NE(rig.reason.find("no valid scan"), std::string::npos) << rig.reason;
    EXPECT_NE(rig.reason.find(std::isnan(bad) ? "all NaN" : "all +inf"), std::string::npos)
        << rig.reason;
    rig.scan_range = 5.0f;  // the data returns: it drives on
    rig.advance(0.5, true);
    EXPECT_GT(rig.last_v, 0.0);
    EXPECT_EQ(rig.reason, "");
  }
}

// Drives, then feeds everything but one input (`input` false): stopped with `reason` once it
// is input_timeout_s old, driving again once it returns.
void expect_stop_and_resume(Rig& rig, bool& input, const std::string& reason) {
  rig.offer_costmap();
  send_goal(rig, 2.0);
  rig.advance(0.5, true);
  ASSERT_GT(rig.last_v, 0.0);
  input = false;
  rig.advance(0.4, true);
  EXPECT_GT(rig.last_v, 0.0) << "younger than input_timeout_s (0.5 s): " << rig.reason;
  rig.advance(0.4, true);
  EXPECT_EQ(rig.last_v, 0.0);
  EXPECT_NE(rig.reason.find(reason), std::string::npos) << rig.reason;
  input = true;
  rig.advance(0.5, true);
  EXPECT_GT(rig.last_v, 0.0);
  EXPECT_EQ(rig.reason, "");
}

TEST(DwaController, AStaleLocalizationStopsTheRobotUntilItReturns) {
  // AMCL or SLAM gone: map -> odom stops while odometry, scans and the costmap go on.
  Rig rig;
  expect_stop_and_resume(rig, rig.localized, "'map' to 'odom' is stale");
}

TEST(DwaController, ALocalCostmapWithoutScansStopsTheRobotUntilTheyReturn) {
  // The controller gets scans, the costmap does not (its sensor, or its subscription, gone):
  // its obstacles are as old as its last scan.
  Rig rig;
  rig.costmap_sees = true;
  expect_stop_and_resume(rig, rig.costmap_sees, "has had no scan");
}

}  // namespace
