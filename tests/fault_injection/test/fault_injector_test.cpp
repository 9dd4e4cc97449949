// The fault schedule's checks, and the FaultInjector component on sim time in one process:
// outside a fault it forwards every message unchanged; inside one it drops, blanks, freezes
// or holds the stamp of exactly the stream and the frames the schedule names.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <nav_msgs/msg/odometry.hpp>
#include <sensor_msgs/msg/laser_scan.hpp>
#include <tf2_msgs/msg/tf_message.hpp>

#include "veer_fault_injection/fault_schedule.hpp"
#include "veer_runtime/component_loader.hpp"
#include "veer_runtime/container.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/testing.hpp"

namespace {

namespace F = veer::fault;
const std::vector<F::Stream> kAll{F::Stream::kScan, F::Stream::kOdom, F::Stream::kTf};

std::string schedule_error(const std::vector<std::string>& topics, const std::vector<std::string>& modes,
                           const std::vector<double>& starts, const std::vector<double>& durations,
                           const std::vector<F::Stream>& relayed = kAll) {
  try {
    F::FaultSchedule::from_lists(topics, modes, starts, durations, relayed);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(FaultSchedule, FindsTheActiveFaultOfAStream) {
  const auto s = F::FaultSchedule::from_lists({"scan", "odom", "scan"}, {"drop", "freeze", "all_nan"},
                                              {1.0, 1.5, 3.0}, {1.0, 0.5, 2.0}, kAll);
  EXPECT_FALSE(s.active(F::Stream::kScan, 0.99));
  EXPECT_EQ(s.active(F::Stream::kScan, 1.0), 0u);
  EXPECT_FALSE(s.active(F::Stream::kScan, 2.0));  // the end is exclusive
  EXPECT_EQ(s.active(F::Stream::kScan, 4.9), 2u);
  EXPECT_EQ(s.active(F::Stream::kOdom, 1.7), 1u);
  EXPECT_FALSE(s.active(F::Stream::kTf, 1.7));
  EXPECT_EQ(s.faults()[2].describe(), "scan: all_nan from 3 s for 2 s");
}

TEST(FaultSchedule, RejectsBadEntriesNamingThem) {
  EXPECT_NE(schedule_error({"scan"}, {"drop", "drop"}, {1}, {1}).find("one entry per fault"),
            std::string::npos);
  EXPECT_EQ(schedule_error({"lidar"}, {"drop"}, {1}, {1}),
            "faults.topic[0]: unknown stream 'lidar' (expected scan, odom or tf)");
  EXPECT_EQ(schedule_error({"scan"}, {"explode"}, {1}, {1}),
            "faults.mode[0]: unknown mode 'explode' (expected drop, all_inf, all_nan, freeze, "
            "stale_stamp or throw)");
  EXPECT_EQ(schedule_error({"odom"}, {"all_nan"}, {1}, {1}),
            "faults.mode[0]: 'all_nan' is for the scan only, not for odom");
  EXPECT_EQ(schedule_error({"scan"}, {"drop"}, {-1}, {1}), "faults.start_s[0]: -1 is not a time >= 0");
  EXPECT_EQ(schedule_error({"scan"}, {"drop"}, {1}, {0}), "faults.duration_s[0]: 0 is not a duration > 0");
  EXPECT_EQ(schedule_error({"tf"}, {"drop"}, {1}, {1}, {F::Stream::kScan}),
            "faults.topic[0]: 'tf' is not relayed (add it to 'relay')");
  EXPECT_NE(schedule_error({"scan", "scan"}, {"drop", "all_inf"}, {1, 1.5}, {1, 1}).find("overlap on scan"),
            std::string::npos);
  EXPECT_EQ(schedule_error({"scan", "scan"}, {"drop", "all_inf"}, {1, 2}, {1, 1}), "");  // back to back
}

// The injector between probe publishers (scan_in, odom_in, tf_in) and probe subscribers
// (scan, odom, /tf), stepped by hand on sim time.
struct Rig {
  explicit Rig(const std::vector<std::string>& params) {
    veer::ContextOptions o;
    o.dds_enabled = false;
    context = veer::Context::create(o);
    context->time_source()->set_active(true);
    context->time_source()->set_sim_time(veer::Time::from_seconds(0.0));
    container = std::make_unique<veer::Container>(context);
    veer::ComponentSpec spec;
    spec.package = "";  // linked into the test
    spec.plugin = "veer_fault_injection::FaultInjector";
    spec.name = "fault_injector";
    std::vector<std::string> all{"use_sim_time:=true", "absolute_times:=true"};
    all.insert(all.end(), params.begin(), params.end());
    spec.parameters = veer::parse_command_line_overrides(all);
    container->load(spec);
    node = std::make_unique<veer::Node>(context, veer::testing::node_options("probe"));
    scan_in = node->create_publisher<sensor_msgs::msg::LaserScan>("/scan_in", veer::qos::sensor_data());
    odom_in = node->create_publisher<nav_msgs::msg::Odometry>("/odom_in", veer::qos::default_profile());
    tf_in = node->create_publisher<tf2_msgs::msg::TFMessage>("/tf_in", veer::qos::tf());
    scan_sub = node->create_subscription<sensor_msgs::msg::LaserScan>(
        "/scan", veer::qos::sensor_data(), [this](const sensor_msgs::msg::LaserScan& m) { scans.push_back(m); });
    odom_sub = node->create_subscription<nav_msgs::msg::Odometry>(
        "/odom", veer::qos::default_profile(), [this](const nav_msgs::msg::Odometry& m) { odoms.push_back(m); });
    tf_sub = node->create_subscription<tf2_msgs::msg::TFMessage>(
        "/tf", veer::qos::tf(), [this](const tf2_msgs::msg::TFMessage& m) { tfs.push_back(m); });
  }

  template <class Header>
  static void stamp(Header& h, veer::Time t) {
    h.stamp().sec(t.sec());
    h.stamp().nanosec(t.nanosec());
  }

  // Sets the clock to `t` and sends one of each, with `value` in the data and `t` as the stamp.
  void feed(double t_s, double value) {
    const veer::Time t = veer::Time::from_seconds(t_s);
    context->time_source()->set_sim_time(t);
    sensor_msgs::msg::LaserScan s;
    stamp(s.header(), t);
    s.ranges(std::vector<float>(4, static_cast<float>(value)));
    scan_in->publish(s);
    nav_msgs::msg::Odometry od;
    stamp(od.header(), t);
    od.twist().twist().linear().x(value);
    odom_in->publish(od);
    tf2_msgs::msg::TFMessage tf;
    for (const char* child : {"odom", "base_link"}) {
      geometry_msgs::msg::TransformStamped ts;
      stamp(ts.header(), t);
      ts.header().frame_id(std::string(child) == "odom" ? "map" : "odom");
      ts.child_frame_id(child);
      ts.transform().translation().x(value);
      tf.transforms().push_back(ts);
    }
    tf_in->publish(tf);
    context->executor().spin_until_idle();
  }

  std::shared_ptr<veer::Context> context;
  std::unique_ptr<veer::Container> container;
  std::unique_ptr<veer::Node> node;
  std::shared_ptr<veer::Publisher<sensor_msgs::msg::LaserScan>> scan_in;
  std::shared_ptr<veer::Publisher<nav_msgs::msg::Odometry>> odom_in;
  std::shared_ptr<veer::Publisher<tf2_msgs::msg::TFMessage>> tf_in;
  std::shared_ptr<veer::Subscription<sensor_msgs::msg::LaserScan>> scan_sub;
  std::shared_ptr<veer::Subscription<nav_msgs::msg::Odometry>> odom_sub;
  std::shared_ptr<veer::Subscription<tf2_msgs::msg::TFMessage>> tf_sub;
  std::vector<sensor_msgs::msg::LaserScan> scans;
  std::vector<nav_msgs::msg::Odometry> odoms;
  std::vector<tf2_msgs::msg::TFMessage> tfs;
};

double seconds(const builtin_interfaces::msg::Time& t) { return veer::Time::from_msg(t.sec(), t.nanosec()).seconds(); }

TEST(FaultInjector, DropsAndBlanksTheScanOnlyWhileItsFaultsLast) {
  Rig rig({"faults.topic:=[scan, scan]", "faults.mode:=[drop, all_nan]", "faults.start_s:=[1.0, 2.0]",
           "faults.duration_s:=[0.5, 0.5]"});
  for (int i = 0; i < 30; ++i) rig.feed(0.1 * i, 1.0 + i);  // 0.0 .. 2.9 s
  // Dropped: 1.0 .. 1.4 (5 scans); all NaN: 2.0 .. 2.4 (5 scans); the rest as sent.
  ASSERT_EQ(rig.scans.size(), 25u);
  int nan = 0;
  for (const auto& s : rig.scans) {
    const double t = seconds(s.header().stamp());
    EXPECT_FALSE(t > 0.95 && t < 1.45) << t;
    const bool blank = t > 1.95 && t < 2.45;
    for (const float r : s.ranges()) {
      EXPECT_EQ(std::isnan(r), blank) << t;
      if (!blank) {
        EXPECT_FLOAT_EQ(r, static_cast<float>(1.0 + std::round(t * 10)));
      }
    }
    nan += blank;
  }
  EXPECT_EQ(nan, 5);
  EXPECT_EQ(rig.odoms.size(), 30u);  // the other streams untouched
  EXPECT_EQ(rig.tfs.size(), 30u);
}

TEST(FaultInjector, FreezesOdometryAndHoldsTheStampOfTheNamedTransforms) {
  Rig rig({"faults.topic:=[odom, tf, scan]", "faults.mode:=[freeze, stale_stamp, all_inf]",
           "faults.start_s:=[1.0, 1.0, 1.0]", "faults.duration_s:=[1.0, 1.0, 1.0]",
           "tf_child_frames:=[odom]"});
  for (int i = 0; i < 25; ++i) rig.feed(0.1 * i, 1.0 + i);
  ASSERT_EQ(rig.odoms.size(), 25u);
  ASSERT_EQ(rig.tfs.size(), 25u);
  for (int i = 0; i < 25; ++i) {
    const bool faulted = i >= 10 && i < 20;
    // Odometry: the last message before the fault (0.9 s, value 10), stamp and all.
    EXPECT_DOUBLE_EQ(rig.odoms[i].twist().twist().linear().x(), faulted ? 10.0 : 1.0 + i);
    EXPECT_NEAR(seconds(rig.odoms[i].header().stamp()), faulted ? 0.9 : 0.1 * i, 1e-9);
    // tf: map -> odom keeps its data but its stamp stays at 0.9 s; odom -> base_link passes.
    const auto& ts = rig.tfs[i].transforms();
    ASSERT_EQ(ts.size(), 2u);
    EXPECT_EQ(ts[0].child_frame_id(), "odom");
    EXPECT_DOUBLE_EQ(ts[0].transform().translation().x(), 1.0 + i);
    EXPECT_NEAR(seconds(ts[0].header().stamp()), faulted ? 0.9 : 0.1 * i, 1e-9);
    EXPECT_NEAR(seconds(ts[1].header().stamp()), 0.1 * i, 1e-9);
    EXPECT_EQ(std::isinf(rig.scans[i].ranges()[0]), faulted);
  }
}

TEST(FaultInjector, DroppedTransformsLeaveTheOthersAndTimesCountFromTheFirstMessage) {
  // Relative times: the fault begins 1 s after the first relayed message (at 5 s).
  Rig rig({"absolute_times:=false", "relay:=[tf]", "faults.topic:=[tf]", "faults.mode:=[drop]",
           "faults.start_s:=[1.0]", "faults.duration_s:=[0.5]", "tf_child_frames:=[base_link]"});
  for (int i = 0; i < 20; ++i) rig.feed(5.0 + 0.1 * i, 1.0);
  ASSERT_EQ(rig.tfs.size(), 20u);
  for (int i = 0; i < 20; ++i) {
    const bool faulted = i >= 10 && i < 15;
    ASSERT_EQ(rig.tfs[i].transforms().size(), faulted ? 1u : 2u) << i;
    EXPECT_EQ(rig.tfs[i].transforms()[0].child_frame_id(), "odom");
  }
  EXPECT_TRUE(rig.scans.empty());  // not relayed
}

TEST(FaultInjector, AThrowFaultThrowsFromTheCallbackAndTheRestRunsOn) {
  // VEER_ON_EXCEPTION unset: the runtime reports the fault and abandons the callback.
  Rig rig({"faults.topic:=[odom]", "faults.mode:=[throw]", "faults.start_s:=[1.0]",
           "faults.duration_s:=[0.5]"});
  for (int i = 0; i < 20; ++i) rig.feed(0.1 * i, 1.0);
  EXPECT_EQ(rig.odoms.size(), 15u);  // 1.0 .. 1.4 threw
  EXPECT_EQ(rig.scans.size(), 20u);
  EXPECT_EQ(rig.tfs.size(), 20u);
}

TEST(FaultInjector, RefusesABadScheduleNamingTheComponentAndTheEntry) {
  try {
    Rig rig({"faults.topic:=[odom]", "faults.mode:=[all_inf]", "faults.start_s:=[1.0]",
             "faults.duration_s:=[1.0]"});
    FAIL() << "a bad schedule was accepted";
  } catch (const veer::ConfigError& e) {
    EXPECT_STREQ(e.what(), "/fault_injector: faults.mode[0]: 'all_inf' is for the scan only, not for odom");
  }
  EXPECT_THROW(Rig({"relay:=[scan, scan]"}), veer::ConfigError);
  EXPECT_THROW(Rig({"relay:=[]"}), veer::ConfigError);
}

}  // namespace
