// The navigator's state machine on its own: transitions, preemption, the progress checker,
// the recoveries in order and then the abort, the controller's patience, planner failures.
#include <gtest/gtest.h>

#include <cmath>

#include "veer_navigator/navigator.hpp"

namespace {

using veer::nav::Command;
using veer::nav::ControllerReport;
using veer::nav::ControllerStop;
using veer::nav::Goal;
using veer::nav::Navigator;
using veer::nav::NavigatorConfig;
using veer::nav::Pose2D;
using veer::nav::Recovery;
using veer::nav::State;
using veer::nav::StepOutput;

const veer::nav::ClearanceCheck kFree = [](const Pose2D&) { return 10.0; };

// A robot that does what it is told, integrated at the navigator's step.
struct Robot {
  Pose2D pose;
  void apply(const StepOutput& out, double dt) {
    if (!out.cmd) return;
    pose.yaw += out.cmd->w * dt;
    pose.x += out.cmd->v * dt * std::cos(pose.yaw);
    pose.y += out.cmd->v * dt * std::sin(pose.yaw);
  }
};

// Follows a plan to `goal` from the origin and stands still there until, at 1.5 s, the first
// recovery starts (with progress_time 1 s).
void stall_into_recovery(Navigator& nav, const Goal& goal) {
  nav.start(goal, 0.0);
  nav.on_plan(0.0);
  nav.step(0.0, Pose2D{}, kFree);
  nav.step(1.5, Pose2D{}, kFree);
}

TEST(Navigator, PlansThenFollowsThenSucceeds) {
  Navigator nav(NavigatorConfig{});
  EXPECT_EQ(nav.state(), State::kIdle);
  nav.start(Goal{5.0, 0.0, std::nullopt}, 0.0);
  auto out = nav.step(0.0, Pose2D{0, 0, 0}, kFree);
  EXPECT_EQ(nav.state(), State::kPlanning);
  EXPECT_TRUE(out.request_plan);
  EXPECT_TRUE(out.changed);
  out = nav.step(0.05, Pose2D{0, 0, 0}, kFree);
  EXPECT_FALSE(out.request_plan) << "the planner is asked once";
  EXPECT_FALSE(out.changed);
  nav.on_plan(0.1);
  out = nav.step(0.1, Pose2D{0, 0, 0}, kFree);
  EXPECT_EQ(nav.state(), State::kControlling);
  EXPECT_TRUE(out.changed);
  EXPECT_FALSE(out.cmd) << "the controller drives, not the navigator";
  // Steady progress, then the goal.
  for (int i = 1; i <= 38; ++i) {
    nav.step(0.1 + 0.25 * i, Pose2D{0.12 * i, 0, 0}, kFree);
    ASSERT_EQ(nav.state(), State::kControlling) << i;
  }
  nav.step(11.0, Pose2D{4.8, 0.05, 2.0}, kFree);
  EXPECT_EQ(nav.state(), State::kSucceeded) << nav.reason();
  EXPECT_NEAR(nav.elapsed(11.0), 11.0, 1e-9);
  EXPECT_EQ(nav.recoveries(), 0);
}

TEST(Navigator, AGoalWithAYawNeedsTheHeadingToo) {
  Navigator nav(NavigatorConfig{});
  nav.start(Goal{1.0, 0.0, M_PI / 2}, 0.0);
  nav.on_plan(0.0);
  nav.step(0.0, Pose2D{0, 0, 0}, kFree);
  nav.step(1.0, Pose2D{1.0, 0.0, 0.0}, kFree);
  EXPECT_EQ(nav.state(), State::kControlling) << "right place, wrong heading";
  nav.step(2.0, Pose2D{1.0, 0.0, M_PI / 2 - 0.2}, kFree);
  EXPECT_EQ(nav.state(), State::kSucceeded);
  // Headings wrap: -pi and pi are the same.
  Navigator wrap(NavigatorConfig{});
  wrap.start(Goal{0.0, 0.0, M_PI - 0.05}, 0.0);
  wrap.on_plan(0.0);
  wrap.step(0.1, Pose2D{0, 0, -M_PI + 0.05}, kFree);
  EXPECT_EQ(wrap.state(), State::kSucceeded);
}

TEST(Navigator, ANewGoalPreemptsTheOldOne) {
  Navigator nav(NavigatorConfig{});
  nav.start(Goal{5.0, 0.0, std::nullopt}, 0.0);
  nav.on_plan(0.0);
  nav.step(0.0, Pose2D{}, kFree);
  ASSERT_EQ(nav.state(), State::kControlling);
  nav.step(12.0, Pose2D{}, kFree);  // stuck: a recovery starts
  ASSERT_EQ(nav.state(), State::kRecovering);
  ASSERT_EQ(nav.recoveries(), 1);
  nav.start(Goal{-3.0, 1.0, std::nullopt}, 13.0);
  const auto out = nav.step(13.0, Pose2D{}, kFree);
  EXPECT_EQ(nav.state(), State::kPlanning);
  EXPECT_TRUE(out.request_plan);
  EXPECT_EQ(nav.recoveries(), 0) << "the count is per goal";
  EXPECT_DOUBLE_EQ(nav.goal()->x, -3.0);
  EXPECT_NEAR(nav.elapsed(14.0), 1.0, 1e-9);
}

TEST(Navigator, NoProgressRunsTheRecoveriesInOrderThenAborts) {
  NavigatorConfig c;
  c.progress_time = 5.0;
  Navigator nav(c);
  nav.start(Goal{5.0, 0.0, std::nullopt}, 0.0);
  double t = 0.0;
  Robot robot;
  std::vector<Recovery> seen;
  bool cleared = false;
  int plans_asked = 0;
  // The robot never gets anywhere on its own: only the recoveries move it.
  for (int i = 0; i < 4000 && nav.state() != State::kAborted; ++i, t += 0.05) {
    const auto out = nav.step(t, robot.pose, kFree);
    robot.apply(out, 0.05);
    cleared = cleared || out.clear_local_costmap;
    if (out.request_plan) {
      ++plans_asked;
      nav.on_plan(t);
    }
    if (nav.recovery() && (seen.empty() || seen.back() != *nav.recovery())) {
      seen.push_back(*nav.recovery());
    }
  }
  ASSERT_EQ(nav.state(), State::kAborted);
  EXPECT_EQ(seen, (std::vector<Recovery>{Recovery::kClearLocalCostmap, Recovery::kRotate,
                                         Recovery::kBackUp, Recovery::kReplan}));
  EXPECT_TRUE(cleared);
  EXPECT_EQ(plans_asked, 5) << "the goal's plan and one after each recovery";
  EXPECT_EQ(nav.recoveries(), 4);
  EXPECT_NE(nav.reason().find("no progress"), std::string::npos) << nav.reason();
  EXPECT_NE(nav.reason().find("gave up after 4 recoveries"), std::string::npos) << nav.reason();
  // The rotate recovery turned about rotate_angle, the back-up drove about its distance.
  EXPECT_NEAR(robot.pose.yaw, c.rotate_angle, 0.1);
  EXPECT_NEAR(std::hypot(robot.pose.x, robot.pose.y), c.back_up_distance, 0.05);
  // Five stalls of progress_time each, plus the motions: well under a minute.
  EXPECT_LT(t, 40.0);
}

TEST(Navigator, ProgressResetsTheStallClock) {
  NavigatorConfig c;
  c.progress_time = 5.0;
  c.progress_radius = 0.5;
  Navigator nav(c);
  nav.start(Goal{50.0, 0.0, std::nullopt}, 0.0);
  nav.on_plan(0.0);
  // 0.6 m every 4 s: slow, but progress.
  for (int i = 0; i <= 40; ++i) {
    nav.step(i * 1.0, Pose2D{0.15 * i, 0.0, 0.0}, kFree);
    ASSERT_EQ(nav.state(), State::kControlling) << "at " << i << " s: " << nav.reason();
  }
}

TEST(Navigator, AControllerWithNoAdmissibleVelocityTriggersARecovery) {
  NavigatorConfig c;
  c.controller_patience = 2.0;
  Navigator nav(c);
  nav.start(Goal{5.0, 0.0, std::nullopt}, 0.0);
  nav.on_plan(0.0);
  double t = 0.0;
  // Blocked for 1.5 s, then free again: patience holds.
  for (; t < 1.5; t += 0.05) {
    nav.on_controller_cycle(true, t);
    nav.step(t, Pose2D{t * 0.1, 0, 0}, kFree);
  }
  nav.on_controller_cycle(false, t);
  for (; t < 3.0; t += 0.05) {
    nav.on_controller_cycle(true, t);
    nav.step(t, Pose2D{t * 0.1, 0, 0}, kFree);
  }
  EXPECT_EQ(nav.state(), State::kControlling);
  for (; t < 3.7 && nav.state() == State::kControlling; t += 0.05) {
    nav.on_controller_cycle(true, t);
    nav.step(t, Pose2D{t * 0.1, 0, 0}, kFree);
  }
  EXPECT_NEAR(t, 3.55, 0.06) << "2 s after the block began at 1.5 s";
  EXPECT_EQ(nav.state(), State::kRecovering);
  EXPECT_NE(nav.reason().find("no admissible velocity"), std::string::npos) << nav.reason();
}

// What the local controller says on dwa/diagnostics, classified as the component does it.
using veer::nav::ControllerState;
ControllerReport report(ControllerState state, const std::string& why) {
  return veer::nav::classify_controller_cycle(static_cast<uint8_t>(state), why);
}
ControllerReport input_stop(const std::string& why) { return report(ControllerState::kInputStop, why); }
const ControllerReport kDriving = report(ControllerState::kDriving, "");
const ControllerReport kNoAdmissible = report(
    ControllerState::kBlocked, "no admissible velocity: every arc of the window meets an obstacle too near to stop before it");

TEST(ControllerReport, TheStateSaysWhatTheControllerDid) {
  for (const char* why : {"no odometry for 0.500000 s", "no scan for 0.500000 s", "the robot's pose is stale"}) {
    const auto r = input_stop(why);
    EXPECT_EQ(r.stop, ControllerStop::kInput) << why;
    EXPECT_EQ(r.reason, why);
  }
  EXPECT_EQ(kNoAdmissible.stop, ControllerStop::kBlocked);
  EXPECT_EQ(kNoAdmissible.reason, "no admissible velocity: every arc of the window meets an obstacle too near to stop before it");
  EXPECT_EQ(report(ControllerState::kBlocked, "").reason, "no admissible velocity");
  EXPECT_EQ(report(ControllerState::kEvading, "any words").stop, ControllerStop::kEvading)
      << "the state, not the reason's text, says the controller evades";
  EXPECT_EQ(report(ControllerState::kDriving, "evading a moving obstacle").stop, ControllerStop::kNone)
      << "text that reads like an evasion does not make one";
  EXPECT_EQ(report(ControllerState::kBlocked, "turning to the goal's heading would touch an obstacle").stop,
            ControllerStop::kBlocked);
  EXPECT_EQ(kDriving.stop, ControllerStop::kNone);
  EXPECT_EQ(report(ControllerState::kTurningAtGoal, "").stop, ControllerStop::kNone);
  EXPECT_EQ(report(ControllerState::kAtGoal, "").stop, ControllerStop::kNone);
  const ControllerReport unknown = veer::nav::classify_controller_cycle(42, "");
  EXPECT_EQ(unknown.stop, ControllerStop::kOther);
  EXPECT_NE(unknown.reason.find("state 42"), std::string::npos) << unknown.reason;
}

TEST(Navigator, AControllerEvadingAMoverRunsNoRecoveryButTheProgressCheckHolds) {
  NavigatorConfig c;
  c.controller_patience = 1.0;
  c.progress_time = 6.0;
  Navigator nav(c);
  nav.start(Goal{5.0, 0.0, std::nullopt}, 0.0);
  nav.on_plan(0.0);
  const ControllerReport evading = report(
      ControllerState::kEvading, "evading a moving obstacle: every arc of the window, held, braked or sped up, "
              "meets it or an obstacle within 4.000000 s");
  // Four times the patience, waiting for a mover to pass: no recovery (a turn on the spot or
  // backing up, blind to the movers, would undo the evasion), and the reason says why.
  double t = 0.0;
  for (; t < 4.0; t += 0.05) {
    nav.on_controller_cycle(evading, t);
    nav.step(t, Pose2D{0.02 * t, 0, 0}, kFree);
    ASSERT_EQ(nav.state(), State::kControlling) << "at " << t << " s: " << nav.reason();
  }
  EXPECT_EQ(nav.reason(), "controller: " + evading.reason);
  EXPECT_EQ(nav.recoveries(), 0);
  // An evasion that never ends is still no progress.
  for (; t < 8.0 && nav.state() == State::kControlling; t += 0.05) {
    nav.on_controller_cycle(evading, t);
    nav.step(t, Pose2D{0.02 * t, 0, 0}, kFree);
  }
  EXPECT_EQ(nav.state(), State::kRecovering);
  EXPECT_NE(nav.reason().find("no progress"), std::string::npos) << nav.reason();
  EXPECT_GT(t, c.progress_time - 0.1);
}

TEST(Navigator, AControllerStoppedOnASensorFaultSaysWhyAndRunsNoRecovery) {
  NavigatorConfig c;
  c.progress_time = 1.0;
  Navigator nav(c);
  nav.start(Goal{5.0, 0.0, std::nullopt}, 0.0);
  nav.on_plan(0.0);
  double t = 0.0;
  for (; t < 1.0; t += 0.05) {
    nav.on_controller_cycle(kDriving, t);
    nav.step(t, Pose2D{t * 0.5, 0, 0}, kFree);
  }
  EXPECT_EQ(nav.reason(), "following the plan");
  // The odometry freezes: the robot stands for 5 s, five times progress_time.
  const Pose2D stand{0.5, 0, 0};
  bool told = false;
  for (const double end = t + 5.0; t < end; t += 0.05) {
    nav.on_controller_cycle(input_stop("no odometry for 0.500000 s"), t);
    const auto out = nav.step(t, stand, kFree);
    if (!told) {
      EXPECT_TRUE(out.changed) << "the status goes out at once";
      told = true;
    }
    ASSERT_EQ(nav.state(), State::kControlling) << "at " << t << " s: " << nav.reason();
  }
  EXPECT_EQ(nav.reason(), "controller stopped: no odometry for 0.500000 s");
  EXPECT_EQ(nav.recoveries(), 0);
  // The data returns and the reason goes; the progress check starts afresh from here: the
  // robot has progress_time to move again.
  const double back = t;
  nav.on_controller_cycle(kDriving, t);
  EXPECT_TRUE(nav.step(t, stand, kFree).changed);
  EXPECT_EQ(nav.reason(), "following the plan");
  for (t += 0.05; nav.state() == State::kControlling && t < back + 3.0; t += 0.05) {
    nav.on_controller_cycle(kDriving, t);
    nav.step(t, stand, kFree);
  }
  EXPECT_EQ(nav.state(), State::kRecovering) << "standing with good data is no progress";
  EXPECT_GT(t - back, c.progress_time) << nav.reason();
}

TEST(Navigator, ASensorFaultThatLastsAbortsTheGoal) {
  NavigatorConfig c;
  c.input_fault_timeout = 3.0;
  Navigator nav(c);
  nav.start(Goal{5.0, 0.0, std::nullopt}, 0.0);
  nav.on_plan(0.0);
  double t = 0.0;
  for (; nav.state() == State::kControlling && t < 5.0; t += 0.05) {
    nav.on_controller_cycle(input_stop("no scan for 0.500000 s"), t);
    nav.step(t, Pose2D{}, kFree);
  }
  EXPECT_EQ(nav.state(), State::kAborted);
  EXPECT_NEAR(t, 3.05, 0.06);
  EXPECT_EQ(nav.reason(), "a sensor fault stopped the controller for 3 s: no scan for 0.500000 s");
  EXPECT_EQ(nav.recoveries(), 0);
  // A fault that changes its kind is one fault: the time counts from its start.
  Navigator again(c);
  again.start(Goal{5.0, 0.0, std::nullopt}, 0.0);
  again.on_plan(0.0);
  for (t = 0.0; again.state() == State::kControlling && t < 5.0; t += 0.05) {
    again.on_controller_cycle(input_stop(t < 1.0 ? "no scan for 0.500000 s" : "the robot's pose is stale"), t);
    again.step(t, Pose2D{}, kFree);
  }
  EXPECT_EQ(again.state(), State::kAborted);
  EXPECT_NE(again.reason().find("the robot's pose is stale"), std::string::npos) << again.reason();
}

TEST(Navigator, ABlockedControllerSaysWhyAndStillGetsRecoveries) {
  NavigatorConfig c;
  c.controller_patience = 2.0;
  Navigator nav(c);
  nav.start(Goal{5.0, 0.0, std::nullopt}, 0.0);
  nav.on_plan(0.0);
  double t = 0.0;
  for (; nav.state() == State::kControlling && t < 3.0; t += 0.05) {
    nav.on_controller_cycle(kNoAdmissible, t);
    nav.step(t, Pose2D{t * 0.1, 0, 0}, kFree);
    if (t < 1.9) {
      ASSERT_EQ(nav.reason(), "controller: " + kNoAdmissible.reason);
    }
  }
  EXPECT_EQ(nav.state(), State::kRecovering);
  EXPECT_NEAR(t, 2.05, 0.06);
  EXPECT_NE(nav.reason().find("no admissible velocity"), std::string::npos) << nav.reason();
}

TEST(Navigator, ASilentControllerNoLongerExplainsAStandingRobot) {
  // The controller reported a sensor fault and then went quiet (its process died): after
  // controller_report_timeout its last word no longer holds back the progress check.
  NavigatorConfig c;
  c.progress_time = 1.0;
  Navigator nav(c);
  nav.start(Goal{5.0, 0.0, std::nullopt}, 0.0);
  nav.on_plan(0.0);
  nav.on_controller_cycle(input_stop("no odometry for 0.500000 s"), 0.0);
  double t = 0.0;
  for (; nav.state() == State::kControlling && t < 10.0; t += 0.05) nav.step(t, Pose2D{}, kFree);
  EXPECT_EQ(nav.state(), State::kRecovering);
  EXPECT_NEAR(t, c.controller_report_timeout + c.progress_time + 0.1, 0.11);
}

TEST(Navigator, RecoveryMotionsStopBeforeAnObstacle) {
  NavigatorConfig c;
  c.recoveries = {Recovery::kBackUp};
  c.progress_time = 1.0;
  Navigator nav(c);
  stall_into_recovery(nav, Goal{5.0, 0.0, std::nullopt});
  ASSERT_EQ(nav.state(), State::kRecovering);
  // A wall 0.15 m behind the robot's centre (clearance from its centre).
  const veer::nav::ClearanceCheck wall_behind = [](const Pose2D& p) { return p.x + 0.15; };
  Robot robot;
  double t = 1.5;
  StepOutput out;
  for (int i = 0; i < 200 && nav.state() == State::kRecovering; ++i, t += 0.05) {
    out = nav.step(t, robot.pose, wall_behind);
    if (out.cmd) {
      EXPECT_LE(out.cmd->v, 0.0);
    }
    robot.apply(out, 0.05);
  }
  EXPECT_EQ(nav.state(), State::kPlanning);
  ASSERT_TRUE(out.cmd);
  EXPECT_EQ(out.cmd->v, 0.0) << "the motion ends with a zero command";
  EXPECT_GT(robot.pose.x + 0.15, c.recovery_clearance - 1e-9) << "it kept its clearance";
  EXPECT_NE(nav.reason().find("obstacle behind"), std::string::npos) << nav.reason();
}

TEST(Navigator, ASqueezedRobotMayBackAwayFromAnObstacleButNotIntoOne) {
  NavigatorConfig c;
  c.recoveries = {Recovery::kBackUp};
  c.progress_time = 1.0;
  for (const double side : {+1.0, -1.0}) {
    Navigator nav(c);
    stall_into_recovery(nav, Goal{5.0, 0.0, std::nullopt});
    // 2 cm from an obstacle: in front (side +1, backing up gains clearance) or behind.
    const veer::nav::ClearanceCheck tight = [side](const Pose2D& p) { return 0.02 - side * p.x; };
    const auto out = nav.step(1.55, Pose2D{}, tight);
    if (side > 0) {
      ASSERT_TRUE(out.cmd);
      EXPECT_LT(out.cmd->v, 0.0) << "backing away from the obstacle in front";
      EXPECT_EQ(nav.state(), State::kRecovering);
    } else {
      EXPECT_EQ(nav.state(), State::kPlanning) << "not into the obstacle behind";
      EXPECT_NE(nav.reason().find("obstacle behind"), std::string::npos) << nav.reason();
    }
  }
}

TEST(Navigator, RotateTurnsTheOtherWayWhenOnlyThatIsFree) {
  NavigatorConfig c;
  c.recoveries = {Recovery::kRotate};
  c.progress_time = 1.0;
  Navigator nav(c);
  stall_into_recovery(nav, Goal{0.0, 5.0, std::nullopt});  // to the left
  // Turning left loses clearance below the threshold; turning right gains it.
  const veer::nav::ClearanceCheck left_blocked = [](const Pose2D& p) { return 0.03 - p.yaw; };
  const auto out = nav.step(1.55, Pose2D{}, left_blocked);
  ASSERT_TRUE(out.cmd);
  EXPECT_LT(out.cmd->w, 0.0);
}

TEST(Navigator, RotateTurnsTowardsTheGoalWithinItsSpeed) {
  NavigatorConfig c;
  c.recoveries = {Recovery::kRotate};
  c.progress_time = 1.0;
  Navigator nav(c);
  stall_into_recovery(nav, Goal{0.0, -5.0, std::nullopt});  // to the robot's right
  const auto out = nav.step(1.55, Pose2D{}, kFree);
  ASSERT_TRUE(out.cmd);
  EXPECT_DOUBLE_EQ(out.cmd->w, -c.rotate_speed);
  EXPECT_EQ(out.cmd->v, 0.0);
}

TEST(Navigator, AMotionRecoveryWithoutAPoseWaitsThenTimesOut) {
  NavigatorConfig c;
  c.recoveries = {Recovery::kRotate};
  c.progress_time = 1.0;
  c.recovery_timeout = 3.0;
  Navigator nav(c);
  stall_into_recovery(nav, Goal{5.0, 0.0, std::nullopt});
  ASSERT_EQ(nav.state(), State::kRecovering);
  auto out = nav.step(2.0, std::nullopt, kFree);
  ASSERT_TRUE(out.cmd);
  EXPECT_EQ(out.cmd->w, 0.0) << "no pose: no motion";
  out = nav.step(4.6, std::nullopt, kFree);
  EXPECT_EQ(nav.state(), State::kPlanning);
  EXPECT_NE(nav.reason().find("timed out"), std::string::npos) << nav.reason();
}

TEST(Navigator, APlannerFailureAborts) {
  Navigator nav(NavigatorConfig{});
  nav.start(Goal{5.0, 0.0, std::nullopt}, 0.0);
  nav.on_plan_failed("no path between start and goal", 1.0);
  EXPECT_EQ(nav.state(), State::kAborted);
  EXPECT_EQ(nav.reason(), "the planner gave up: no path between start and goal");
}

TEST(Navigator, NoPlanAtAllAbortsAfterPlanTimeout) {
  NavigatorConfig c;
  c.plan_timeout = 4.0;
  Navigator nav(c);
  nav.start(Goal{5.0, 0.0, std::nullopt}, 0.0);
  nav.step(3.9, Pose2D{}, kFree);
  EXPECT_EQ(nav.state(), State::kPlanning);
  nav.step(4.0, Pose2D{}, kFree);
  EXPECT_EQ(nav.state(), State::kAborted);
  EXPECT_NE(nav.reason().find("no plan from the planner within 4 s"), std::string::npos)
      << nav.reason();
}

TEST(Navigator, CancelStopsAndARunningMotionGetsAZeroCommand) {
  NavigatorConfig c;
  c.recoveries = {Recovery::kRotate};
  c.progress_time = 1.0;
  Navigator nav(c);
  stall_into_recovery(nav, Goal{5.0, 0.0, std::nullopt});
  ASSERT_TRUE(nav.step(1.55, Pose2D{}, kFree).cmd);
  nav.cancel("cancelled", 1.6);
  EXPECT_EQ(nav.state(), State::kStopped);
  const auto out = nav.step(1.65, Pose2D{}, kFree);
  ASSERT_TRUE(out.cmd);
  EXPECT_EQ(out.cmd->w, 0.0);
  EXPECT_TRUE(out.changed);
  EXPECT_FALSE(nav.step(1.7, Pose2D{}, kFree).cmd) << "one zero, then silence";
  // Events for a goal that is over change nothing.
  nav.on_plan(2.0);
  nav.on_plan_failed("late", 2.0);
  EXPECT_EQ(nav.state(), State::kStopped);
}

TEST(NavigatorConfig, BadValuesAreNamed) {
  NavigatorConfig c;
  c.progress_time = 0.0;
  EXPECT_NE(c.validate().find("'progress_time'"), std::string::npos);
  c = NavigatorConfig{};
  c.back_up_speed = std::nan("");
  EXPECT_NE(c.validate().find("'back_up_speed'"), std::string::npos);
  c = NavigatorConfig{};
  c.collision_lookahead = -1.0;
  EXPECT_NE(c.validate().find("'collision_lookahead'"), std::string::npos);
  c = NavigatorConfig{};
  c.input_fault_timeout = -1.0;
  EXPECT_NE(c.validate().find("'input_fault_timeout' must be a positive number, not -1"), std::string::npos)
      << c.validate();
  EXPECT_THROW(Navigator{c}, std::invalid_argument);
  EXPECT_EQ(NavigatorConfig{}.validate(), "");
  EXPECT_EQ(veer::nav::parse_recovery("back_up"), Recovery::kBackUp);
  try {
    veer::nav::parse_recovery("dance");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'dance'"), std::string::npos);
  }
}

}  // namespace
