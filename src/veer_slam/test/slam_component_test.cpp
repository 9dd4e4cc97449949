// The Slam component over real DDS on loopback: scans and tf in, /map (latched) and
// map -> odom out; a drift of odometry is taken up by map -> odom. Small submaps, so that
// submaps finish and global SLAM searches and optimises in its thread while scans arrive.
#include <gtest/gtest.h>

#include <mutex>
#include <nav_msgs/msg/occupancy_grid.hpp>
#include <sensor_msgs/msg/laser_scan.hpp>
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

TEST(SlamComponent, PublishesMapAndMapToOdom) {
  veer::testing::DomainLease domain;
  auto ctx = veer::Context::create();
  auto io_ctx = veer::Context::create();
  const veer::ComponentFactory* factory = veer::ComponentRegistry::instance().find("veer_slam::Slam");
  ASSERT_NE(factory, nullptr);
  veer::ComponentOptions o;
  o.context = ctx;
  o.node = veer::testing::node_options("slam");
  o.node.parameter_overrides = veer::parse_command_line_overrides(
      {"map_publish_period:=0.2", "map_update_distance_thresh:=0.05", "scans_per_submap:=4",
       "optimize_every_n_nodes:=4"});
  auto slam = (*factory)(o);
  veer::testing::Spinner spin(*ctx);

  veer::Node io(io_ctx, veer::testing::node_options("io"));
  std::mutex mutex;
  std::shared_ptr<const OccupancyGrid> map;
  auto sub = io.create_subscription<OccupancyGrid>(
      "/map", veer::qos::map(), [&](const std::shared_ptr<const OccupancyGrid>& m) {
        std::lock_guard<std::mutex> lock(mutex);
        map = m;
      });
  veer::TransformBuffer seen;
  veer::TransformListener listener(io, seen);
  auto scans = io.create_publisher<sensor_msgs::msg::LaserScan>("/scan", veer::qos::sensor_data());
  veer::TransformBroadcaster tf(io);
  veer::StaticTransformBroadcaster tf_static(io);
  veer::testing::Spinner io_spin(*io_ctx);
  // The laser 0.1 m ahead of base_link.
  const Pose2D base_from_laser{0.1, 0.0, 0.0};
  tf_static.send(conv::to_transform("base_link", "laser", base_from_laser, veer::Time{}));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));

  const test::Room room;
  // Odometry (base in odom) equals the truth for 20 scans, then reads 0.1 m too far in x.
  Pose2D truth{0.0, 0.0, 0.0};
  for (int i = 0; i < 40; ++i) {
    const veer::Time t = veer::Time::from_seconds(5.0 + 0.1 * i);
    truth = truth * Pose2D{0.03, 0.0, 0.01};
    Pose2D odom = truth;
    if (i >= 20) odom.x += 0.1;
    tf.send(conv::to_transform("odom", "base_link", odom, t));
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    scans->publish(to_msg(room.scan(truth * base_from_laser), t));
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
  }
  ASSERT_TRUE(veer::testing::wait_until([&] {
    std::lock_guard<std::mutex> lock(mutex);
    return map != nullptr;
  }));
  {
    std::lock_guard<std::mutex> lock(mutex);
    EXPECT_EQ(map->header().frame_id(), "map");
    EXPECT_NEAR(map->info().resolution(), 0.05, 1e-6);
    int occupied = 0, free = 0;
    for (int8_t v : map->data()) {
      occupied += v >= 65;
      free += v >= 0 && v <= 25;
    }
    EXPECT_GT(occupied, 200);  // the room's walls
    EXPECT_GT(free, 2000);
  }
  ASSERT_TRUE(veer::testing::wait_until([&] { return seen.can_transform("map", "odom", veer::Time{0}); }));
  // map -> odom takes the odometry's 0.1 m back out (the map frame starts at the first pose).
  const Pose2D mfo = conv::pose_of(seen.lookup("map", "odom", veer::Time{0}).transform);
  EXPECT_NEAR(mfo.x, -0.1, 0.04);
  EXPECT_NEAR(mfo.y, 0.0, 0.04);
  EXPECT_NEAR(mfo.theta, 0.0, 0.02);
}

}  // namespace
}  // namespace veer::slam
