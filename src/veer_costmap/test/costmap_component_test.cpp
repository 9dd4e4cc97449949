// The costmap component over real DDS on loopback: a local rolling window fed by scans and tf,
// a global costmap fed by /map, the published grid's scaling, the in-process view, bad input
// rejected with warnings on /rosout, clearing through the Nav2 service, the recovery's clearing
// that keeps the laser's blind zone, and parameters checked at start.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <nav2_msgs/srv/clear_entire_costmap.hpp>
#include <nav_msgs/msg/occupancy_grid.hpp>
#include <rcl_interfaces/msg/log.hpp>
#include <sensor_msgs/msg/laser_scan.hpp>
#include <std_msgs/msg/empty.hpp>
#include <string>
#include <vector>

#include "veer_core/cost_values.hpp"
#include "veer_costmap/costmap_registry.hpp"
#include "veer_runtime/component.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/testing.hpp"
#include "veer_runtime/tf.hpp"

namespace veer_costmap {
namespace {

using namespace std::chrono_literals;
using nav_msgs::msg::OccupancyGrid;
using sensor_msgs::msg::LaserScan;

std::unique_ptr<veer::Component> make_costmap(const std::shared_ptr<veer::Context>& ctx,
                                              const std::string& name,
                                              const std::vector<std::string>& parameters) {
  const veer::ComponentFactory* factory =
      veer::ComponentRegistry::instance().find("veer_costmap::Costmap");
  if (factory == nullptr) throw std::runtime_error("veer_costmap::Costmap is not registered");
  veer::ComponentOptions o;
  o.context = ctx;
  o.node = veer::testing::node_options(name);
  o.node.parameter_overrides = veer::parse_command_line_overrides(parameters);
  return (*factory)(o);
}

veer::StampedTransform transform(const std::string& parent, const std::string& child, double t,
                                 double x, double y, double z) {
  veer::StampedTransform s;
  s.stamp = veer::Time::from_seconds(t);
  s.parent_frame = parent;
  s.child_frame = child;
  s.transform.translation() = Eigen::Vector3d(x, y, z);
  return s;
}

// 181 beams over [-90, +90] degrees: +inf but for the beam straight ahead at `ahead` metres.
LaserScan scan_msg(double t, float ahead, const std::string& frame = "laser") {
  LaserScan m;
  const veer::Time stamp = veer::Time::from_seconds(t);
  m.header().stamp().sec(stamp.sec());
  m.header().stamp().nanosec(stamp.nanosec());
  m.header().frame_id(frame);
  m.angle_min(static_cast<float>(-M_PI / 2));
  m.angle_increment(static_cast<float>(M_PI / 180));
  m.angle_max(static_cast<float>(M_PI / 2));
  m.range_min(0.1f);
  m.range_max(30.0f);
  std::vector<float> ranges(181, std::numeric_limits<float>::infinity());
  ranges[90] = ahead;
  m.ranges(ranges);
  return m;
}

// What the test's own node sees: the latest costmap and the warnings on /rosout.
struct Observer {
  Observer(veer::Node& node, const std::string& costmap_topic) {
    grid_sub = node.create_subscription<OccupancyGrid>(
        costmap_topic, veer::qos::map(), [this](const std::shared_ptr<const OccupancyGrid>& m) {
          std::lock_guard<std::mutex> lock(mutex);
          latest = m;
        });
    log_sub = node.create_subscription<rcl_interfaces::msg::Log>(
        "/rosout", veer::qos::rosout(), [this](const rcl_interfaces::msg::Log& m) {
          std::lock_guard<std::mutex> lock(mutex);
          logs.push_back(m.name() + ": " + m.msg());
        });
  }
  std::shared_ptr<const OccupancyGrid> grid() {
    std::lock_guard<std::mutex> lock(mutex);
    return latest;
  }
  bool logged(const std::string& a, const std::string& b) {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& l : logs) {
      if (l.find(a) != std::string::npos && l.find(b) != std::string::npos) return true;
    }
    return false;
  }
  std::string all_logs() {
    std::lock_guard<std::mutex> lock(mutex);
    std::string out;
    for (const auto& l : logs) out += l + "\n";
    return out;
  }
  std::mutex mutex;
  std::shared_ptr<const OccupancyGrid> latest;
  std::vector<std::string> logs;
  std::shared_ptr<veer::Subscription<OccupancyGrid>> grid_sub;
  std::shared_ptr<veer::Subscription<rcl_interfaces::msg::Log>> log_sub;
};

int8_t value_at(const OccupancyGrid& g, double x, double y) {
  const double res = g.info().resolution();
  const int mx = static_cast<int>(std::floor((x - g.info().origin().position().x()) / res));
  const int my = static_cast<int>(std::floor((y - g.info().origin().position().y()) / res));
  return g.data()[static_cast<std::size_t>(my) * g.info().width() + mx];
}

std::string debug_grid(const std::shared_ptr<const OccupancyGrid>& g) {
  if (!g) return "no grid";
  std::string out = "grid " + std::to_string(g->info().width()) + " origin " +
                    std::to_string(g->info().origin().position().x()) + " lethal at:";
  for (std::size_t i = 0; i < g->data().size(); ++i) {
    if (g->data()[i] == 100) out += " " + std::to_string(i);
  }
  return out;
}

// A local rolling-window costmap with `parameters` and the test's own node beside it: tf (the
// laser 0.2 m up on base_link), scans on /scan, the clear recovery's topic, and what the
// costmap publishes.
struct LocalRig {
  explicit LocalRig(const std::vector<std::string>& parameters)
      : costmap(make_costmap(cm_ctx, "local_costmap", parameters)),
        cm_spin(*cm_ctx),
        io(io_ctx, veer::testing::node_options("io")),
        seen(io, "/local_costmap/costmap"),
        tf(io),
        tf_static(io),
        laser_sent((tf_static.send(transform("base_link", "laser", 0.0, 0.0, 0.0, 0.2)), true)),
        scans(io.create_publisher<LaserScan>("/scan", veer::qos::sensor_data())),
        clear(io.create_publisher<std_msgs::msg::Empty>("/local_costmap/clear",
                                                        veer::qos::default_profile())),
        io_spin(*io_ctx) {}

