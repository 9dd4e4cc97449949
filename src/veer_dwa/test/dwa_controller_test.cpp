// The DwaController component on sim time, in one process: it stops and says why when an
// input is missing or stale, and drives once everything is there.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <geometry_msgs/msg/pose_stamped.hpp>
#include <geometry_msgs/msg/twist.hpp>
#include <nav_msgs/msg/odometry.hpp>
#include <sensor_msgs/msg/laser_scan.hpp>
#include <veer_msgs/msg/dwa_diagnostics.hpp>
#include <veer_msgs/msg/moving_obstacle_array.hpp>
#include <visualization_msgs/msg/marker_array.hpp>

#include "veer_costmap/costmap_registry.hpp"
#include "veer_costmap/costmap_snapshot.hpp"
#include "veer_runtime/component_loader.hpp"
#include "veer_runtime/container.hpp"
#include "veer_runtime/tf.hpp"
#include "veer_runtime/testing.hpp"

namespace {

struct Rig {
  explicit Rig(const std::vector<std::string>& extra_parameters = {}) {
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
    std::vector<std::string> overrides{"use_sim_time:=true", "costmap:=/test_costmap"};
    overrides.insert(overrides.end(), extra_parameters.begin(), extra_parameters.end());
    spec.parameters = veer::parse_command_line_overrides(overrides);
    container->load(spec);
    node = std::make_unique<veer::Node>(context, veer::testing::node_options("probe"));
    cmd = node->create_subscription<geometry_msgs::msg::Twist>(
        "/cmd_vel", veer::qos::default_profile(), [this](const geometry_msgs::msg::Twist& m) {
          ++commands;
          last_v = m.linear().x();
        });
    diag = node->create_subscription<veer_msgs::msg::DwaDiagnostics>(
        "/dwa/diagnostics", veer::qos::default_profile(),
        [this](const veer_msgs::msg::DwaDiagnostics& m) {
          reason = m.stop_reason();
          candidates = m.candidates();
        });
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
        if (odom_stamp_moves) odom_stamp = t + veer::Duration::from_seconds(odom_stamp_offset);
        const veer::Time stamp = odom_unstamped ? veer::Time{0} : odom_stamp;
        o.header().stamp().sec(stamp.sec());
        o.header().stamp().nanosec(stamp.nanosec());
        if (odom_arrives) odom->publish(o);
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

  // All free, or with a wall across x = wall_x (cells from there to 0.1 m further lethal).
  void offer_costmap(std::optional<double> wall_x = std::nullopt) {
    veer::core::GridGeometry g;
    g.size_x = g.size_y = 100;
    g.resolution = 0.05;
    g.origin = {-2.5, -2.5};
    std::vector<uint8_t> costs(100 * 100, 0);
    if (wall_x) {
      for (int my = 0; my < 100; ++my) {
        for (int mx = 0; mx < 100; ++mx) {
          const double x = g.map_to_world(mx, my).x();
          if (x >= *wall_x && x <= *wall_x + 0.1) costs[g.index(mx, my)] = veer::core::kLethalObstacle;
        }
      }
    }
    auto snap = std::make_shared<const veer::costmap::CostmapSnapshot>(
        g, "odom", std::move(costs), std::nullopt, 1);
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
  uint32_t candidates{0};  // of the latest dwa/diagnostics
  float scan_range{5.0f};  // every beam of the fed scans
  bool localized{true};      // map -> odom is fed
  bool costmap_sees{false};  // the costmap reports taking in each scan
  // Odometry: it comes (odom_arrives) stamped with the sim time plus odom_stamp_offset, or
  // with the last such stamp again while odom_stamp_moves is false, or with 0.
  bool odom_arrives{true}, odom_stamp_moves{true}, odom_unstamped{false};
  double odom_stamp_offset{0.0};
  veer::Time odom_stamp{};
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

TEST(DwaController, OnlyInfWithNothingThatShouldBeSeenIsOpenSpaceAndTheRobotDrives) {
  // REP 117: +inf is no return within range. A laser that has never seen anything (open
  // space) is believed; once it has returns in view, a scan of only +inf is not.
  Rig rig;
  rig.offer_costmap();
  rig.scan_range = std::numeric_limits<float>::infinity();
  send_goal(rig, 2.0);
  rig.advance(1.0, true);
  EXPECT_GT(rig.last_v, 0.0) << rig.reason;
  EXPECT_EQ(rig.reason, "");
  rig.scan_range = 5.0f;  // something in view, 5 m off (range_max 10 m)
  rig.advance(0.3, true);
  rig.scan_range = std::numeric_limits<float>::infinity();
  rig.advance(0.8, true);
  EXPECT_EQ(rig.last_v, 0.0);
  EXPECT_NE(rig.reason.find("returns of the last scan with any are in its view"), std::string::npos)
      << rig.reason;
}

TEST(DwaController, TheMoversPredictedPathsTurnBackAtAWallOnTheTrajectoryMarkers) {
  // A mover 1 m ahead of the robot heading for a wall 2 m ahead at 0.4 m/s, from
  // moving_obstacles_topic: with moving_turn_back, dwa/trajectories draws its predicted centre
  // (ns dwa_movers) going out to 0.2 m short of the wall (its radius 0.1, the clearance 0.1)
  // and back the way it came; without, straight through the wall.
  for (const bool turn_back : {true, false}) {
    Rig rig({"predict_moving_obstacles:=true", "moving_continuations:=true",
             "prediction_time:=5.0", "trajectories_every_n:=1",
             "moving_obstacles_topic:=/movers", "moving_turn_back_clearance:=0.1",
             std::string("moving_turn_back:=") + (turn_back ? "true" : "false")});
    std::vector<visualization_msgs::msg::Marker> strips;
    auto sub = rig.node->create_subscription<visualization_msgs::msg::MarkerArray>(
        "/dwa/trajectories", veer::qos::default_profile(),
        [&](const visualization_msgs::msg::MarkerArray& a) {
          strips.clear();
          for (const auto& m : a.markers()) {
            if (m.ns() == "dwa_movers" && m.action() == visualization_msgs::msg::Marker_Constants::ADD) {
              strips.push_back(m);
            }
          }
        });
    auto movers = rig.node->create_publisher<veer_msgs::msg::MovingObstacleArray>(
        "/movers", veer::qos::default_profile());
    rig.offer_costmap(2.0);
    send_goal(rig, 1.5);
    for (int i = 0; i < 5; ++i) {
      veer_msgs::msg::MovingObstacleArray a;
      const veer::Time t = rig.context->time_source()->sim_now();
      a.header().stamp().sec(t.sec());
      a.header().stamp().nanosec(t.nanosec());
      a.header().frame_id("odom");
      veer_msgs::msg::MovingObstacle o;
      o.position().x(1.0);
      o.position().y(1.0);  // beside the robot's line, so that the robot keeps driving
      o.velocity().x(0.4);
      o.radius(0.1);
      a.obstacles().push_back(o);
      movers->publish(a);
      rig.advance(0.05, true);
    }
    ASSERT_EQ(strips.size(), 1u) << rig.reason;
    const auto& pts = strips.front().points();
    ASSERT_GT(pts.size(), 2u);
    double furthest = -1e9;
    for (const auto& q : pts) furthest = std::max(furthest, q.x());
    if (turn_back) {
      // (The wall's first cells have their centres at x = 2.025; the turn comes as the
      // centre enters the cell whose centre is 0.2 m from them, at x = 1.80, to a step.)
      EXPECT_NEAR(furthest, 1.79, 0.03);
      EXPECT_LT(pts.back().x(), furthest - 0.5) << "it comes back the way it came";
    } else {
      EXPECT_GT(furthest, 2.5) << "without turn-back it goes through the wall";
      EXPECT_NEAR(pts.back().x(), furthest, 1e-9);
    }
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
  // An input stop comes before the search: no candidates (how the navigator tells it from
  // a robot with no admissible velocity).
  EXPECT_EQ(rig.candidates, 0u);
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

TEST(DwaController, OdometryWhoseStampStopsAdvancingStopsTheRobotUntilItMovesOn) {
  // The odometry keeps coming, its stamp held (a frozen driver, or the fault injector's
  // freeze or stale_stamp): its arrival says nothing, its stamp does.
  Rig rig;
  expect_stop_and_resume(rig, rig.odom_stamp_moves,
                         "odometry on '/odom' is frozen: its stamp has not advanced for 0.5");
}

TEST(DwaController, OdometryStampedBehindTheClockStopsTheRobot) {
  Rig rig;
  rig.offer_costmap();
  send_goal(rig, 2.0);
  rig.odom_stamp_offset = -0.3;  // a lag within input_timeout_s (0.5 s) is fine
  rig.advance(0.5, true);
  ASSERT_GT(rig.last_v, 0.0) << rig.reason;
  rig.odom_stamp_offset = -1.0;  // stamps move on, but a second late
  rig.advance(0.1, true);
  EXPECT_EQ(rig.last_v, 0.0);
  EXPECT_NE(rig.reason.find("odometry on '/odom' is stale: its stamp is more than 0.5"), std::string::npos)
      << rig.reason;
  EXPECT_EQ(rig.candidates, 0u);
  rig.odom_stamp_offset = 0.0;
  rig.advance(0.2, true);
  EXPECT_GT(rig.last_v, 0.0);
  EXPECT_EQ(rig.reason, "");
}

TEST(DwaController, UnstampedOdometryIsTimedByItsArrival) {
  // Some drivers leave the stamp at 0: that odometry drives the robot, and its arrival alone
  // says when it stops.
  Rig rig;
  rig.odom_unstamped = true;
  expect_stop_and_resume(rig, rig.odom_arrives, "no odometry for 0.5");
}

TEST(DwaController, OdometryStampedFarAheadOfTheClockIsTimedByItsArrival) {
  // A driver on another clock, 10 s ahead: its stamps are not trusted for freshness (they
  // would keep stale odometry fresh for 10 s) but its arrival is...
  Rig rig;
  rig.odom_stamp_offset = 10.0;
  expect_stop_and_resume(rig, rig.odom_arrives, "no odometry for 0.5");
  // ... and a stamp that stops moving there is still a frozen driver.
  rig.advance(0.5, true);
  ASSERT_GT(rig.last_v, 0.0) << rig.reason;
  rig.odom_stamp_moves = false;
  rig.advance(0.8, true);
  EXPECT_EQ(rig.last_v, 0.0);
  EXPECT_NE(rig.reason.find("is frozen"), std::string::npos) << rig.reason;
}

}  // namespace
