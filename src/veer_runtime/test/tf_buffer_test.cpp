// Tests of TransformBuffer: chained and inverse lookups, interpolation, errors, pruning.
#include "veer_runtime/tf_buffer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <thread>

namespace veer {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Isometry3d pose(double x, double y, double z, double yaw) {
  return make_transform(Eigen::Vector3d(x, y, z),
                        Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())));
}

StampedTransform stamped(double seconds, const std::string& parent, const std::string& child,
                         const Eigen::Isometry3d& parent_from_child) {
  return StampedTransform{Time::from_seconds(seconds), parent, child, parent_from_child};
}

double yaw_of(const Eigen::Isometry3d& transform) {
  const Eigen::Matrix3d r = transform.linear();
  return std::atan2(r(1, 0), r(0, 0));
}

// Expects 'action' to throw a TransformError of 'kind' whose message contains 'text'.
void expect_error(const std::function<void()>& action, TransformError::Kind kind,
                  const std::string& text) {
  try {
    action();
    ADD_FAILURE() << "no TransformError";
  } catch (const TransformError& e) {
    EXPECT_EQ(e.kind(), kind) << e.what();
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

// map -> odom (dynamic, constant), odom -> base_link (dynamic, moving), base_link -> laser
// and base_link -> camera (static).
class RobotTreeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    buffer_.set_transform(stamped(1, "map", "odom", pose(10, 0, 0, kPi / 2)), "amcl", false);
    buffer_.set_transform(stamped(3, "map", "odom", pose(10, 0, 0, kPi / 2)), "amcl", false);
    buffer_.set_transform(stamped(1, "odom", "base_link", pose(1, 0, 0, 0)), "odometry", false);
    buffer_.set_transform(stamped(2, "odom", "base_link", pose(2, 0, 0, kPi / 2)), "odometry",
                          false);
    buffer_.set_transform(stamped(0, "base_link", "laser", pose(0.2, 0, 0.1, 0)), "urdf", true);
    buffer_.set_transform(stamped(0, "/base_link", "/camera", pose(0, 0.3, 0.5, kPi)), "urdf",
                          true);
  }

  TransformBuffer buffer_;
};

TEST_F(RobotTreeTest, ChainedLookupInterpolates) {
  const StampedTransform map_from_laser = buffer_.lookup("map", "laser", Time::from_seconds(1.5));
  EXPECT_EQ(map_from_laser.parent_frame, "map");
  EXPECT_EQ(map_from_laser.child_frame, "laser");
  EXPECT_EQ(map_from_laser.stamp, Time::from_seconds(1.5));
  // odom_from_base at 1.5 s: (1.5, 0, 0) turned 45 degrees; the laser sits 0.2 m ahead.
  const double c = 0.2 * std::cos(kPi / 4);
  const Eigen::Vector3d odom_laser(1.5 + c, c, 0.1);
  const Eigen::Vector3d expected(10 - odom_laser.y(), odom_laser.x(), 0.1);
  EXPECT_NEAR((map_from_laser.transform.translation() - expected).norm(), 0, 1e-9);
  EXPECT_NEAR(map_from_laser.transform.translation().x(), 9.858578643762691, 1e-9);
  EXPECT_NEAR(map_from_laser.transform.translation().y(), 1.641421356237310, 1e-9);
  EXPECT_NEAR(yaw_of(map_from_laser.transform), 3 * kPi / 4, 1e-9);
}

