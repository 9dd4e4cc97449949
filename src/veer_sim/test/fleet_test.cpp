// Fleet worlds (`robots:`): loading, each robot's view, robots seeing and hitting each other,
// and the next goals of a soak.
#include <gtest/gtest.h>

#include <cmath>

#include "veer_sim/simulation.hpp"
#include "veer_sim/world_loader.hpp"

namespace veer::sim {
namespace {

const char* kTwo =
    "name: pair\nbounds: {xmin: 0, ymin: 0, xmax: 10, ymax: 6}\nwalls: true\n"
    "robot: {profile: paper}\n"
    "robots:\n"
    "  - {name: alpha, start: {x: 1.0, y: 3.0, yaw: 0.0}, goal: {x: 8.0, y: 3.0}}\n"
    "  - name: beta\n"
    "    start: {x: 5.0, y: 3.0, yaw: 3.14159}\n"
    "    goal: {x: 1.0, y: 1.0, xy_tolerance: 0.5}\n";

SimulationConfig quiet() {
  SimulationConfig c;
  c.laser.noise_stddev = 0.0;
  return c;
}

std::string error_of(const std::string& text) {
  try {
    parse_world(text, "fleet.yaml");
  } catch (const WorldError& e) {
    return e.what();
  }
  return "";
}

TEST(FleetWorld, LoadsEveryRobot) {
  const World w = parse_world(kTwo, "pair.yaml");
  ASSERT_EQ(w.robots.size(), 2u);
  EXPECT_EQ(w.robots[0].name, "alpha");
  EXPECT_EQ(w.robots[1].name, "beta");
  EXPECT_DOUBLE_EQ(w.robots[1].start.x, 5.0);
  EXPECT_DOUBLE_EQ(w.robots[1].goal.xy_tolerance, 0.5);
  EXPECT_DOUBLE_EQ(w.robots[0].goal.xy_tolerance, 0.25);
  const World beta = w.for_robot(1);
  EXPECT_TRUE(beta.robots.empty());
  EXPECT_DOUBLE_EQ(beta.start.x, 5.0);
  EXPECT_DOUBLE_EQ(beta.goal.y, 1.0);
}

TEST(FleetWorld, BadFleetsNameTheKey) {
  const std::string base =
      "name: f\nbounds: {xmin: 0, ymin: 0, xmax: 10, ymax: 6}\nwalls: true\nrobots:\n";
  const std::string a = "  - {name: a, start: {x: 1, y: 1, yaw: 0}, goal: {x: 2, y: 2}}\n";
  EXPECT_NE(error_of(base + a + a).find("fleet.yaml:6: 'robots[1].name': the name 'a' is taken"),
            std::string::npos)
      << error_of(base + a + a);
  EXPECT_NE(error_of(base + "  - {name: 1a, start: {x: 1, y: 1, yaw: 0}, goal: {x: 2, y: 2}}\n")
                .find("'robots[0].name': '1a' is not a namespace name"),
            std::string::npos);
  EXPECT_NE(error_of(base + "  - {name: a, start: {x: 0.05, y: 1, yaw: 0}, goal: {x: 2, y: 2}}\n")
                .find("'robots[0].start': the start is inside a wall"),
            std::string::npos);
  EXPECT_NE(error_of(base + "  - {name: a, start: {x: 1, y: 1, yaw: 0}}\n")
                .find("'robots[0].goal': missing required key"),
            std::string::npos);
  EXPECT_NE(error_of(base + a + "goal: {x: 1, y: 1}\n").find("'goal': a world with robots: gives"),
            std::string::npos);
  EXPECT_NE(error_of(base + a + "robot: {start: {x: 1, y: 1, yaw: 0}}\n")
                .find("'robot.start': a world with robots: gives"),
            std::string::npos);
  EXPECT_NE(error_of(base).find("'robots'"), std::string::npos);
  EXPECT_NE(error_of(base + "  - {name: a, speed: 1, start: {x: 1, y: 1, yaw: 0}, goal: {x: 2, y: 2}}\n")
                .find("'robots[0].speed': unknown key"),
            std::string::npos);
}

// Two robots head-on: each one's laser sees the other, and they collide, each naming the other.
TEST(Fleet, RobotsSeeAndHitEachOther) {
  const World w = parse_world(kTwo, "pair.yaml");
  Simulation a(w.for_robot(0), quiet());
  Simulation b(w.for_robot(1), quiet());
  auto share = [&] {
    a.set_other_robots({b.robot().footprint()}, {"beta"});
    b.set_other_robots({a.robot().footprint()}, {"alpha"});
  };
  share();
  // alpha's forward beam, from its centre, meets beta's back: 4 m less beta's half length.
  const Scan scan = a.scan();
  const size_t ahead = static_cast<size_t>(std::lround(-scan.angle_min / scan.angle_increment));
  EXPECT_NEAR(scan.ranges[ahead], 4.0 - 0.25, 0.02);
  int steps = 0;
  while (!a.finished() && !b.finished() && steps < 2000) {
    a.set_command(0.5, 0.0);
    b.set_command(0.5, 0.0);
    a.advance();
    b.advance();
    share();
    ++steps;
  }
  ASSERT_EQ(a.outcome(), Outcome::Collided);
  EXPECT_EQ(b.outcome(), Outcome::Collided);
  EXPECT_NE(a.outcome_reason().find("robot beta"), std::string::npos) << a.outcome_reason();
  EXPECT_NE(b.outcome_reason().find("robot alpha"), std::string::npos) << b.outcome_reason();
  EXPECT_DOUBLE_EQ(a.time(), b.time());
}

TEST(Fleet, StepIsAdvanceThenCheck) {
  // Outside a fleet step() is the two halves with no other robots: the same run exactly.
  const World w = parse_world(kTwo, "pair.yaml").for_robot(0);
  Simulation one(w, quiet());
  Simulation two(w, quiet());
  for (int i = 0; i < 300; ++i) {
    one.set_command(0.4, 0.1);
    two.set_command(0.4, 0.1);
    one.step();
    two.advance();
    two.set_other_robots({}, {});
  }
  EXPECT_EQ(one.ground_truth().x, two.ground_truth().x);
  EXPECT_EQ(one.ground_truth().yaw, two.ground_truth().yaw);
  EXPECT_EQ(one.min_clearance(), two.min_clearance());
}

TEST(Simulation, NextGoalsOfASoak) {
  World w = parse_world(kTwo, "pair.yaml").for_robot(0);
  w.goal = Goal{2.0, 3.0, std::nullopt, 0.25, std::nullopt};
  Simulation sim(w, quiet());
  while (!sim.finished()) {
    sim.set_command(0.5, 0.0);
    sim.step();
  }
  ASSERT_EQ(sim.outcome(), Outcome::Succeeded);
  std::string why;
  // Back to the start, with 5 s to get there: too little at 0.1 m/s backwards.
  ASSERT_TRUE(sim.set_goal(Goal{1.0, 3.0, std::nullopt, 0.1, std::nullopt}, 5.0, &why)) << why;
  EXPECT_FALSE(sim.finished());
  EXPECT_EQ(sim.goals_set(), 1);
  const double t0 = sim.time();
  while (!sim.finished()) {
    sim.set_command(-0.1, 0.0);
    sim.step();
  }
  EXPECT_EQ(sim.outcome(), Outcome::TimedOut);
  EXPECT_NEAR(sim.outcome_time() - t0, 5.0, 0.011);
  // A timed-out run takes a next goal; a bad goal or limit is refused.
  EXPECT_FALSE(sim.set_goal(Goal{1.0, 3.0, std::nullopt, 0.1, std::nullopt}, 0.0, &why));
  EXPECT_FALSE(sim.set_goal(Goal{std::nan(""), 3.0, std::nullopt, 0.1, std::nullopt}, 5.0, &why));
  ASSERT_TRUE(sim.set_goal(Goal{sim.ground_truth().x, 3.0, std::nullopt, 0.25, std::nullopt}, 5.0));
  EXPECT_EQ(sim.outcome(), Outcome::Succeeded) << "a goal where the robot stands is reached at once";
  // After a collision (into the right wall, on the way to a goal beyond it) no goal is taken.
  ASSERT_TRUE(sim.set_goal(Goal{20.0, 3.0, std::nullopt, 0.1, std::nullopt}, 60.0));
  while (!sim.finished()) {
    sim.set_command(0.6, 0.0);
    sim.step();
  }
  ASSERT_EQ(sim.outcome(), Outcome::Collided);
  EXPECT_FALSE(sim.set_goal(Goal{1.0, 3.0, std::nullopt, 0.1, std::nullopt}, 5.0, &why));
  EXPECT_NE(why.find("collided"), std::string::npos) << why;
  // Set down at the start, it runs again and takes goals.
  EXPECT_FALSE(sim.recover({9.9, 3.0, 0.0}, &why)) << "inside the wall";
  ASSERT_TRUE(sim.recover({1.0, 3.0, 0.0}, &why)) << why;
  EXPECT_FALSE(sim.finished());
  EXPECT_EQ(sim.robot().v(), 0.0);
  EXPECT_TRUE(sim.set_goal(Goal{2.0, 3.0, std::nullopt, 0.25, std::nullopt}, 60.0, &why)) << why;
  EXPECT_FALSE(sim.recover({1.0, 3.0, 0.0}, &why)) << "only after a collision";
}

}  // namespace
}  // namespace veer::sim
