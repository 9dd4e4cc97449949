// The Slam component over real DDS on loopback: scans and tf in, /map (latched) and
// map -> odom out; a drift of odometry is taken up by map -> odom. Small submaps, so that
// submaps finish and global SLAM searches and optimises in its thread while scans arrive.
// Resumed on a saved pose graph (load_graph), it publishes the loaded map at once and its
// closures against the loaded submaps correct a start pose given wrong; a bad graph file is
// a ConfigError naming the file and the reason.
#include <gtest/gtest.h>

#include <mutex>
#include <nav_msgs/msg/occupancy_grid.hpp>
#include <sensor_msgs/msg/laser_scan.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "test_world.hpp"
#include "veer_localization/ros_conversions.hpp"
#include "veer_runtime/component.hpp"
#include "veer_runtime/testing.hpp"
#include "veer_runtime/tf.hpp"

namespace veer::slam {
namespace {

namespace conv = veer::localization::ros;
using nav_msgs::msg::OccupancyGrid;

sensor_msgs::msg::LaserScan to_msg(const LaserScan2D& s, veer::Time stamp) {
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

std::unique_ptr<veer::Component> make_slam(const std::shared_ptr<veer::Context>& ctx,
                                           const std::vector<std::string>& overrides) {
  const veer::ComponentFactory* factory = veer::ComponentRegistry::instance().find("veer_slam::Slam");
  if (factory == nullptr) throw std::runtime_error("veer_slam::Slam is not registered");
  veer::ComponentOptions o;
  o.context = ctx;
  o.node = veer::testing::node_options("slam");
  o.node.parameter_overrides = veer::parse_command_line_overrides(overrides);
  return (*factory)(o);
}

std::string temp_graph(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("veer_slam_component_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

// The other side: scans and tf out, /map and tf in, on a context of its own.
struct Io {
  std::shared_ptr<veer::Context> ctx = veer::Context::create();
  veer::Node node{ctx, veer::testing::node_options("io")};
  std::mutex mutex;
  std::shared_ptr<const OccupancyGrid> map;  // the latest, under mutex
  std::shared_ptr<veer::Subscription<OccupancyGrid>> sub = node.create_subscription<OccupancyGrid>(
      "/map", veer::qos::map(), [this](const std::shared_ptr<const OccupancyGrid>& m) {
        std::lock_guard<std::mutex> lock(mutex);
        map = m;
      });
  veer::TransformBuffer seen;
  veer::TransformListener listener{node, seen};
  std::shared_ptr<veer::Publisher<sensor_msgs::msg::LaserScan>> scans =
      node.create_publisher<sensor_msgs::msg::LaserScan>("/scan", veer::qos::sensor_data());
  veer::TransformBroadcaster tf{node};
  veer::StaticTransformBroadcaster tf_static{node};
  veer::testing::Spinner spin{*ctx};

  bool wait_for_map() {
    return veer::testing::wait_until([this] {
      std::lock_guard<std::mutex> lock(mutex);
      return map != nullptr;
    });
  }
  // Odometry (base_link in odom) at `t`, then the scan.
  void send(const Pose2D& odom, const LaserScan2D& scan, veer::Time t) {
    tf.send(conv::to_transform("odom", "base_link", odom, t));
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    scans->publish(to_msg(scan, t));
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
  }
};

TEST(SlamComponent, PublishesMapAndMapToOdom) {
  veer::testing::DomainLease domain;
  auto ctx = veer::Context::create();
  auto slam = make_slam(ctx, {"map_publish_period:=0.2", "map_update_distance_thresh:=0.05", "scans_per_submap:=4",
                              "optimize_every_n_nodes:=4"});
  veer::testing::Spinner spin(*ctx);
  Io io;
  // The laser 0.1 m ahead of base_link.
  const Pose2D base_from_laser{0.1, 0.0, 0.0};
  io.tf_static.send(conv::to_transform("base_link", "laser", base_from_laser, veer::Time{}));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));

  const test::Room room;
  // Odometry (base in odom) equals the truth for 20 scans, then reads 0.1 m too far in x.
  Pose2D truth{0.0, 0.0, 0.0};
  for (int i = 0; i < 40; ++i) {
    truth = truth * Pose2D{0.03, 0.0, 0.01};
    Pose2D odom = truth;
    if (i >= 20) odom.x += 0.1;
    io.send(odom, room.scan(truth * base_from_laser), veer::Time::from_seconds(5.0 + 0.1 * i));
  }
  ASSERT_TRUE(io.wait_for_map());
  {
    std::lock_guard<std::mutex> lock(io.mutex);
    EXPECT_EQ(io.map->header().frame_id(), "map");
    EXPECT_NEAR(io.map->info().resolution(), 0.05, 1e-6);
    int occupied = 0, free = 0;
    for (int8_t v : io.map->data()) {
      occupied += v >= 65;
      free += v >= 0 && v <= 25;
    }
    EXPECT_GT(occupied, 200);  // the room's walls
    EXPECT_GT(free, 2000);
  }
  ASSERT_TRUE(veer::testing::wait_until([&] { return io.seen.can_transform("map", "odom", veer::Time{0}); }));
  // map -> odom takes the odometry's 0.1 m back out (the map frame starts at the first pose).
  const Pose2D mfo = conv::pose_of(io.seen.lookup("map", "odom", veer::Time{0}).transform);
  EXPECT_NEAR(mfo.x, -0.1, 0.04);
  EXPECT_NEAR(mfo.y, 0.0, 0.04);
  EXPECT_NEAR(mfo.theta, 0.0, 0.02);
}

TEST(SlamComponent, ResumesOnALoadedGraph) {
  veer::testing::DomainLease domain;
  // The room mapped over two laps, saved.
  const std::string path = temp_graph("room.vpg");
  {
    GraphSlam mapped(test::small_submap_config());
    test::walk_room(mapped, 0, 48);
    mapped.global().save(path);
  }
  auto ctx = veer::Context::create();
  // The robot starts at the walk's first pose, told 0.15 m and 0.05 rad off it.
  const Pose2D start = test::room_walk(0) * Pose2D{0.15, -0.1, 0.05};
  auto slam = make_slam(ctx, {"load_graph:=" + path, "map_publish_period:=0.2", "map_update_distance_thresh:=0.0",
                              "scans_per_submap:=4", "optimize_every_n_nodes:=4", "set_initial_pose:=true",
                              "initial_pose.x:=" + std::to_string(start.x), "initial_pose.y:=" + std::to_string(start.y),
                              "initial_pose.yaw:=" + std::to_string(start.theta)});
  std::filesystem::remove(path);
  veer::testing::Spinner spin(*ctx);
  Io io;
  io.tf_static.send(conv::to_transform("base_link", "laser", Pose2D{}, veer::Time{}));
  // The loaded map comes before any scan.
  ASSERT_TRUE(io.wait_for_map());
  {
    std::lock_guard<std::mutex> lock(io.mutex);
    int occupied = 0;
    for (int8_t v : io.map->data()) occupied += v >= 65;
    EXPECT_GT(occupied, 300);  // the room's walls
  }
  // Odometry is the truth (odom is the map frame): map -> odom starts at the start's error
  // and the closures against the loaded submaps take it out.
  const test::Room room;
  for (int i = 0; i < 24; ++i) {
    io.send(test::room_walk(i), room.scan(test::room_walk(i)), veer::Time::from_seconds(5.0 + 0.1 * i));
  }
  Pose2D mfo{1.0, 1.0, 1.0};
  EXPECT_TRUE(veer::testing::wait_until([&] {
    if (!io.seen.can_transform("map", "odom", veer::Time{0})) return false;
    mfo = conv::pose_of(io.seen.lookup("map", "odom", veer::Time{0}).transform);
    return std::hypot(mfo.x, mfo.y) < 0.04 && std::abs(mfo.theta) < 0.02;
  })) << "map -> odom stayed at " << mfo.x << ", " << mfo.y << ", " << mfo.theta;
}

TEST(SlamComponent, ABadGraphFileIsAConfigErrorNamingIt) {
  auto ctx = veer::Context::create();
  const std::string path = temp_graph("bad.vpg");
  {
    std::ofstream out(path);
    out << "veer_pose_graph 7\n";
  }
  for (const auto& [file, reason] : {std::pair<std::string, std::string>{path, "pose graph version 7, this build reads version 1"},
                                     {"/nonexistent/g.vpg", "cannot open"}}) {
    try {
      make_slam(ctx, {"load_graph:=" + file});
      ADD_FAILURE() << "expected a ConfigError for " << file;
    } catch (const veer::ConfigError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("load_graph: " + file + ": " + reason), std::string::npos) << m;
    }
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace veer::slam