TEST_F(RobotTreeTest, LookupAtASampleTimeIsExact) {
  const StampedTransform odom_from_base =
      buffer_.lookup("odom", "base_link", Time::from_seconds(2));
  EXPECT_NEAR((odom_from_base.transform.translation() - Eigen::Vector3d(2, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR(yaw_of(odom_from_base.transform), kPi / 2, 1e-12);
}

TEST_F(RobotTreeTest, InverseLookupIsTheInverse) {
  const Time time = Time::from_seconds(1.25);
  const Eigen::Isometry3d forward = buffer_.lookup("map", "laser", time).transform;
  const Eigen::Isometry3d inverse = buffer_.lookup("laser", "map", time).transform;
  EXPECT_TRUE((forward * inverse).isApprox(Eigen::Isometry3d::Identity(), 1e-12));
  const Eigen::Vector3d point_in_laser(1, 2, 3);
  EXPECT_TRUE((inverse * (forward * point_in_laser)).isApprox(point_in_laser, 1e-12));
}

TEST_F(RobotTreeTest, LookupAcrossBranchesGoesThroughTheCommonAncestor) {
  // Both hang from base_link statically: valid at any time, even without dynamic data.
  const StampedTransform camera_from_laser =
      buffer_.lookup("camera", "laser", Time::from_seconds(100));
  // The camera is turned by pi and sits at (0, 0.3, 0.5): the laser is at (-0.2, 0.3, -0.4).
  EXPECT_NEAR((camera_from_laser.transform.translation() - Eigen::Vector3d(-0.2, 0.3, -0.4)).norm(),
              0, 1e-12);
  EXPECT_EQ(buffer_.lookup("camera", "laser", Time{}).stamp, Time{});
}

TEST_F(RobotTreeTest, StaticAndDynamicMix) {
  const Time time = Time::from_seconds(2);
  const Eigen::Isometry3d odom_from_laser = buffer_.lookup("odom", "laser", time).transform;
  EXPECT_NEAR((odom_from_laser.translation() - Eigen::Vector3d(2, 0.2, 0.1)).norm(), 0, 1e-12);
}

TEST_F(RobotTreeTest, TimeZeroMeansTheLatestCommonTime) {
  const StampedTransform latest = buffer_.lookup("map", "laser", Time{});
  EXPECT_EQ(latest.stamp, Time::from_seconds(2));  // odom -> base_link ends at 2 s.
  EXPECT_EQ(buffer_.lookup("map", "odom", Time{}).stamp, Time::from_seconds(3));
  EXPECT_TRUE(
      latest.transform.isApprox(buffer_.lookup("map", "laser", Time::from_seconds(2)).transform));
}

TEST_F(RobotTreeTest, SameFrameIsIdentity) {
  EXPECT_TRUE(buffer_.lookup("laser", "/laser", Time::from_seconds(9))
                  .transform.isApprox(Eigen::Isometry3d::Identity()));
}

TEST_F(RobotTreeTest, UnknownFrame) {
  expect_error([&] { buffer_.lookup("map", "lidar", Time{}); }, TransformError::Kind::UnknownFrame,
               "frame 'lidar' does not exist (known: base_link, camera, laser, map, odom)");
  EXPECT_FALSE(buffer_.can_transform("lidar", "map", Time{}));
}

TEST_F(RobotTreeTest, DisconnectedTrees) {
  buffer_.set_transform(stamped(1, "world", "a", pose(0, 0, 0, 0)), "x", true);
  expect_error([&] { buffer_.lookup("a", "laser", Time{}); }, TransformError::Kind::NotConnected,
               "'a' and 'laser' are not connected: they are in two trees (rooted at 'world' and "
               "'map')");
}

TEST_F(RobotTreeTest, ExtrapolationIntoThePast) {
  expect_error([&] { buffer_.lookup("map", "laser", Time::from_seconds(0.5)); },
               TransformError::Kind::Extrapolation,
               "extrapolation into the past: requested time 0.500000000 but 'odom' -> 'base_link' "
               "has data from 1.000000000 to 2.000000000 (looking up the transform from 'laser' "
               "to 'map')");
  expect_error([&] { buffer_.lookup("odom", "map", Time::from_seconds(3.5)); },
               TransformError::Kind::Extrapolation,
               "extrapolation into the future: requested time 3.500000000 but 'map' -> 'odom' "
               "has data from 1.000000000 to 3.000000000");
}

TEST_F(RobotTreeTest, AStaleFrameIsExtrapolationIntoTheFuture) {
  std::string why;
  EXPECT_FALSE(buffer_.can_transform("map", "laser", Time::from_seconds(2.5), &why));
  EXPECT_EQ(why,
            "extrapolation into the future: requested time 2.500000000 but 'odom' -> "
            "'base_link' has data from 1.000000000 to 2.000000000 (looking up the transform "
            "from 'laser' to 'map')");
}

TEST_F(RobotTreeTest, LatestCommonTimeCanStillExtrapolate) {
  buffer_.set_transform(stamped(5, "base_link", "wheel", pose(0, 0, 0, 0)), "joints", false);
  expect_error([&] { buffer_.lookup("map", "wheel", Time{}); }, TransformError::Kind::Extrapolation,
               "extrapolation into the past: latest common time 2.000000000 but 'base_link' -> "
               "'wheel' has data from 5.000000000 to 5.000000000");
}

TEST_F(RobotTreeTest, AReparentedFrameTakesItsNewParent) {
  buffer_.set_transform(stamped(0, "odom", "laser", pose(0, 5, 0, 0)), "urdf", true);
  const Eigen::Isometry3d map_from_laser =
      buffer_.lookup("map", "laser", Time::from_seconds(1)).transform;
  EXPECT_NEAR((map_from_laser.translation() - Eigen::Vector3d(5, 0, 0)).norm(), 0, 1e-12);
  EXPECT_TRUE(buffer_.can_transform("base_link", "laser", Time::from_seconds(1)));
}

TEST_F(RobotTreeTest, ALoopIsRejected) {
  expect_error(
      [&] { buffer_.set_transform(stamped(1, "laser", "map", pose(0, 0, 0, 0)), "x", false); },
      TransformError::Kind::InvalidArgument, "would close a loop");
}

TEST_F(RobotTreeTest, ClearKeepsStaticTransforms) {
  buffer_.clear();
  EXPECT_EQ(buffer_.frames(), (std::vector<std::string>{"base_link", "camera", "laser"}));
  EXPECT_TRUE(buffer_.can_transform("camera", "laser", Time{}));
  EXPECT_FALSE(buffer_.can_transform("map", "laser", Time{}));
}

TEST_F(RobotTreeTest, FramesAndTheirDescription) {
  EXPECT_EQ(buffer_.frames(),
            (std::vector<std::string>{"base_link", "camera", "laser", "map", "odom"}));
  EXPECT_EQ(buffer_.frames_as_string(),
            "base_link: parent 'odom', 2 samples from 1.000000000 to 2.000000000, from "
            "'odometry'\n"
            "camera: parent 'base_link', static, from 'urdf'\n"
            "laser: parent 'base_link', static, from 'urdf'\n"
            "odom: parent 'map', 2 samples from 1.000000000 to 3.000000000, from 'amcl'\n");
}

TEST(TransformBufferTest, InvalidTransformsAreRejected) {
  TransformBuffer buffer;
  const auto kind = TransformError::Kind::InvalidArgument;
  expect_error([&] { buffer.set_transform(stamped(1, "", "a", pose(0, 0, 0, 0)), "x", false); },
               kind, "empty parent frame id");
  expect_error([&] { buffer.set_transform(stamped(1, "a", "/", pose(0, 0, 0, 0)), "x", false); },
               kind, "empty child frame id");
  expect_error([&] { buffer.set_transform(stamped(1, "a", "/a", pose(0, 0, 0, 0)), "x", false); },
               kind, "frame 'a' cannot be its own parent (from 'x')");
  Eigen::Isometry3d nan = Eigen::Isometry3d::Identity();
  nan.translation().x() = std::numeric_limits<double>::quiet_NaN();
  expect_error([&] { buffer.set_transform(stamped(1, "a", "b", nan), "x", false); }, kind,
               "transform 'a' -> 'b' has a NaN or infinite value");
  Eigen::Isometry3d scaled = Eigen::Isometry3d::Identity();
  scaled.linear() *= 2;
  expect_error([&] { buffer.set_transform(stamped(1, "a", "b", scaled), "x", false); }, kind,
               "not a rotation");
  expect_error([&] { make_transform(Eigen::Vector3d::Zero(), Eigen::Quaterniond(0, 0, 0, 0)); },
               kind, "cannot be normalized");
  expect_error(
      [&] {
        make_transform(Eigen::Vector3d::Zero(),
                       Eigen::Quaterniond(std::numeric_limits<double>::quiet_NaN(), 0, 0, 1));
      },
      kind, "NaN");
  expect_error([&] { buffer.lookup("", "a", Time{}); }, kind, "empty frame id");
  EXPECT_TRUE(buffer.frames().empty());
}

TEST(TransformBufferTest, MakeTransformNormalizesTheQuaternion) {
  const Eigen::Isometry3d t =
      make_transform(Eigen::Vector3d(1, 2, 3), Eigen::Quaterniond(0, 0, 0, 2));
  EXPECT_NEAR(yaw_of(t), kPi, 1e-12);
  EXPECT_NEAR((t.linear().transpose() * t.linear() - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
}

TEST(TransformBufferTest, OldDynamicDataIsPruned) {
  TransformBuffer buffer(Duration::from_seconds(1));
  for (int second = 0; second <= 5; ++second) {
    EXPECT_TRUE(buffer.set_transform(stamped(second, "odom", "base_link", pose(second, 0, 0, 0)),
                                     "odometry", false));
  }
  EXPECT_TRUE(buffer.can_transform("odom", "base_link", Time::from_seconds(4)));
  expect_error([&] { buffer.lookup("odom", "base_link", Time::from_seconds(3.5)); },
               TransformError::Kind::Extrapolation, "has data from 4.000000000 to 5.000000000");
  // Older than the cache keeps behind the newest sample: not stored.
  EXPECT_FALSE(buffer.set_transform(stamped(3, "odom", "base_link", pose(0, 0, 0, 0)), "o", false));
  // Out of order but within the cache: stored and used.
  EXPECT_TRUE(
      buffer.set_transform(stamped(4.5, "odom", "base_link", pose(9, 0, 0, 0)), "o", false));
  EXPECT_NEAR(
      buffer.lookup("odom", "base_link", Time::from_seconds(4.5)).transform.translation().x(), 9,
      1e-12);
}

TEST(TransformBufferTest, RotationInterpolatesBySlerp) {
  TransformBuffer buffer;
  buffer.set_transform(stamped(0, "a", "b", pose(0, 0, 0, 0)), "x", false);
  buffer.set_transform(stamped(1, "a", "b", pose(0, 0, 0, 0.9 * kPi)), "x", false);
  for (double f : {0.1, 0.25, 0.5, 0.75}) {
    EXPECT_NEAR(yaw_of(buffer.lookup("a", "b", Time::from_seconds(f)).transform), f * 0.9 * kPi,
                1e-9);
  }
}

TEST(TransformBufferTest, ConcurrentWritersAndReaders) {
  TransformBuffer buffer;
  buffer.set_transform(stamped(0, "base_link", "laser", pose(0.2, 0, 0, 0)), "urdf", true);
  buffer.set_transform(stamped(0, "odom", "base_link", pose(0, 0, 0, 0)), "odometry", false);
  std::thread writer([&] {
    for (int i = 1; i <= 2000; ++i) {
      buffer.set_transform(stamped(i * 0.001, "odom", "base_link", pose(i * 0.001, 0, 0, 0)),
                           "odometry", false);
    }
  });
  for (int i = 0; i < 2000; ++i) {
    const StampedTransform latest = buffer.lookup("odom", "laser", Time{});
    EXPECT_NEAR(latest.transform.translation().x(), latest.stamp.seconds() + 0.2, 1e-9);
  }
  writer.join();
  EXPECT_EQ(buffer.lookup("odom", "laser", Time{}).stamp, Time::from_seconds(2));
}

}  // namespace
}  // namespace veer
