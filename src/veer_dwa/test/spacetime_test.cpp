#include "veer_dwa/spacetime.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_maps.hpp"
#include "veer_dwa/safety.hpp"

namespace veer::dwa {
namespace {

using testing::TestMap;

const core::Footprint kPaperFootprint =
    core::Footprint::polygon({{0.25, 0.2}, {-0.25, 0.2}, {-0.25, -0.2}, {0.25, -0.2}});

// The paper's robot with the planner's defaults.
DwaConfig config() { return DwaConfig{}; }

// An empty 20 m x 12 m local costmap round the origin.
struct FreeField {
  TestMap map{400, 240, 0.05, -10.0, -6.0};
  DistanceField field;
  explicit FreeField(const SpaceTimePlanner& p) { rebuild(p); }
  void rebuild(const SpaceTimePlanner& p) { field.update(map.view(), p.field_max_distance(0.05)); }
};

MovingObstacle mover(double x, double y, double vx, double vy, double r) {
  MovingObstacle m;
  m.position = {x, y};
  m.velocity = {vx, vy};
  m.radius = r;
  return m;
}

PlanTargets straight_ahead(double goal_x) {
  PlanTargets t;
  t.target = {goal_x, 0.0};
  t.progress_point = {goal_x, 0.0};
  return t;
}

ControlSequence hold(double v, double w) {
  ControlSequence q;
  q.v1 = q.v2 = q.v3 = v;
  q.w1 = q.w2 = q.w3 = w;
  return q;
}

Prediction predict_for(const SpaceTimePlanner& p, const std::vector<MovingObstacle>& movers,
                       double growth = 0.0) {
  const ConstantVelocityModel model(growth, p.config().moving_growth_cap);
  return predict(movers, model, p.config().sim_dt, p.steps(), p.config().moving_margin);
}

TEST(SpaceTime, ATimeIndexedCheckLetsAMoverCrossBehindTheRobot) {
  const SpaceTimePlanner planner(config(), kPaperFootprint);
  const FreeField free(planner);
  // The robot holds 0.5 m/s along y = 0 and is at x = 1 after 2 s. A disc crosses x = 1
  // going up at 0.5 m/s.
  const auto crossing_at = [&](double t_cross, double x = 1.0) {
    return mover(x, -0.5 * t_cross, 0.0, 0.5, 0.2);
  };
  // Arriving at 4.5 s, when the robot is 1.25 m past: no contact, though a snapshot of its
  // path (where it will ever be) lies across the robot's.
  const Rollout late = planner.roll({0, 0, 0}, 0.5, 0.0, hold(0.5, 0.0), straight_ahead(8.0),
                                    free.field, predict_for(planner, {crossing_at(4.5)}));
  EXPECT_FALSE(std::isfinite(late.contact_time));
  EXPECT_FALSE(std::isfinite(late.nominal_contact_time));
  EXPECT_GT(late.mover_clearance, 0.2);
  // Arriving at 2 s, when the robot is there: contact, and the robot is moving then.
  const Rollout met = planner.roll({0, 0, 0}, 0.5, 0.0, hold(0.5, 0.0), straight_ahead(8.0),
                                   free.field, predict_for(planner, {crossing_at(2.0)}));
  ASSERT_TRUE(std::isfinite(met.contact_time));
  EXPECT_GT(met.contact_time, 1.0);
  EXPECT_LT(met.contact_time, 2.1);
  EXPECT_TRUE(met.moving_at_contact);
  // Braking to a stop (0.42 m on) keeps clear of a mover crossing at x = 1.2 when the robot
  // holding its speed would be there.
  ControlSequence brake = hold(0.5, 0.0);
  brake.v2 = brake.v3 = 0.0;
  brake.w2 = brake.w3 = 0.0;
  brake.profile = Profile::kBrake;
  const Prediction at_1_2 = predict_for(planner, {crossing_at(2.4, 1.2)});
  EXPECT_TRUE(std::isfinite(
      planner.roll({0, 0, 0}, 0.5, 0.0, hold(0.5, 0.0), straight_ahead(8.0), free.field, at_1_2)
          .nominal_contact_time));
  const Rollout braked = planner.roll({0, 0, 0}, 0.5, 0.0, brake, straight_ahead(8.0), free.field, at_1_2);
  EXPECT_FALSE(std::isfinite(braked.nominal_contact_time));
}

TEST(SpaceTime, TheUncertaintyGrowsWithTimeUpToItsCap) {
  DwaConfig c = config();
  c.moving_growth = 0.1;
  c.moving_growth_cap = 0.3;
  const SpaceTimePlanner planner(c, kPaperFootprint);
  const ConstantVelocityModel model(c.moving_growth, c.moving_growth_cap);
  const Prediction p = predict({mover(2, 0, -0.5, 0, 0.2)}, model, c.sim_dt, planner.steps(), c.moving_margin);
  ASSERT_EQ(p.movers.size(), 1u);
  const Prediction::Track& tr = p.movers[0];
  EXPECT_DOUBLE_EQ(tr.radius[0], 0.2 + c.moving_margin);
  EXPECT_NEAR(tr.radius[20], 0.2 + c.moving_margin + 0.1, 1e-12);  // 1 s ahead
  EXPECT_NEAR(tr.radius[80], 0.2 + c.moving_margin + 0.3, 1e-12);  // 4 s: capped
  EXPECT_NEAR(tr.x[40], 1.0, 1e-12);                               // 2 s at -0.5 m/s
  // A mover whose future is known is not uncertain.
  MovingObstacle known = mover(0, 0, 1, 0, 0.2);
  known.path_dt = 0.5;
  known.path = {{0.0, 0.5}, {0.0, 1.0}};
  EXPECT_DOUBLE_EQ(model.uncertainty(known, 3.0), 0.0);
  EXPECT_NEAR(known.at(0.75).y(), 0.75, 1e-12);
  EXPECT_NEAR(known.at(2.0).x(), 1.0, 1e-12) << "past its path it goes on at its velocity";
}

// A kinematic robot driven by the planner at 20 Hz, with the acceleration limits, among
// movers at constant velocity, the planner seeing their true state.
struct ClosedLoop {
  SpaceTimePlanner planner;
  FreeField free;
  std::vector<MovingObstacle> movers;
  Pose2 pose{0, 0, 0};
  double v{0.0}, w{0.0}, t{0.0};
  double least_mover_gap{1e9};
  bool contact{false};
  std::vector<DwaResult> results;

