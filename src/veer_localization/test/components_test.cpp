// The MapServer and Amcl components over real DDS on loopback: the map published latched, a
// bad map file named at start, and AMCL localizing a simulated robot from /initialpose with
// scans and tf, publishing amcl_pose, particle_cloud and map -> odom.
#include <gtest/gtest.h>

#include <filesystem>
#include <geometry_msgs/msg/pose_array.hpp>
#include <geometry_msgs/msg/pose_with_covariance_stamped.hpp>
#include <mutex>
#include <nav_msgs/msg/occupancy_grid.hpp>
#include <sensor_msgs/msg/laser_scan.hpp>
#include <std_msgs/msg/empty.hpp>
#include <thread>

#include "synthetic_world.hpp"
#include "veer_localization/map_io.hpp"
#include "veer_localization/ros_conversions.hpp"
#include "veer_runtime/component.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/testing.hpp"
#include "veer_runtime/tf.hpp"

namespace veer::localization {
namespace {

namespace fs = std::filesystem;
using geometry_msgs::msg::PoseWithCovarianceStamped;
using nav_msgs::msg::OccupancyGrid;

std::unique_ptr<veer::Component> make(const std::string& cls,
                                      const std::shared_ptr<veer::Context>& ctx,
                                      const std::string& name,
                                      const std::vector<std::string>& parameters) {
  const veer::ComponentFactory* factory = veer::ComponentRegistry::instance().find(cls);
  if (factory == nullptr) throw std::runtime_error(cls + " is not registered");
  veer::ComponentOptions o;
  o.context = ctx;
  o.node = veer::testing::node_options(name);
  o.node.parameter_overrides = veer::parse_command_line_overrides(parameters);
  return (*factory)(o);
}

template <class T>
struct Latest {
  std::mutex mutex;
  std::shared_ptr<const T> value;
  int count{0};
  void set(const std::shared_ptr<const T>& m) {
    std::lock_guard<std::mutex> lock(mutex);
    value = m;
    ++count;
  }
  std::shared_ptr<const T> get() {
    std::lock_guard<std::mutex> lock(mutex);
    return value;
  }
};

std::string saved_room(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("veer_loc_components_" + name);
  fs::create_directories(d);
  save_map(test::room_map(), (d / "room").string());
  return (d / "room.yaml").string();
}

TEST(MapServerComponent, PublishesTheMapLatched) {
  veer::testing::DomainLease domain;
  const std::string yaml = saved_room("server");
  auto ctx = veer::Context::create();
  auto io_ctx = veer::Context::create();
  auto server = make("veer_localization::MapServer", ctx, "map_server", {"yaml_filename:=" + yaml});
  veer::testing::Spinner spin(*ctx);
  // Subscribed after the map was published: transient local delivers it anyway.
  veer::Node io(io_ctx, veer::testing::node_options("io"));
  Latest<OccupancyGrid> seen;
  auto sub = io.create_subscription<OccupancyGrid>(
      "/map", veer::qos::map(), [&](const std::shared_ptr<const OccupancyGrid>& m) { seen.set(m); });
  veer::testing::Spinner io_spin(*io_ctx);
  ASSERT_TRUE(veer::testing::wait_until([&] { return seen.get() != nullptr; }));
  const OccupancyMap expect = load_map(yaml);
  const auto m = seen.get();
  EXPECT_EQ(static_cast<int>(m->info().width()), expect.width);
  EXPECT_EQ(static_cast<int>(m->info().height()), expect.height);
  EXPECT_NEAR(m->info().resolution(), 0.05, 1e-6);
  EXPECT_EQ(m->data(), expect.data);
  EXPECT_EQ(m->header().frame_id(), "map");
}

TEST(MapServerComponent, BadMapFileStopsItWithTheReason) {
  auto ctx = veer::Context::create();
  try {
    make("veer_localization::MapServer", ctx, "map_server", {"yaml_filename:=/nonexistent/m.yaml"});
    FAIL() << "expected a ConfigError";
  } catch (const veer::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/m.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no such map file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make("veer_localization::MapServer", ctx, "map_server2", {}), veer::ConfigError);
}

sensor_msgs::msg::LaserScan to_scan_msg(const RangeScan& s, veer::Time stamp) {
  sensor_msgs::msg::LaserScan m;
  veer::set_header(m.header(), stamp, "laser");
  m.angle_min(static_cast<float>(s.angle_min));
  m.angle_increment(static_cast<float>(s.angle_increment));
  m.angle_max(static_cast<float>(s.angle_min + s.angle_increment * (s.ranges.size() - 1)));
  m.range_min(static_cast<float>(s.range_min));
  m.range_max(static_cast<float>(s.range_max));
  m.ranges(s.ranges);
  return m;
}

TEST(AmclComponent, LocalizesFromInitialPose) {
  veer::testing::DomainLease domain;
  auto ctx = veer::Context::create();
  auto io_ctx = veer::Context::create();
  auto amcl = make("veer_localization::Amcl", ctx, "amcl", {"seed:=5", "update_min_d:=0.1"});
  veer::testing::Spinner spin(*ctx);
  veer::Node io(io_ctx, veer::testing::node_options("io"));
  Latest<PoseWithCovarianceStamped> pose;
  Latest<geometry_msgs::msg::PoseArray> cloud;
  auto pose_sub = io.create_subscription<PoseWithCovarianceStamped>(
      "/amcl_pose", veer::qos::default_profile().transient_local(),
      [&](const std::shared_ptr<const PoseWithCovarianceStamped>& m) { pose.set(m); });
  auto cloud_sub = io.create_subscription<geometry_msgs::msg::PoseArray>(
      "/particle_cloud", veer::qos::default_profile(),
      [&](const std::shared_ptr<const geometry_msgs::msg::PoseArray>& m) { cloud.set(m); });
  veer::TransformBuffer seen_tf;
  veer::TransformListener listener(io, seen_tf);
  const OccupancyMap map = test::room_map();
  auto map_pub = io.create_publisher<OccupancyGrid>("/map", veer::qos::map());
  auto initial_pub = io.create_publisher<PoseWithCovarianceStamped>("/initialpose", veer::qos::default_profile());
  auto scan_pub = io.create_publisher<sensor_msgs::msg::LaserScan>("/scan", veer::qos::sensor_data());
  veer::TransformBroadcaster tf(io);
  veer::StaticTransformBroadcaster tf_static(io);
  veer::testing::Spinner io_spin(*io_ctx);
  tf_static.send(ros::to_transform("base_link", "laser", {0, 0, 0}, veer::Time{}));
  map_pub->publish(ros::to_grid_msg(map, veer::Time::from_seconds(1.0), "map"));

  // The robot at (3, 4.5) in the map; odometry starts at (1, -1, 0.5): map -> odom is not
  // identity. The initial pose is 0.3 m off.
  Pose2D truth{3.0, 4.5, 0.0};
  const Pose2D map_from_odom_true = truth * Pose2D{1.0, -1.0, 0.5}.inverse();
  PoseWithCovarianceStamped init;
  veer::set_header(init.header(), veer::Time::from_seconds(1.0), "map");
  init.pose().pose(ros::to_pose_msg({3.2, 4.3, 0.1}));
  init.pose().covariance()[0] = init.pose().covariance()[7] = 0.1;
  init.pose().covariance()[35] = 0.05;
  // Until AMCL has the map, re-send the initial pose and scans; then drive along x.
  bool converged = false;
  for (int i = 0; i < 400 && !converged; ++i) {
    const veer::Time t = veer::Time::from_seconds(10.0 + 0.1 * i);
    if (i < 20) initial_pub->publish(init);
    if (i >= 20 && truth.x < 8.5) truth = truth * Pose2D{0.05, 0.0, 0.0};
    const Pose2D odom = map_from_odom_true.inverse() * truth;
    tf.send(ros::to_transform("odom", "base_link", odom, t));
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    scan_pub->publish(to_scan_msg(test::scan_at(map, truth), t));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const auto p = pose.get();
    if (i > 40 && p) {
      const Pose2D e = ros::pose_of(p->pose().pose());
      converged = std::hypot(e.x - truth.x, e.y - truth.y) < 0.12;
    }
  }
  ASSERT_TRUE(converged) << "amcl_pose did not come within 0.12 m of the robot";
  EXPECT_EQ(pose.get()->header().frame_id(), "map");
  ASSERT_TRUE(veer::testing::wait_until([&] { return cloud.get() != nullptr; }));
  EXPECT_GE(cloud.get()->poses().size(), 500u);
  ASSERT_TRUE(veer::testing::wait_until([&] { return seen_tf.can_transform("map", "odom", veer::Time{0}); }));
  const Pose2D mfo = ros::pose_of(seen_tf.lookup("map", "odom", veer::Time{0}).transform);
  EXPECT_NEAR(mfo.x, map_from_odom_true.x, 0.2);
  EXPECT_NEAR(mfo.y, map_from_odom_true.y, 0.2);
  EXPECT_NEAR(normalize_angle(mfo.theta - map_from_odom_true.theta), 0.0, 0.1);
}

// Global localization on request (std_msgs/Empty on global_localization): the particles
// spread over the map, and the robot, standing still, is found again from its scans alone.
TEST(AmclComponent, GlobalLocalizationOnRequestFindsAStandingRobot) {
  veer::testing::DomainLease domain;
  auto ctx = veer::Context::create();
  auto io_ctx = veer::Context::create();
  const Pose2D truth{6.5, 2.0, 1.0};
  auto amcl = make("veer_localization::Amcl", ctx, "amcl",
                   {"seed:=3", "laser_model_type:=likelihood_field_product",
                    "set_initial_pose:=true", "initial_pose.x:=6.5", "initial_pose.y:=2.0",
                    "initial_pose.yaw:=1.0"});
  veer::testing::Spinner spin(*ctx);
  veer::Node io(io_ctx, veer::testing::node_options("io"));
  Latest<PoseWithCovarianceStamped> pose;
  std::mutex spread_mutex;
  double widest = 0.0;  // the largest x extent of a particle cloud since the request
  int64_t spread_ns = -1;  // stamp of the first cloud spread over the room
  bool requested = false;
  auto ns_of = [](const auto& header) {
    return int64_t{header.stamp().sec()} * 1000000000 + header.stamp().nanosec();
  };
  auto pose_sub = io.create_subscription<PoseWithCovarianceStamped>(
      "/amcl_pose", veer::qos::default_profile().transient_local(),
      [&](const std::shared_ptr<const PoseWithCovarianceStamped>& m) { pose.set(m); });
  auto cloud_sub = io.create_subscription<geometry_msgs::msg::PoseArray>(
      "/particle_cloud", veer::qos::default_profile(),
      [&](const std::shared_ptr<const geometry_msgs::msg::PoseArray>& m) {
        double lo = 1e9, hi = -1e9;
        for (const auto& p : m->poses()) {
          lo = std::min(lo, p.position().x());
          hi = std::max(hi, p.position().x());
        }
        std::lock_guard<std::mutex> lock(spread_mutex);
        if (requested) widest = std::max(widest, hi - lo);
        if (widest > 5.0 && spread_ns < 0) spread_ns = ns_of(m->header());
      });
  const OccupancyMap map = test::room_map();
  auto map_pub = io.create_publisher<OccupancyGrid>("/map", veer::qos::map());
  auto global_pub = io.create_publisher<std_msgs::msg::Empty>("/global_localization",
                                                              veer::qos::default_profile());
  auto scan_pub = io.create_publisher<sensor_msgs::msg::LaserScan>("/scan", veer::qos::sensor_data());
  veer::TransformBroadcaster tf(io);
  veer::StaticTransformBroadcaster tf_static(io);
  veer::testing::Spinner io_spin(*io_ctx);
  tf_static.send(ros::to_transform("base_link", "laser", {0, 0, 0}, veer::Time{}));
  map_pub->publish(ros::to_grid_msg(map, veer::Time::from_seconds(1.0), "map"));
  const Pose2D odom{1.0, -1.0, 0.5};  // the robot never moves
  const RangeScan scan = test::scan_at(map, truth);
  // amcl_pose near the truth, stamped at or after `since_ns`.
  auto near_truth = [&](int64_t since_ns) {
    const auto p = pose.get();
    if (!p || ns_of(p->header()) < since_ns) return false;
    const Pose2D e = ros::pose_of(p->pose().pose());
    return std::hypot(e.x - truth.x, e.y - truth.y) < 0.2 &&
           std::abs(normalize_angle(e.theta - truth.theta)) < 0.2;
  };
  // Scans at about 20 Hz; the request once the filter has the robot, repeated until the cloud
  // spreads (the subscription may still be matching).
  bool found_again = false;
  int requests = 0;
  for (int i = 0; i < 600 && !found_again; ++i) {
    const veer::Time t = veer::Time::from_seconds(10.0 + 0.05 * i);
    tf.send(ros::to_transform("odom", "base_link", odom, t));
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    scan_pub->publish(to_scan_msg(scan, t));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    int64_t since = -1;
    {
      std::lock_guard<std::mutex> lock(spread_mutex);
      since = spread_ns;
      if (!requested && near_truth(0)) requested = true;
    }
    if (requested && since < 0 && i % 10 == 0) {
      global_pub->publish(std_msgs::msg::Empty{});
      ++requests;
    }
    if (since >= 0) found_again = near_truth(since);
  }
  ASSERT_GT(requests, 0) << "AMCL never localized from its initial pose";
  {
    std::lock_guard<std::mutex> lock(spread_mutex);
    ASSERT_GT(widest, 5.0) << "the request did not spread the particles";
  }
  EXPECT_TRUE(found_again) << "the standing robot was not found again within 30 s";
}

}  // namespace
}  // namespace veer::localization
