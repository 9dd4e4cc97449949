// AMCL in a library-level simulation on the synthetic room: convergence from a wrong initial
// guess, global localization, recovery of a kidnapped robot, KLD bounds, bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "synthetic_world.hpp"
#include "veer_localization/amcl.hpp"

namespace veer::localization {
namespace {

// Drives `truth` around a loop in the room; odometry drifts (scaled by 1.03 in translation and
// 0.98 in rotation); calls `check` after every scan.
template <class F>
void drive(Amcl& amcl, const OccupancyMap& map, Pose2D& truth, Pose2D& odom, int steps, F check) {
  for (int i = 0; i < steps; ++i) {
    // A square-ish path: forward 0.1 m, turning at the walls.
    Pose2D step{0.1, 0.0, 0.0};
    const Pose2D ahead = truth * Pose2D{1.2, 0.0, 0.0};
    if (ahead.x < 0.8 || ahead.x > 11.2 || ahead.y < 0.8 || ahead.y > 8.2) step = {0.02, 0.0, 0.15};
    truth = truth * step;
    odom = odom * Pose2D{step.x * 1.03, step.y, step.theta * 0.98};
    amcl.update(odom, test::scan_at(map, truth));
    check(i);
  }
}

// The error of the pose AMCL would publish now: map_from_odom * odom.
double error_of(const Amcl& amcl, const Pose2D& truth, const Pose2D& odom) {
  const Pose2D e = amcl.map_from_odom() * odom;
  return std::hypot(e.x - truth.x, e.y - truth.y);
}

class AmclModels : public ::testing::TestWithParam<std::string> {};

TEST_P(AmclModels, ConvergesFromAWrongInitialGuess) {
  const OccupancyMap map = test::room_map();
  AmclConfig c;
  c.seed = 7;
  c.laser_model = GetParam();
  Amcl amcl(c, map);
  Pose2D truth{3.5, 4.0, 0.0}, odom{0, 0, 0};
  // The guess is 0.6 m and 0.3 rad off, with a covariance that covers the truth.
  amcl.initialize({4.0, 3.7, 0.3}, Eigen::Vector3d(0.25, 0.25, 0.07).asDiagonal());
  amcl.update(odom, test::scan_at(map, truth));
  double final_error = 1e9, final_heading = 1e9;
  drive(amcl, map, truth, odom, 80, [&](int) {
    final_error = error_of(amcl, truth, odom);
    final_heading = std::abs(normalize_angle((amcl.map_from_odom() * odom).theta - truth.theta));
  });
  // Nav2's defaults (alpha 0.2, sigma_hit 0.2) keep a wide cloud: a bound, not a precision.
  EXPECT_LT(final_error, 0.15);
  EXPECT_LT(final_heading, 0.08);
  // The filter shrank towards min_particles once it was sure.
  EXPECT_LT(amcl.particles().size(), 2000u);
  EXPECT_GE(amcl.particles().size(), 500u);
  EXPECT_LT(amcl.estimate().covariance(0, 0), 0.1);
}

INSTANTIATE_TEST_SUITE_P(LaserModels, AmclModels,
                         ::testing::Values("likelihood_field", "likelihood_field_product"));

TEST(Amcl, UnknownLaserModelIsNamed) {
  AmclConfig c;
  c.laser_model = "beam";
  EXPECT_NE(c.validate().find("'beam'"), std::string::npos) << c.validate();
}

TEST(Amcl, GlobalLocalization) {
  const OccupancyMap map = test::room_map();
  AmclConfig c;
  c.seed = 3;
  Amcl amcl(c, map);
  amcl.global_localization();
  EXPECT_EQ(amcl.particles().size(), 2000u);
  Pose2D truth{6.5, 2.0, 1.0}, odom{1, 1, 1};
  amcl.update(odom, test::scan_at(map, truth));
  double err = 1e9;
  drive(amcl, map, truth, odom, 150, [&](int) { err = error_of(amcl, truth, odom); });
  EXPECT_LT(err, 0.15);
}

// Heading error of the pose AMCL would publish now.
double heading_error_of(const Amcl& amcl, const Pose2D& truth, const Pose2D& odom) {
  return std::abs(normalize_angle((amcl.map_from_odom() * odom).theta - truth.theta));
}

// Localized at `truth` after a short drive: the start of the kidnapping tests.
void localize(Amcl& amcl, const OccupancyMap& map, Pose2D& truth, Pose2D& odom) {
  amcl.initialize(truth, Eigen::Vector3d(0.01, 0.01, 0.005).asDiagonal());
  amcl.update(odom, test::scan_at(map, truth));
  drive(amcl, map, truth, odom, 30, [](int) {});
}

TEST(Amcl, RecoversAKidnappedRobot) {
  const OccupancyMap map = test::room_map();
  AmclConfig c;
  c.seed = 11;
  Amcl amcl(c, map);
  Pose2D truth{3.0, 4.5, 0.0}, odom{0, 0, 0};
  localize(amcl, map, truth, odom);
  ASSERT_LT(error_of(amcl, truth, odom), 0.15);
  // Kidnap: the robot is carried to the other side of the room; odometry knows nothing.
  truth = {9.5, 5.5, 2.5};
  int recovered_at = -1, injected = 0;
  for (int i = 0; i < 400 && recovered_at < 0; ++i) {
    Pose2D step{0.1, 0.0, 0.0};
    const Pose2D ahead = truth * Pose2D{1.2, 0.0, 0.0};
    if (ahead.x < 0.8 || ahead.x > 11.2 || ahead.y < 0.8 || ahead.y > 8.2) step = {0.02, 0.0, 0.15};
    truth = truth * step;
    odom = odom * step;
    injected += amcl.update(odom, test::scan_at(map, truth)).random_particles;
    if (error_of(amcl, truth, odom) < 0.2 && amcl.estimate().cluster_weight > 0.5) recovered_at = i;
  }
  EXPECT_GT(injected, 0) << "augmented MCL never injected random particles";
  EXPECT_GE(recovered_at, 0) << "not recovered after 400 steps (40 m)";
  EXPECT_LT(recovered_at, 300);
}

TEST(Amcl, FitOfTheTruePoseAndOfAWrongOne) {
  const OccupancyMap map = test::room_map();
  Amcl amcl(AmclConfig{}, map);
  const Pose2D truth{3.0, 4.5, 0.3};
  const RangeScan scan = test::scan_at(map, truth);
  EXPECT_GT(amcl.fit(truth, scan), 0.97);
  EXPECT_GT(amcl.fit({3.05, 4.45, 0.3}, scan), 0.9);   // a few centimetres off: still fits
  EXPECT_LT(amcl.fit({9.5, 5.5, 2.5}, scan), 0.5);     // the other side of the room
  EXPECT_LT(amcl.fit({3.0, 4.5, 0.3 + M_PI / 2}, scan), 0.5);  // turned
  RangeScan blind = scan;
  for (auto& r : blind.ranges) r = std::numeric_limits<float>::infinity();
  EXPECT_EQ(amcl.fit(truth, blind), 0.0);  // no beam used
}

// The kidnapped robot does not move at all after being carried off (a controller that finds
// nothing admissible on the wrong pose): the filter judges itself lost and keeps updating on
// every scan, with random particles from the measurement, until it has found the robot; then
// it updates only after travel again.
TEST(Amcl, RelocalizesAKidnappedRobotStandingStill) {
  const OccupancyMap map = test::room_map();
  AmclConfig c;
  c.seed = 5;
  Amcl amcl(c, map);
  Pose2D truth{3.0, 4.5, 0.0}, odom{0, 0, 0};
  localize(amcl, map, truth, odom);
  ASSERT_LT(error_of(amcl, truth, odom), 0.15);
  ASSERT_FALSE(amcl.lost());
  truth = {9.5, 5.5, 2.5};  // carried to the other side of the room, turned; odometry still
  const RangeScan scan = test::scan_at(map, truth);
  const AmclStep first = amcl.update(odom, scan, /*force=*/true);  // as after travel
  EXPECT_TRUE(first.lost);
  EXPECT_LT(first.fit, c.lost_fit);
  EXPECT_GT(first.random_particles, 0);
  int found_at = -1;
  for (int i = 0; i < 50 && found_at < 0; ++i) {
    const AmclStep step = amcl.update(odom, scan);
    ASSERT_TRUE(step.updated) << "scan " << i << ": a lost filter updates without travel";
    if (!step.lost) found_at = i;
  }
  ASSERT_GE(found_at, 0) << "still lost after 50 scans (5 s at 10 Hz)";
  EXPECT_LT(error_of(amcl, truth, odom), 0.2);
  EXPECT_LT(heading_error_of(amcl, truth, odom), 0.2);
  // Found: standing still again gives no update (no overconfidence from one repeated scan).
  EXPECT_FALSE(amcl.update(odom, scan).updated);
  EXPECT_FALSE(amcl.lost());
}

// The same with the detection off (nav2_amcl's behaviour): no travel, no update, no recovery.
TEST(Amcl, WithoutLostDetectionAStandingRobotIsNeverFound) {
  const OccupancyMap map = test::room_map();
  AmclConfig c;
  c.seed = 5;
  c.lost_fit = 0.0;
  Amcl amcl(c, map);
  Pose2D truth{3.0, 4.5, 0.0}, odom{0, 0, 0};
  localize(amcl, map, truth, odom);
  truth = {9.5, 5.5, 2.5};
  const RangeScan scan = test::scan_at(map, truth);
  EXPECT_EQ(amcl.update(odom, scan, true).fit, -1.0);
  int updates = 0;
  for (int i = 0; i < 50; ++i) updates += amcl.update(odom, scan).updated ? 1 : 0;
  EXPECT_EQ(updates, 0);
  EXPECT_GT(error_of(amcl, truth, odom), 1.0);
}

// Global localization of a robot that does not move: spread over the map, the filter is lost
// from the start and searches on every scan. Found while standing, it is as close as the fit
// tells (sigma_hit 0.2: a beam fits within 0.45 m); driving on, it converges.
TEST(Amcl, GlobalLocalizationStandingStillThenDriving) {
  const OccupancyMap map = test::room_map();
  AmclConfig c;
  c.seed = 9;
  c.laser_model = "likelihood_field_product";
  Amcl amcl(c, map);
  amcl.global_localization();
  EXPECT_TRUE(amcl.lost());
  Pose2D truth{6.5, 2.0, 1.0}, odom{1, 1, 1};
  const RangeScan scan = test::scan_at(map, truth);
  int found_at = -1;
  for (int i = 0; i < 50 && found_at < 0; ++i) {
    if (!amcl.update(odom, scan).lost) found_at = i;
  }
  ASSERT_GE(found_at, 0) << "not found within 50 scans";
  EXPECT_LT(error_of(amcl, truth, odom), 0.5);
  EXPECT_LT(heading_error_of(amcl, truth, odom), 0.3);
  drive(amcl, map, truth, odom, 30, [](int) {});
  EXPECT_LT(error_of(amcl, truth, odom), 0.15);
  EXPECT_LT(heading_error_of(amcl, truth, odom), 0.1);
}

TEST(Amcl, KldBound) {
  const OccupancyMap map = test::room_map();
  Amcl amcl(AmclConfig{}, map);
  EXPECT_EQ(amcl.kld_limit(1), 500);
  EXPECT_EQ(amcl.kld_limit(5), 500);      // few bins: the minimum
  EXPECT_EQ(amcl.kld_limit(100000), 2000);  // spread out: the maximum
  EXPECT_GT(amcl.kld_limit(60), amcl.kld_limit(40));
}

TEST(Amcl, UpdatesOnlyPastThresholdsAndRejectsBadInput) {
  const OccupancyMap map = test::room_map();
  Amcl amcl(AmclConfig{}, map);
  const Pose2D truth{3.0, 4.5, 0.0};
  RangeScan scan = test::scan_at(map, truth);
  EXPECT_FALSE(amcl.update({0, 0, 0}, scan).updated);  // no initial pose
  EXPECT_NE(amcl.update({0, 0, 0}, scan).warning.find("initial pose"), std::string::npos);
  amcl.initialize(truth, Eigen::Vector3d(0.01, 0.01, 0.005).asDiagonal());
  EXPECT_TRUE(amcl.update({0, 0, 0}, scan).updated);     // first scan after initialising
  EXPECT_FALSE(amcl.update({0.1, 0, 0.1}, scan).updated);  // below 0.25 m and 0.2 rad
  EXPECT_TRUE(amcl.update({0.26, 0, 0}, scan).updated);
  EXPECT_TRUE(amcl.update({0.26, 0, 0.21}, scan).updated);
  const AmclStep jump = amcl.update({10.0, 0, 0.21}, scan);
  EXPECT_FALSE(jump.updated);
  EXPECT_NE(jump.warning.find("odometry jump"), std::string::npos) << jump.warning;
  RangeScan empty = scan;
  for (auto& r : empty.ranges) r = std::numeric_limits<float>::infinity();
  const AmclStep blind = amcl.update({10.5, 0, 0.21}, empty);
  EXPECT_FALSE(blind.updated);
  EXPECT_NE(blind.warning.find("usable beams"), std::string::npos) << blind.warning;
}

}  // namespace
}  // namespace veer::localization
