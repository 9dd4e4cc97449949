#include "veer_sim/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "veer_sim/world_loader.hpp"

namespace veer::sim {
namespace {

// A 10 m x 6 m room with walls; the robot starts at (1, 3) facing +x, the goal at (8, 3).
World room(const std::string& extra = "", double time_s = 60.0) {
  return parse_world("name: room\nbounds: {xmin: 0, ymin: 0, xmax: 10, ymax: 6}\nwalls: true\n"
                     "robot: {start: {x: 1.0, y: 3.0, yaw: 0.0}}\n"
                     "goal: {x: 8.0, y: 3.0, xy_tolerance: 0.25}\n"
                     "limits: {time_s: " + std::to_string(time_s) + "}\n" + extra,
                     "room.yaml");
}

SimulationConfig quiet_config() {
  SimulationConfig c;
  c.laser.noise_stddev = 0.0;
  return c;
}

// Steps until the run ends or max_steps pass, commanding (v, w) every step.
int drive(Simulation& sim, double v, double w, int max_steps) {
  int n = 0;
  while (!sim.finished() && n < max_steps) {
    sim.set_command(v, w);
    sim.step();
    ++n;
  }
  return n;
}

TEST(Simulation, TimeAdvancesInWholeSteps) {
  Simulation sim(room(), quiet_config());
  EXPECT_EQ(sim.step_ns(), 10'000'000);
  for (int i = 0; i < 7; ++i) sim.step();
  EXPECT_EQ(sim.time_ns(), 70'000'000);
  EXPECT_DOUBLE_EQ(sim.time(), 0.07);
}

TEST(Simulation, ScansAndOdometryComeAtTheirRates) {
  Simulation sim(room(), quiet_config());
  const StepEvents first = sim.poll_due();
  EXPECT_TRUE(first.scan);
  EXPECT_TRUE(first.odometry);
  EXPECT_FALSE(sim.poll_due().scan) << "each item is reported once";
  int scans = 0, odoms = 0;
  for (int i = 0; i < 100; ++i) {  // One second at 100 Hz.
    const StepEvents e = sim.step();
    scans += e.scan;
    odoms += e.odometry;
  }
  EXPECT_EQ(scans, 25);  // NAV245 at 25 Hz.
  EXPECT_EQ(odoms, 50);
}

TEST(Simulation, ReachesTheGoalDrivingStraight) {
  Simulation sim(room(), quiet_config());
  drive(sim, 0.6, 0.0, 100000);
  EXPECT_EQ(sim.outcome(), Outcome::Succeeded) << sim.outcome_reason();
  EXPECT_LE(sim.distance_to_goal(), 0.25);
  // From rest at 0.3 m/s^2 to 0.6 m/s takes 2 s (0.6 m), then 6.15 m at 0.6 m/s: about 12.25 s.
  EXPECT_NEAR(sim.outcome_time(), 12.25, 0.05);
  EXPECT_NEAR(sim.path_length(), 6.75, 0.02);
  EXPECT_EQ(sim.collisions(), 0);
  // Nearest at the start: the back edge (x = 1 - 0.25) to the left wall's face at 0.1.
  EXPECT_NEAR(sim.min_clearance(), 0.65, 1e-9);
  EXPECT_NEAR(sim.clearance(), 1.9, 0.01) << "the front edge to the right wall at the end";
}

TEST(Simulation, TheWorldStandsStillOnceTheRunEnds) {
  Simulation sim(room(), quiet_config());
  drive(sim, 0.6, 0.0, 100000);
  ASSERT_TRUE(sim.finished());
  const double t = sim.time();
  const Pose2D p = sim.ground_truth();
  EXPECT_FALSE(sim.set_command(0.6, 0.0));
  const StepEvents e = sim.step();
  EXPECT_FALSE(e.scan || e.odometry);
  EXPECT_EQ(sim.time(), t);
  EXPECT_EQ(sim.ground_truth().x, p.x);
}

TEST(Simulation, AfterTheOutcomeTheWorldGoesOnAndTheRunsFiguresStay) {
  Simulation sim(room(), quiet_config());
  EXPECT_FALSE(sim.go_on(1'000'000'000).odometry) << "nothing while the run is running";
  EXPECT_EQ(sim.time_ns(), 0);
  drive(sim, 0.6, 0.0, 100000);
  ASSERT_EQ(sim.outcome(), Outcome::Succeeded);
  const int64_t end_ns = sim.time_ns();
  const double end_x = sim.ground_truth().x;
  const double mean_speed = sim.mean_speed();
  const double path = sim.path_length();
  const double min_clearance = sim.min_clearance();
  EXPECT_FALSE(sim.set_command(0.0, 0.5)) << "ignored until the world goes on";
  int scans = 0, odoms = 0;
  for (int64_t k = 1; k <= 100; ++k) {  // One second, turning on the spot.
    sim.set_command(0.0, 0.5);
    const StepEvents e = sim.go_on(end_ns + k * sim.step_ns());
    scans += e.scan;
    odoms += e.odometry;
  }
  EXPECT_EQ(sim.time_ns(), end_ns + 1'000'000'000);
  EXPECT_EQ(scans, 25);
  EXPECT_EQ(odoms, 50);
  EXPECT_GT(sim.ground_truth().yaw, 0.2) << "it turned";
  EXPECT_GT(sim.ground_truth().x, end_x) << "braking from 0.6 m/s";
  EXPECT_GT(sim.odometry().w(), 0.4);
  EXPECT_EQ(sim.outcome(), Outcome::Succeeded);
  EXPECT_NEAR(sim.outcome_time(), static_cast<double>(end_ns) * 1e-9, 1e-12);
  EXPECT_EQ(sim.mean_speed(), mean_speed) << "what follows is not part of the run";
  EXPECT_EQ(sim.path_length(), path);
  EXPECT_EQ(sim.min_clearance(), min_clearance);
  sim.go_on(end_ns);
  EXPECT_EQ(sim.time_ns(), end_ns + 1'000'000'000) << "time never goes back";
}

TEST(Simulation, AfterACollisionTheRobotStands) {
  Simulation sim(room(), quiet_config());
  sim.teleport({9.0, 3.0, 0.0});  // the goal lies behind; the wall 0.65 m ahead
  drive(sim, 0.6, 0.0, 100000);
  ASSERT_EQ(sim.outcome(), Outcome::Collided) << sim.outcome_reason();
  const Pose2D p = sim.ground_truth();
  for (int64_t k = 1; k <= 50; ++k) {
    EXPECT_FALSE(sim.set_command(0.3, 0.0));
    sim.go_on(sim.time_ns() + sim.step_ns());
  }
  EXPECT_EQ(sim.robot().v(), 0.0);
  EXPECT_EQ(sim.odometry().v(), 0.0);
  EXPECT_EQ(sim.ground_truth().x, p.x);
  EXPECT_EQ(sim.outcome(), Outcome::Collided);
}

TEST(Simulation, DrivingIntoTheWallIsACollision) {
  World w = room();
  w.goal = Goal{1.0, 5.5, std::nullopt, 0.1, std::nullopt};  // Off to the side; we drive at -x.
  w.start.yaw = M_PI;
  Simulation sim(std::move(w), quiet_config());
  drive(sim, 0.6, 0.0, 100000);
  ASSERT_EQ(sim.outcome(), Outcome::Collided);
  EXPECT_EQ(sim.collisions(), 1);
  EXPECT_NE(sim.outcome_reason().find("left wall"), std::string::npos) << sim.outcome_reason();
  // Facing -x, the front edge (0.25 m ahead of the centre) meets the wall's face at x = 0.1.
  EXPECT_NEAR(sim.ground_truth().x, 0.35, 0.01);
  EXPECT_DOUBLE_EQ(sim.min_clearance(), 0.0);
}

TEST(Simulation, AMovingObstacleThatHitsAStandingRobotIsACollision) {
  const std::string mover =
      "dynamic_obstacles:\n"
      "  - {type: circle, radius: 0.2, speed: 0.5, waypoints: [[5.0, 3.0], [1.0, 3.0]], "
      "mode: once, start_time_s: 1.0}\n";
  Simulation sim(room(mover), quiet_config());
  drive(sim, 0.0, 0.0, 100000);
  ASSERT_EQ(sim.outcome(), Outcome::Collided);
  EXPECT_NE(sim.outcome_reason().find("moving obstacle 0"), std::string::npos);
  // The circle's edge reaches the robot's front face (x = 1.25) when its centre is at 1.45:
  // 3.55 m at 0.5 m/s after waiting 1 s.
  EXPECT_NEAR(sim.outcome_time(), 1.0 + 3.55 / 0.5, 0.011);
}

TEST(Simulation, TimesOutWhenTheGoalIsNotReached) {
  Simulation sim(room("", 2.0), quiet_config());
  drive(sim, 0.0, 0.0, 100000);
  EXPECT_EQ(sim.outcome(), Outcome::TimedOut);
  EXPECT_NEAR(sim.outcome_time(), 2.0, 1e-9);
  EXPECT_NE(sim.outcome_reason().find("time limit of 2 s"), std::string::npos);
}

TEST(Simulation, AbortEndsTheRunOnce) {
  Simulation sim(room(), quiet_config());
  sim.step();
  sim.abort("no path");
  EXPECT_EQ(sim.outcome(), Outcome::Aborted);
  EXPECT_EQ(sim.outcome_reason(), "no path");
  sim.abort("something else");
  EXPECT_EQ(sim.outcome_reason(), "no path");
}

TEST(Simulation, TheYawToleranceIsCheckedWhenGiven) {
  World w = room();
  w.goal.yaw = M_PI / 2;
  w.goal.yaw_tolerance = 0.1;
  Simulation sim(std::move(w), quiet_config());
  drive(sim, 0.6, 0.0, 1500);  // Passes through the goal facing +x.
  EXPECT_NE(sim.outcome(), Outcome::Succeeded);
}

TEST(Simulation, CommandsAreClippedToTheLimits) {
  Simulation sim(room(), quiet_config());
  drive(sim, 5.0, 0.0, 400);  // 4 s: long enough to reach the top speed.
  EXPECT_NEAR(sim.robot().v(), 0.6, 1e-12);
  EXPECT_FALSE(sim.set_command(std::nan(""), 0.0));
}

TEST(Simulation, TheSameSeedGivesTheSameRunAndAnotherSeedAnother) {
  auto run = [](uint64_t seed) {
    SimulationConfig c;
    c.seed = seed;
    c.odometry.v_stddev_per_mps = 0.05;
    c.odometry.w_stddev_per_radps = 0.05;
    Simulation sim(room(), c);
    std::vector<float> ranges;
    for (int i = 0; i < 300 && !sim.finished(); ++i) {
      sim.set_command(0.5, 0.2);
      if (sim.step().scan) {
        const Scan s = sim.scan();
        ranges.insert(ranges.end(), s.ranges.begin(), s.ranges.begin() + 10);
      }
    }
    return std::make_pair(ranges, sim.odometry().pose().x);
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7).first, run(8).first);
  EXPECT_NE(run(7).second, run(8).second);
}

TEST(Simulation, AScanSeesTheWallAhead) {
  Simulation sim(room(), quiet_config());
  const Scan s = sim.scan();
  // NAV245 beams start at -pi; beam 720 points along +x, to the right wall's face at 9.9 m.
  ASSERT_EQ(s.ranges.size(), 1440u);
  EXPECT_NEAR(s.ranges[720], 8.9, 1e-5);
}

TEST(Simulation, SpeedsAreTheGroundTruths) {
  Simulation sim(room(), quiet_config());
  drive(sim, 0.6, 0.0, 100000);
  EXPECT_NEAR(sim.max_speed(), 0.6, 1e-12);
  EXPECT_NEAR(sim.mean_speed(), sim.path_length() / sim.time(), 1e-3);
}

TEST(BarnScore, FollowsTheBenchmarksFormula) {
  World w = room();
  EXPECT_FALSE(barn_score(w, Outcome::Succeeded, 10.0).has_value());
  w.reference_path_length = 10.0;  // OT = 5 s.
  EXPECT_DOUBLE_EQ(*barn_score(w, Outcome::Succeeded, 20.0), 0.25);
  EXPECT_DOUBLE_EQ(*barn_score(w, Outcome::Succeeded, 3.0), 0.5) << "clipped at 2 OT";
  EXPECT_DOUBLE_EQ(*barn_score(w, Outcome::Succeeded, 100.0), 0.125) << "clipped at 8 OT";
  EXPECT_DOUBLE_EQ(*barn_score(w, Outcome::Collided, 20.0), 0.0);
}

TEST(Simulation, BadConfigsAreRejectedByName) {
  SimulationConfig c;
  c.physics_rate_hz = 0.0;
  EXPECT_THROW(
      {
        try {
          Simulation(room(), c);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("physics_rate_hz"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
  c = SimulationConfig{};
  c.physics_rate_hz = 10.0;  // Slower than the laser's 25 Hz.
  EXPECT_THROW(Simulation(room(), c), std::invalid_argument);
  c = SimulationConfig{};
  c.odometry.slip_fraction = 1.5;
  EXPECT_THROW(Simulation(room(), c), std::invalid_argument);
  c = SimulationConfig{};
  c.robot.max_v = -1.0;
  EXPECT_THROW(Simulation(room(), c), std::invalid_argument);
}

}  // namespace
}  // namespace veer::sim
