// The CARMEN parser on small hand-written logs and on the shipped Intel and ACES logs.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "veer_localization/carmen_log.hpp"

namespace veer::localization {
namespace {

namespace fs = std::filesystem;

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("veer_carmen_" + name);
  std::ofstream(p) << text;
  return p.string();
}

std::string flaser(int n, double range, double x, double y, double th, double ox, double oy,
                   double oth) {
  std::string s = "FLASER " + std::to_string(n);
  for (int i = 0; i < n; ++i) s += " " + std::to_string(range);
  for (double v : {x, y, th, ox, oy, oth}) s += " " + std::to_string(v);
  return s + " 1.0 host 1.0\n";
}

TEST(CarmenLog, ParsesScansAndIntegratesOdometry) {
  const std::string text = "# comment\nPARAM robot_x 0 nohost 0\n"
                           "ODOM 0 0 0 0 0 0 1.0 h 1.0\n"
                           "ODOM 0.5 0 0 0 0 0 1.1 h 1.1\n" +
                           flaser(4, 2.0, 0.6, 0.1, 0.05, 0.5, 0.0, 0.0) +
                           "ODOM 1.0 0 0.1 0 0 0 1.2 h 1.2\n" +
                           flaser(4, 3.0, 1.1, 0.1, 0.15, 1.0, 0.0, 0.1);
  const auto path = write_temp("ok.log", text);
  const CarmenLog log = read_carmen_log(path);
  ASSERT_EQ(log.scans.size(), 2u);
  EXPECT_TRUE(log.issues.empty());
  EXPECT_EQ(log.scans[0].ranges.size(), 4u);
  EXPECT_FLOAT_EQ(log.scans[1].ranges[0], 3.0f);
  EXPECT_NEAR(log.scans[0].reference.x, 0.6, 1e-9);
  EXPECT_NEAR(log.scans[1].reference.theta, 0.15, 1e-9);
  EXPECT_EQ(log.scans[0].line, 5u);
  EXPECT_TRUE(log.scans[1].has_odometry);
  EXPECT_NEAR(log.scans[1].odometry.x, 1.0, 1e-9);
  EXPECT_NEAR(log.scans[1].odometry.theta, 0.1, 1e-9);
  EXPECT_FALSE(log.flaser_odometry_is_reference);
}

TEST(CarmenLog, BadLinesAreReportedWithTheirLineNumber) {
  const std::string text = "ODOM 0 0 0 0 0 0 1.0 h 1.0\n"
                           "FLASER 3 1.0 2.0\n"                   // too short
                           "ODOM 0 zero 0 0 0 0 1.0 h 1.0\n" +    // not a number
                           flaser(2, 1.0, 0, 0, 0, 0, 0, 0);
  const auto path = write_temp("bad.log", text);
  const CarmenLog log = read_carmen_log(path);
  EXPECT_EQ(log.scans.size(), 1u);
  ASSERT_EQ(log.issues.size(), 2u);
  EXPECT_EQ(log.issues[0].line, 2u);
  EXPECT_NE(log.issues[0].message.find("FLASER"), std::string::npos);
  EXPECT_EQ(log.issues[1].line, 3u);
  EXPECT_NE(log.issues[1].message.find("'zero'"), std::string::npos);

  CarmenOptions stop;
  stop.stop_on_error = true;
  try {
    read_carmen_log(path, stop);
    FAIL() << "expected CarmenError";
  } catch (const CarmenError& e) {
    EXPECT_NE(std::string(e.what()).find(":2:"), std::string::npos) << e.what();
  }
}

TEST(CarmenLog, OdometryJumpIsReportedAndDropped) {
  const std::string text = "ODOM 0 0 0 0 0 0 1.0 h 1.0\n"
                           "ODOM 0.1 0 0 0 0 0 1.1 h 1.1\n"
                           "ODOM 5.1 0 0 0 0 0 1.2 h 1.2\n"  // a 5 m jump
                           "ODOM 5.2 0 0 0 0 0 1.3 h 1.3\n" +
                           flaser(2, 1.0, 0, 0, 0, 0, 0, 0);
  const CarmenLog log = read_carmen_log(write_temp("jump.log", text));
  EXPECT_EQ(log.odom_jumps, 1u);
  ASSERT_EQ(log.issues.size(), 1u);
  EXPECT_EQ(log.issues[0].line, 3u);
  EXPECT_NE(log.issues[0].message.find("jump"), std::string::npos);
  ASSERT_EQ(log.scans.size(), 1u);
  EXPECT_NEAR(log.scans[0].odometry.x, 0.2, 1e-9);
}

TEST(CarmenLog, MissingFileIsAnError) {
  EXPECT_THROW(read_carmen_log("/nonexistent/veer.log"), CarmenError);
}

void check_shipped(const std::string& name, std::size_t scans, std::size_t beams) {
  const fs::path path = fs::path(VEER_SHARED_DATA_DIR) / "carmen" / name;
  if (!fs::exists(path)) GTEST_SKIP() << path << " is absent (../shared/data not here)";
  const CarmenLog log = read_carmen_log(path.string());
  EXPECT_EQ(log.scans.size(), scans);
  EXPECT_TRUE(log.issues.empty()) << log.issues.front().line << ": "
                                  << log.issues.front().message;
  for (const auto& s : log.scans) ASSERT_EQ(s.ranges.size(), beams);
  // These corrected logs carry the reference pose in FLASER's odom fields too; the odometry
  // comes from the ODOM stream and must differ from the reference, but only by drift.
  EXPECT_TRUE(log.flaser_odometry_is_reference);
  EXPECT_GT(log.anchor_records, scans / 2);
  double step_error = 0.0;
  for (std::size_t i = 1; i < log.scans.size(); ++i) {
    const Pose2D ref = log.scans[i - 1].reference.between(log.scans[i].reference);
    const Pose2D odo = log.scans[i - 1].odometry.between(log.scans[i].odometry);
    step_error += std::hypot(ref.x - odo.x, ref.y - odo.y);
  }
  step_error /= static_cast<double>(log.scans.size() - 1);
  EXPECT_GT(step_error, 0.01);
  EXPECT_LT(step_error, 0.15);
}

TEST(CarmenLog, ShippedIntelLog) { check_shipped("intel-corrected.log.gz", 910, 180); }
TEST(CarmenLog, ShippedAcesLog) { check_shipped("aces-corrected.log.gz", 440, 180); }

}  // namespace
}  // namespace veer::localization