  ClosedLoop(DwaConfig c, std::vector<MovingObstacle> m)
      : planner(c, kPaperFootprint), free(planner), movers(std::move(m)) {}

  std::vector<MovingObstacle> now() const {
    std::vector<MovingObstacle> out = movers;
    for (auto& m : out) m.position += m.velocity * t;
    return out;
  }
  double gap() const {
    // The footprint's rectangle against each mover's disc.
    double least = 1e9;
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    for (const auto& m : now()) {
      const double dx = m.position.x() - pose.x, dy = m.position.y() - pose.y;
      const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
      const double ex = std::max(0.0, std::abs(lx) - 0.25), ey = std::max(0.0, std::abs(ly) - 0.2);
      least = std::min(least, std::hypot(ex, ey) - m.radius);
    }
    return least;
  }
  void run(double seconds, const PlanTargets& targets) {
    const DwaConfig& c = planner.config();
    const double dt = c.control_period;
    for (int k = 0; k < static_cast<int>(seconds / dt); ++k) {
      const Prediction p = predict_for(planner, now(), c.moving_growth);
      results.push_back(planner.compute(pose, v, w, targets, free.field, p));
      const DwaResult& r = results.back();
      // The base reaches the command within its limits over the period.
      const double v1 = std::clamp(r.v, v - c.dec_v * dt, v + c.acc_v * dt);
      const double w1 = std::clamp(r.w, w - c.acc_w * dt, w + c.acc_w * dt);
      const int sub = 10;
      for (int i = 0; i < sub; ++i) {
        const double h = dt / sub;
        const double vv = v + (v1 - v) * (i + 0.5) / sub, ww = w + (w1 - w) * (i + 0.5) / sub;
        pose.x += vv * h * std::cos(pose.yaw + 0.5 * ww * h);
        pose.y += vv * h * std::sin(pose.yaw + 0.5 * ww * h);
        pose.yaw += ww * h;
      }
      v = v1;
      w = w1;
      t += dt;
      least_mover_gap = std::min(least_mover_gap, gap());
      contact = contact || gap() <= 0.0;
    }
  }
};

TEST(SpaceTime, WaitsOutsideAMoversLaneRatherThanInIt) {
  // The robot drives at 0.4 m/s towards a lane at x = 1.5 that a slow disc (0.3 m/s, 0.3 m)
  // crosses: it fills the robot's band (|y| < 0.55) from about 0.8 s to 4.5 s, too soon to
  // pass ahead of it and too long to be waited out at speed.
  ClosedLoop loop(config(), {mover(1.5, -0.8, 0.0, 0.3, 0.3)});
  loop.v = 0.4;
  const PlanTargets targets = straight_ahead(6.0);
  double front_while_in_lane = -1e9, slowest = 1e9;
  while (loop.t < 10.0) {
    loop.run(0.05, targets);
    // The disc across the robot's line: over 0.2 m of it inside the robot's band.
    const double mover_y = -0.8 + 0.3 * loop.t;
    if (std::abs(mover_y) < 0.2 + 0.3 - 0.2) {
      front_while_in_lane = std::max(front_while_in_lane, loop.pose.x + 0.25);
      slowest = std::min(slowest, loop.v);
    }
  }
  EXPECT_FALSE(loop.contact) << "least gap " << loop.least_mover_gap;
  EXPECT_GT(loop.least_mover_gap, 0.05);
  // While the disc is in the robot's way, the robot keeps out of its lane (its front short of
  // the disc's near side, 1.2 m) and slows to a crawl there ...
  EXPECT_LT(front_while_in_lane, 1.2);
  EXPECT_LT(slowest, 0.15);
  // ... and goes on once the disc has passed.
  EXPECT_GT(loop.pose.x, 3.0);
}

TEST(SpaceTime, NeverChoosesAFirstCommandWithoutAWayClearOfTheMovers) {
  // Random scenes of movers round a robot at speed: whatever it drives (not evading), some
  // sequence from that first command keeps clear of every mover's nominal disc over the
  // horizon, and, where the planner says it could, braking from it stops before any touch.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-3.0, 3.0), vel(-0.5, 0.5), rad(0.15, 0.35), speed(0.0, 0.6);
  const SpaceTimePlanner planner(config(), kPaperFootprint);
  const FreeField free(planner);
  int driving = 0, evading = 0;
  for (int scene = 0; scene < 60; ++scene) {
    std::vector<MovingObstacle> movers;
    for (int i = 0; i < 4; ++i) {
      MovingObstacle m = mover(pos(rng), pos(rng), vel(rng), vel(rng), rad(rng));
      if (m.position.norm() < 1.0) m.position *= 1.0 / std::max(0.1, m.position.norm());
      movers.push_back(m);
    }
    const double v0 = speed(rng);
    const Prediction p = predict_for(planner, movers, planner.config().moving_growth);
    std::vector<std::pair<ControlSequence, Rollout>> all;
    const DwaResult r = planner.compute({0, 0, 0}, v0, 0.0, straight_ahead(5.0), free.field, p,
                                        std::nullopt, &all);
    if (r.evading) {
      ++evading;
      continue;
    }
    if (!r.found) continue;
    ++driving;
    bool some_clear = false, brake_checked = false;
    const Prediction nominal = predict_for(planner, movers, 0.0);
    for (const auto& [q, roll] : all) {
      if (q.v1 != r.v || q.w1 != r.w) continue;
      const Rollout again = planner.roll({0, 0, 0}, v0, 0.0, q, straight_ahead(5.0), free.field, nominal);
      some_clear = some_clear || !std::isfinite(again.nominal_contact_time);
      if (q.profile == Profile::kBrake) brake_checked = true;
    }
    EXPECT_TRUE(some_clear) << "scene " << scene;
    EXPECT_TRUE(brake_checked) << "scene " << scene;
  }
  EXPECT_GT(driving, 20);
}

TEST(SpaceTime, BadMoversAreDroppedAndNamed) {
  std::vector<MovingObstacle> m = {mover(1, 1, 0, 0, 0.2), mover(NAN, 0, 0, 0, 0.2),
                                   mover(2, 0, 40, 0, 0.2), mover(3, 0, 0, 0, -1.0),
                                   mover(4, 0, 0.3, 0, 50.0)};
  MovingObstacle bad_path = mover(5, 0, 0, 0, 0.2);
  bad_path.path = {{5.0, 0.1}};
  bad_path.path_dt = 0.0;
  m.push_back(bad_path);
  std::string why;
  EXPECT_EQ(drop_bad_movers(m, MoverLimits{}, &why), 5);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_DOUBLE_EQ(m[0].position.x(), 1.0);
  EXPECT_NE(why.find("mover 1"), std::string::npos) << why;
  EXPECT_NE(why.find("non-finite"), std::string::npos) << why;
  std::vector<MovingObstacle> fast = {mover(2, 0, 40, 0, 0.2)};
  drop_bad_movers(fast, MoverLimits{}, &why);
  EXPECT_NE(why.find("speed of 40"), std::string::npos) << why;
}

TEST(SpaceTime, AnEmptyPredictionPlansOnTheStaticMapAlone) {
  const SpaceTimePlanner planner(config(), kPaperFootprint);
  FreeField f(planner);
  f.map.box(1.5, -1.0, 2.0, 1.0);  // a wall across the way, 1.25 m from the front
  f.rebuild(planner);
  const DwaResult r = planner.compute({0, 0, 0}, 0.5, 0.0, straight_ahead(5.0), f.field, Prediction{});
  ASSERT_TRUE(r.found);
  EXPECT_FALSE(r.evading);
  // Every pose of the chosen trajectory keeps clear of the wall.
  for (const Pose2& q : r.path) EXPECT_LT(q.x + 0.25, 1.5) << q.x << ", " << q.y;
  // A prediction that does not cover the horizon is refused, with what it needs.
  const Prediction short_one = predict({mover(3, 0, 0, 0, 0.2)},
                                       ConstantVelocityModel(0.0, 0.0), 0.05, 10, 0.0);
  try {
    planner.compute({0, 0, 0}, 0.0, 0.0, straight_ahead(5.0), f.field, short_one);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("covers 10 steps"), std::string::npos) << e.what();
  }
}

TEST(SpaceTime, TheSamplerHasEveryProfileWithinTheLimits) {
  DwaConfig c = config();
  c.min_v = -0.2;
  const Window win = dynamic_window(c, 0.3, 0.0);
  const std::vector<ControlSequence> seqs = sample_sequences(c, win, c.max_v);
  bool seen[5] = {};
  bool backs = false, stands_then_goes = false;
  for (const auto& q : seqs) {
    seen[static_cast<int>(q.profile)] = true;
    EXPECT_GE(q.v1, win.v_lo - 1e-12);
    EXPECT_LE(q.v1, win.v_hi + 1e-12);
    EXPECT_GE(q.w1, win.w_lo - 1e-12);
    EXPECT_LE(q.w1, win.w_hi + 1e-12);
    for (const double v : {q.v2, q.v3}) {
      EXPECT_GE(v, c.min_v - 1e-12);
      EXPECT_LE(v, c.max_v + 1e-12);
    }
    backs = backs || q.v2 < 0.0;
    stands_then_goes = stands_then_goes || (q.profile == Profile::kWaitGo && q.v2 == 0.0 && q.v3 > 0.0);
  }
  for (int p = 0; p < 5; ++p) EXPECT_TRUE(seen[p]) << profile_name(static_cast<Profile>(p));
  EXPECT_TRUE(backs);
  EXPECT_TRUE(stands_then_goes);
  // 5 x 9 first commands (w = 0 among them), each with its profiles.
  EXPECT_EQ(seqs.back().first + 1, 45u);
}

// Scan returns of a wall across the robot's way at x, from y = -1 to 1 m every 2 cm.
std::vector<Eigen::Vector2d> wall_at(double x) {
  std::vector<Eigen::Vector2d> wall;
  for (double y = -1.0; y <= 1.0; y += 0.02) wall.emplace_back(x, y);
  return wall;
}

TEST(Safety, StopsBeforeAWallAndSlowsForAnApproachingMover) {
  SafetyConfig sc;
  sc.enabled = true;
  sc.time_before_collision = 0.5;
  sc.dec_v = 100.0;  // braking all but at once: the held command's check alone
  sc.dec_w = 100.0;
  const CollisionMonitor monitor(sc, kPaperFootprint);
  // A wall of returns 0.3 m ahead of the front: at 0.6 m/s contact in 0.5 s... just under.
  const std::vector<Eigen::Vector2d> wall = wall_at(0.25 + 0.03);
  const SafetyVerdict stop = monitor.check(0, 0, 0, 0.6, 0.0, wall, {});
  EXPECT_EQ(stop.action, SafetyAction::kStopped);
  EXPECT_DOUBLE_EQ(stop.v, 0.0);
  EXPECT_NEAR(stop.time_to_contact, 0.08, 0.021);
  // 0.25 m ahead at 0.6 m/s: contact in about 0.42 s, slowed so that it is 0.5 s away.
  std::vector<Eigen::Vector2d> farther;
  for (auto p : wall) farther.emplace_back(p.x() + 0.2, p.y());
  const SafetyVerdict slow = monitor.check(0, 0, 0, 0.6, 0.0, farther, {});
  EXPECT_EQ(slow.action, SafetyAction::kSlowed);
  EXPECT_NEAR(slow.v, 0.6 * slow.time_to_contact / 0.5, 1e-12);
  EXPECT_LT(slow.v, 0.6);
  // Turning away from it: nothing to do.
  EXPECT_EQ(monitor.check(0, 0, 0, 0.0, 1.0, farther, {}).action, SafetyAction::kNone);
  // Driving away from a wall behind: nothing either.
  std::vector<Eigen::Vector2d> behind;
  for (auto p : wall) behind.emplace_back(-p.x() - 0.1, p.y());
  EXPECT_EQ(monitor.check(0, 0, 0, 0.6, 0.0, behind, {}).action, SafetyAction::kNone);
  // A mover coming head-on at 1 m/s, 0.55 m off the front: contact in about 0.42 s at
  // 0.3 m/s...
  const SafetyVerdict mover_near = monitor.check(0, 0, 0, 0.3, 0.0, {}, {mover(1.0, 0, -1.0, 0, 0.2)});
  EXPECT_NE(mover_near.action, SafetyAction::kNone);
  EXPECT_LT(mover_near.time_to_contact, 0.5);
  // ... and one going away is no concern.
  EXPECT_EQ(monitor.check(0, 0, 0, 0.3, 0.0, {}, {mover(1.0, 0, 1.0, 0, 0.2)}).action, SafetyAction::kNone);
  // Returns inside the footprint at the start are the robot's own: ignored.
  EXPECT_EQ(monitor.check(0, 0, 0, 0.6, 0.0, {{0.1, 0.0}}, {}).action, SafetyAction::kNone);
  // Disabled, it lets everything through.
  SafetyConfig off = sc;
  off.enabled = false;
  EXPECT_EQ(CollisionMonitor(off, kPaperFootprint).check(0, 0, 0, 0.6, 0.0, wall, {}).action,
            SafetyAction::kNone);
}

TEST(Safety, StopsACommandThatCannotBeBrakedInTime) {
  SafetyConfig sc;  // the braking check only
  sc.enabled = true;
  sc.dec_v = 0.3;
  const CollisionMonitor monitor(sc, kPaperFootprint);
  const std::vector<Eigen::Vector2d> wall = wall_at(0.25 + 0.5);
  // From 0.6 m/s braking at 0.3 m/s^2 takes 0.6 m: a wall 0.5 m off the front is met.
  const SafetyVerdict stop = monitor.check(0, 0, 0, 0.6, 0.0, wall, {});
  EXPECT_EQ(stop.action, SafetyAction::kStopped);
  EXPECT_DOUBLE_EQ(stop.v, 0.0);
  EXPECT_GT(stop.time_to_contact, 1.0);
  // From 0.5 m/s it takes 0.42 m: it stands first, and the command goes through.
  const SafetyVerdict go = monitor.check(0, 0, 0, 0.5, 0.0, wall, {});
  EXPECT_EQ(go.action, SafetyAction::kNone);
  EXPECT_DOUBLE_EQ(go.v, 0.5);
  // An arc that turns away from the wall brakes clear of it.
  EXPECT_EQ(monitor.check(0, 0, 0, 0.0, 1.0, wall, {}).action, SafetyAction::kNone);
  // A mover that comes into the braking path: stop.
  EXPECT_EQ(monitor.check(0, 0, 0, 0.3, 0.0, {}, {mover(1.0, 0, -0.8, 0, 0.2)}).action,
            SafetyAction::kStopped);
}

TEST(Safety, BadSettingsAreNamed) {
  SafetyConfig sc;
  sc.horizon = -1.0;
  try {
    CollisionMonitor(sc, kPaperFootprint);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("SafetyConfig.horizon"), std::string::npos);
  }
}

}  // namespace
}  // namespace veer::dwa