  veer::testing::DomainLease domain;
  std::shared_ptr<veer::Context> cm_ctx = veer::Context::create();
  std::shared_ptr<veer::Context> io_ctx = veer::Context::create();
  std::unique_ptr<veer::Component> costmap;
  veer::testing::Spinner cm_spin;
  veer::Node io;
  Observer seen;
  veer::TransformBroadcaster tf;
  veer::StaticTransformBroadcaster tf_static;
  bool laser_sent;
  std::shared_ptr<veer::Publisher<LaserScan>> scans;
  std::shared_ptr<veer::Publisher<std_msgs::msg::Empty>> clear;
  veer::testing::Spinner io_spin;
};

TEST(CostmapComponent, LocalWindowFromScansAndTf) {
  LocalRig rig({"rolling_window:=true", "global_frame:=odom", "static_layer.enabled:=false",
                "footprint_radius:=0.1", "footprint_padding:=0.0",
                "inflation_layer.inflation_radius:=0.3", "update_frequency:=20.0",
                "publish_frequency:=20.0"});
  auto& seen = rig.seen;
  auto& costmap = rig.costmap;
  veer::Node& io = rig.io;

  // The robot at (1.013, 0.012) in odom; an obstacle 1 m ahead (off the cell boundaries).
  const double t0 = 100.0, x = 2.013, y = 0.012;
  auto send = [&](const LaserScan& m) {
    rig.tf.send(transform("odom", "base_link", t0, x - 1.0, y, 0.0));
    rig.tf.send(transform("odom", "base_link", t0 + 0.1, x - 1.0, y, 0.0));
    rig.scans->publish(m);  // Best effort: the waits below send again until it lands.
  };
  ASSERT_TRUE(veer::testing::wait_until([&] {
    send(scan_msg(t0 + 0.05, 1.0f));
    const auto g = seen.grid();
    return g && value_at(*g, x, y) == 100;
  })) << seen.all_logs() << debug_grid(seen.grid());
  const auto g = seen.grid();
  EXPECT_EQ(g->header().frame_id(), "odom");
  EXPECT_EQ(g->info().width(), 100u);
  EXPECT_EQ(g->info().height(), 100u);
  EXPECT_NEAR(g->info().resolution(), 0.05, 1e-6);
  EXPECT_NEAR(g->info().origin().position().x(), 1.0 - 2.5, 1e-6) << "centred on the robot";
  // The scaling of Nav2: 254 -> 100, 253 -> 99, 152 (0.15 m away) -> 59, 0 -> 0.
  EXPECT_EQ(value_at(*g, x - 0.05, y), 99);
  EXPECT_EQ(value_at(*g, x - 0.15, y), 59);
  EXPECT_EQ(value_at(*g, x - 0.5, y), 0);
  EXPECT_EQ(value_at(*g, x + 0.05, y), 99);
  for (const int8_t v : g->data()) ASSERT_TRUE(v >= 0 && v <= 100) << int(v);

  // In-process: the same costmap through the registry.
  auto view = veer::costmap::CostmapRegistry::instance().find("/local_costmap");
  ASSERT_NE(view, nullptr);
  EXPECT_EQ(view->frame_id(), "odom");
  EXPECT_EQ(view->cost_at(x, y), veer::core::kLethalObstacle);
  ASSERT_NE(veer::costmap::CostmapRegistry::instance().find_footprint("/local_costmap"), nullptr);
  // Its freshness: the stamp of the newest scan it took in.
  const int64_t scan_ns = veer::Time::from_seconds(t0 + 0.05).ns;
  EXPECT_EQ(veer::costmap::CostmapRegistry::instance().last_observation("/local_costmap"), scan_ns);

  // Bad scans: warned about on /rosout with the topic and the reason; the costmap stays.
  LaserScan short_scan = scan_msg(t0 + 0.05, 0.5f);
  short_scan.ranges().resize(100);
  ASSERT_TRUE(veer::testing::wait_until([&] {
    send(short_scan);
    return seen.logged("rejected scan on /scan", "ranges has 100 values but");
  })) << seen.all_logs();
  ASSERT_TRUE(veer::testing::wait_until([&] {
    send(scan_msg(t0 + 0.05, 0.5f, "camera"));
    return seen.logged("rejected scan on /scan", "no transform from 'camera' to 'odom'");
  })) << seen.all_logs();
  ASSERT_TRUE(veer::testing::wait_until([&] {
    send(scan_msg(t0 + 10.0, 0.5f));
    return seen.logged("rejected scan on /scan", "from the newest transform");
  })) << seen.all_logs();
  view = veer::costmap::CostmapRegistry::instance().find("/local_costmap");
  EXPECT_EQ(view->cost_at(x, y), veer::core::kLethalObstacle);
  EXPECT_EQ(view->cost_at(x - 0.5, y), veer::core::kFreeSpace) << "no 0.5 m scan got in";
  EXPECT_EQ(veer::costmap::CostmapRegistry::instance().last_observation("/local_costmap"), scan_ns)
      << "a rejected scan does not freshen the costmap";

  // Clearing through Nav2's service.
  auto client = io.create_client<nav2_msgs::srv::ClearEntireCostmap>(
      "/local_costmap/clear_entirely_local_costmap");
  client->call(nav2_msgs::srv::ClearEntireCostmap_Request(), 20s);
  ASSERT_TRUE(veer::testing::wait_until([&] {
    const auto g = seen.grid();
    return g && value_at(*g, x, y) == 0;
  }));
  EXPECT_EQ(veer::costmap::CostmapRegistry::instance().find("/local_costmap")->cost_at(x, y),
            veer::core::kFreeSpace);
  costmap.reset();
  EXPECT_EQ(veer::costmap::CostmapRegistry::instance().find("/local_costmap"), nullptr);
}

// A local costmap with `parameters`: a post 0.4 m ahead of the robot seen while the laser's
// range_min was 0.1 m, then a laser whose range_min is 0.5 m (the post now -inf) and a box 1 m
// to the left; then the navigator's clear recovery (an empty message on ~/clear). Whether the
// post is still there once the box is gone; `logs` gets /rosout.
bool post_survives_the_recoverys_clearing(std::vector<std::string> parameters,
                                          std::string& logs) {
  parameters.insert(parameters.end(),
                    {"rolling_window:=true", "global_frame:=odom", "static_layer.enabled:=false",
                     "footprint_radius:=0.1", "footprint_padding:=0.0",
                     "inflation_layer.enabled:=false", "update_frequency:=20.0"});
  LocalRig rig(parameters);
  auto& registry = veer::costmap::CostmapRegistry::instance();
  auto cost = [&](double wx, double wy) {
    const auto v = registry.find("/local_costmap");
    return v ? v->cost_at(wx, wy) : veer::core::kNoInformation;
  };
  const double t0 = 100.0, x = 0.013, y = 0.012;
  auto send = [&](double t, float ahead, float left, float range_min) {
    rig.tf.send(transform("odom", "base_link", t0, x, y, 0.0));
    rig.tf.send(transform("odom", "base_link", t0 + 0.1, x, y, 0.0));
    LaserScan m = scan_msg(t, ahead);
    m.ranges()[180] = left;
    m.range_min(range_min);
    rig.scans->publish(m);  // Best effort: the waits send again until one lands.
  };
  bool ok = veer::testing::wait_until([&] {
    send(t0 + 0.05, 0.4f, 1.0f, 0.1f);
    return cost(x + 0.4, y) == veer::core::kLethalObstacle &&
           cost(x, y + 1.0) == veer::core::kLethalObstacle;
  });
  EXPECT_TRUE(ok) << "the post and the box were not marked";
  const double t1 = t0 + 0.08;
  ok = ok && veer::testing::wait_until([&] {
         send(t1, -std::numeric_limits<float>::infinity(), 1.0f, 0.5f);
         return registry.last_observation("/local_costmap") == veer::Time::from_seconds(t1).ns;
       });
  EXPECT_TRUE(ok) << "the scan with range_min 0.5 m did not get in";
  EXPECT_EQ(cost(x + 0.4, y), veer::core::kLethalObstacle) << "a -inf reading clears nothing";
  ok = ok && veer::testing::wait_until([&] {
         rig.clear->publish(std_msgs::msg::Empty());
         return cost(x, y + 1.0) == veer::core::kFreeSpace;
       });
  EXPECT_TRUE(ok) << "the recovery's clearing did not forget the box 1 m away";
  const bool survived = cost(x + 0.4, y) == veer::core::kLethalObstacle;
  if (survived) {
    // Nav2's service forgets everything all the same.
    auto client = rig.io.create_client<nav2_msgs::srv::ClearEntireCostmap>(
        "/local_costmap/clear_entirely_local_costmap");
    client->call(nav2_msgs::srv::ClearEntireCostmap_Request(), 20s);
    EXPECT_TRUE(veer::testing::wait_until(
        [&] { return cost(x + 0.4, y) == veer::core::kFreeSpace; }))
        << "clear_entirely left the post";
  }
  // What the clearing said reaches /rosout in its own time.
  EXPECT_TRUE(veer::testing::wait_until(
      [&] { return rig.seen.logged("local_costmap", "clearing every obstacle"); }));
  logs = rig.seen.all_logs();
  return ok && survived;
}

TEST(CostmapComponent, TheRecoverysClearingKeepsWhatTheLaserCannotSeeAgain) {
  std::string logs;
  EXPECT_TRUE(post_survives_the_recoverys_clearing({}, logs))
      << "the post within range_min went: the laser cannot see it again from here\n" << logs;
  EXPECT_NE(logs.find("clearing every obstacle but those within 0.5 m of the laser"),
            std::string::npos) << logs;
  EXPECT_FALSE(post_survives_the_recoverys_clearing({"clear_keeps_blind_zone:=false"}, logs))
      << "clear_keeps_blind_zone false clears everything\n" << logs;
}

OccupancyGrid map_msg(float resolution = 0.1f) {
  OccupancyGrid m;
  m.header().frame_id("map");
  m.info().width(40);
  m.info().height(20);
  m.info().resolution(resolution);
  m.info().origin().position().x(-2.0);
  m.info().origin().position().y(-1.0);
  std::vector<int8_t> data(800, 0);
  for (int y = 0; y < 20; ++y) data[y * 40 + 30] = 100;     // A wall at x = 1.0 .. 1.1.
  for (int x = 0; x < 10; ++x) data[15 * 40 + x] = -1;       // Unknown at y = 0.5, x < -1.
  m.data(data);
  return m;
}

TEST(CostmapComponent, GlobalCostmapFromTheMap) {
  veer::testing::DomainLease domain;
  auto cm_ctx = veer::Context::create();
  auto io_ctx = veer::Context::create();
  veer::Node io(io_ctx, veer::testing::node_options("io"));
  auto maps = io.create_publisher<OccupancyGrid>("/map", veer::qos::map());
  maps->publish(map_msg());  // Before the costmap exists: transient local delivers it.
  auto costmap = make_costmap(cm_ctx, "global_costmap",
                              {"footprint_radius:=0.1", "footprint_padding:=0.0",
                               "inflation_layer.inflation_radius:=0.3", "publish_frequency:=20.0"});
  veer::testing::Spinner cm_spin(*cm_ctx);
  Observer seen(io, "/global_costmap/costmap");
  veer::testing::Spinner io_spin(*io_ctx);
  ASSERT_TRUE(veer::testing::wait_until([&] {
    const auto g = seen.grid();
    return g && g->info().width() == 40u;
  })) << seen.all_logs();
  const auto g = seen.grid();
  EXPECT_EQ(g->header().frame_id(), "map");
  EXPECT_EQ(g->info().height(), 20u);
  EXPECT_NEAR(g->info().origin().position().x(), -2.0, 1e-9);
  EXPECT_EQ(value_at(*g, 1.05, 0.05), 100);
  EXPECT_EQ(value_at(*g, 0.95, 0.05), 99);
  EXPECT_EQ(value_at(*g, -1.55, 0.55), -1);
  EXPECT_EQ(value_at(*g, -1.55, 0.05), 0);

  // Bad maps: warned about with the topic and the reason; the costmap keeps the good one.
  OccupancyGrid bad = map_msg();
  bad.data().resize(799);
  maps->publish(bad);
  ASSERT_TRUE(veer::testing::wait_until(
      [&] { return seen.logged("rejected map on /map", "data has 799 values"); }))
      << seen.all_logs();
  auto view = veer::costmap::CostmapRegistry::instance().find("/global_costmap");
  ASSERT_NE(view, nullptr);
  EXPECT_EQ(view->size_x(), 40);
  EXPECT_EQ(view->cost_at(1.05, 0.05), veer::core::kLethalObstacle);
}

std::string start_error(const std::vector<std::string>& parameters) {
  veer::ContextOptions o;
  o.dds_enabled = false;
  auto ctx = veer::Context::create(o);
  try {
    make_costmap(ctx, "costmap", parameters);
  } catch (const veer::Error& e) {
    return e.what();
  }
  return "";
}

TEST(CostmapComponent, ParametersAreCheckedAtStart) {
  EXPECT_EQ(start_error({}), "");
  std::string e = start_error({"footprint:=[0.3, 0.2, -0.3, 0.2]"});
  EXPECT_NE(e.find("footprint"), std::string::npos) << e;
  EXPECT_NE(e.find("at least 3 points, got 2"), std::string::npos) << e;
  e = start_error({"obstacle_layer.hit_probability:=1.5"});
  EXPECT_NE(e.find("obstacle_layer.hit_probability"), std::string::npos) << e;
  e = start_error({"obstacle_layer.max_obstacle_height:=-1.0"});
  EXPECT_NE(e.find("obstacle_layer.max_obstacle_height"), std::string::npos) << e;
  e = start_error({"inflation_layer.inflation_radius:=-0.1"});
  EXPECT_NE(e.find("inflation_layer.inflation_radius"), std::string::npos) << e;
  e = start_error({"rolling_window:=3"});
  EXPECT_NE(e.find("rolling_window"), std::string::npos) << e;
}

}  // namespace
}  // namespace veer_costmap
