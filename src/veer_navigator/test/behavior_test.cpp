// The behaviour motions of veer_navigator/behavior.hpp against a robot that follows its
// commands exactly: a spin turns by its target at Nav2's velocity profile and stops, a
// back-up drives its distance backwards at its (clipped) speed, a wait ends after its time,
// an obstacle ahead ends a motion before it moves, time allowance and lost poses end it, bad
// input throws naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "veer_navigator/behavior.hpp"

namespace {

using veer::nav::Behavior;
using veer::nav::BehaviorLimits;
using veer::nav::Pose2D;

constexpr double kDt = 0.1;

// Runs `b` until it ends (at most `steps` steps); the robot follows each command for kDt.
Behavior::Step run(Behavior& b, Pose2D& pose, double& now, const veer::nav::CollisionCheck& c,
                   int steps = 1000, double* max_w = nullptr, double* max_v = nullptr) {
  for (int i = 0; i < steps; ++i) {
    const Behavior::Step s = b.step(now, pose, c);
    if (s.end != Behavior::End::kRunning) return s;
    if (max_w) *max_w = std::max(*max_w, std::abs(s.cmd.w));
    if (max_v) *max_v = std::max(*max_v, std::abs(s.cmd.v));
    pose.yaw = std::remainder(pose.yaw + s.cmd.w * kDt, 2.0 * M_PI);  // as tf gives it
    pose.x += s.cmd.v * kDt * std::cos(pose.yaw);
    pose.y += s.cmd.v * kDt * std::sin(pose.yaw);
    now += kDt;
  }
  return {};
}

TEST(Behavior, SpinTurnsByItsTargetWithinTheLimits) {
  BehaviorLimits l;
  Pose2D pose{0.0, 0.0, 3.0};  // across the +-pi seam
  double now = 5.0, max_w = 0.0;
  Behavior b = Behavior::spin(1.57, 10.0, now, l);
  const auto s = run(b, pose, now, nullptr, 1000, &max_w);
  EXPECT_EQ(s.end, Behavior::End::kSucceeded) << s.why;
  EXPECT_NEAR(b.progress(now), 1.57, 0.05);  // one step's turn at the slowest at most past it
  EXPECT_GE(b.progress(now), 1.57 - 1e-3);
  EXPECT_NEAR(pose.yaw, std::remainder(3.0 + b.progress(now), 2.0 * M_PI), 1e-9);
  EXPECT_LE(max_w, l.max_rotational_vel + 1e-12);
  EXPECT_GT(max_w, l.min_rotational_vel);
  EXPECT_EQ(s.cmd.w, 0.0);
}

TEST(Behavior, BackUpDrivesItsDistanceBackwardsAtAClippedSpeed) {
  BehaviorLimits l;
  l.max_back_up_speed = 0.2;
  Pose2D pose{1.0, 1.0, M_PI / 2};
  double now = 0.0, max_v = 0.0;
  Behavior b = Behavior::back_up(0.5, 1.0, 10.0, now, l);  // signs do not matter, as Nav2
  EXPECT_DOUBLE_EQ(b.speed(), 0.2);
  const auto s = run(b, pose, now, nullptr, 1000, nullptr, &max_v);
  EXPECT_EQ(s.end, Behavior::End::kSucceeded) << s.why;
  EXPECT_NEAR(pose.x, 1.0, 1e-9);
  EXPECT_NEAR(pose.y, 0.5, 0.021) << "backwards, against its heading";
  EXPECT_DOUBLE_EQ(max_v, 0.2);
  EXPECT_GE(b.progress(now), 0.5);
}

TEST(Behavior, WaitEndsAfterItsTimeAndCountsDown) {
  double now = 2.0;
  Behavior b = Behavior::wait(1.0, now);
  EXPECT_NEAR(b.progress(2.4), 0.6, 1e-9);
  EXPECT_EQ(b.step(2.9, std::nullopt, nullptr).end, Behavior::End::kRunning) << "needs no pose";
  const auto s = b.step(3.0, std::nullopt, nullptr);
  EXPECT_EQ(s.end, Behavior::End::kSucceeded);
  EXPECT_EQ(s.cmd.v, 0.0);
}

TEST(Behavior, AnObstacleAheadEndsTheMotionBeforeItMoves) {
  BehaviorLimits l;
  // A wall behind the robot at x < -0.3: a back-up of 1 m is refused at once.
  auto wall = [](const Pose2D& p) { return p.x < -0.3; };
  Pose2D pose{0.0, 0.0, 0.0};
  double now = 0.0;
  Behavior b = Behavior::back_up(1.0, 0.1, 30.0, now, l);
  const auto s = run(b, pose, now, wall);
  EXPECT_EQ(s.end, Behavior::End::kCollisionAhead);
  EXPECT_GT(pose.x, -0.3) << "it stopped short of the wall";
  // A short back-up that stays clear of it goes on.
  pose = {0.0, 0.0, 0.0};
  Behavior shorter = Behavior::back_up(0.2, 0.1, 30.0, now, l);
  EXPECT_EQ(run(shorter, pose, now, wall).end, Behavior::End::kSucceeded);
  // A spin whose footprint would touch something at some heading.
  auto at_heading = [](const Pose2D& p) { return p.yaw > 1.0; };
  pose = {0.0, 0.0, 0.0};
  Behavior spin = Behavior::spin(3.0, 30.0, now, l);
  const auto t = run(spin, pose, now, at_heading);
  EXPECT_EQ(t.end, Behavior::End::kCollisionAhead);
  EXPECT_LT(pose.yaw, 1.0);
}

TEST(Behavior, TimeAllowanceAndALostPoseEndIt) {
  BehaviorLimits l;
  Behavior b = Behavior::spin(1.0, 2.0, 0.0, l);
  const Pose2D still{0.0, 0.0, 0.0};  // a robot that does not turn
  EXPECT_EQ(b.step(1.9, still, nullptr).end, Behavior::End::kRunning);
  EXPECT_EQ(b.step(2.0, still, nullptr).end, Behavior::End::kTimeout);
  Behavior c = Behavior::back_up(0.3, 0.1, 10.0, 0.0, l);
  EXPECT_EQ(c.step(0.0, std::nullopt, nullptr).end, Behavior::End::kRunning);
  EXPECT_EQ(c.step(0.9, std::nullopt, nullptr).end, Behavior::End::kRunning);
  EXPECT_EQ(c.step(1.0, std::nullopt, nullptr).end, Behavior::End::kNoPose);
}

TEST(Behavior, BadInputThrowsNamingTheField) {
  BehaviorLimits l;
  auto message = [](auto f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message([&] { Behavior::spin(NAN, 1.0, 0.0, l); }).find("target_yaw"), std::string::npos);
  EXPECT_NE(message([&] { Behavior::spin(1.0, -1.0, 0.0, l); }).find("time_allowance"), std::string::npos);
  EXPECT_NE(message([&] { Behavior::back_up(0.0, 0.1, 1.0, 0.0, l); }).find("target.x"), std::string::npos);
  EXPECT_NE(message([&] { Behavior::back_up(0.3, 0.0, 1.0, 0.0, l); }).find("speed"), std::string::npos);
  EXPECT_NE(message([&] { Behavior::wait(INFINITY, 0.0); }).find("time"), std::string::npos);
  l.min_rotational_vel = 2.0;
  EXPECT_NE(message([&] { Behavior::spin(1.0, 1.0, 0.0, l); }).find("min_rotational_vel"), std::string::npos);
}

}  // namespace
