// A NAV245 scan on barn_000 through the ObstacleIndex, against the same beams cast by a
// brute-force loop over every shape (the baseline); and one second of simulation (physics at
// 100 Hz, collision and clearance every step, the scans due) with the index, which bounds how
// fast a lockstep run can go.
#include <cstdlib>
#include <limits>
#include <iostream>
#include <optional>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "veer_sim/geometry.hpp"
#include "veer_sim/laser.hpp"
#include "veer_sim/obstacle_index.hpp"
#include "veer_sim/simulation.hpp"
#include "veer_sim/world_loader.hpp"

namespace {

using namespace veer::sim;

#ifndef VEER_SHARED_DATA_DIR
#error "VEER_SHARED_DATA_DIR must be defined by the build (see CMakeLists.txt)"
#endif

const World& barn() {
  static const World world = [] {
    const char* env = std::getenv("VEER_BARN_WORLD");
    return load_world(env ? env : VEER_SHARED_DATA_DIR "/barn/barn_000.yaml");
  }();
  return world;
}

// Poses in the BARN world: the start, the middle of the field, and near the goal.
const std::vector<Pose2D> kPoses = {{-2.25, 3.0, 1.57}, {-2.25, 8.0, 0.3}, {-1.0, 11.0, -2.0},
                                    {-3.5, 6.0, 3.0}};

LaserConfig nav245() {
  LaserConfig c = LaserConfig::sick_nav245();
  c.noise_stddev = 0.0;  // Both sides cast the same exact beams.
  return c;
}

void BM_ScanIndex(benchmark::State& state) {
  const ObstacleIndex index(barn(), state.range(1) / 1000.0);
  const LaserModel laser(nav245());
  const Pose2D pose = kPoses[state.range(0)];
  if (index.clearance({pose.x, pose.y}) < 0.1) state.SkipWithError("pose inside an obstacle");
  std::mt19937_64 rng(1);
  for (auto _ : state) {
    Scan s = laser.scan(index, pose, rng);
    benchmark::DoNotOptimize(s.ranges.data());
  }
}

void BM_ScanBruteForce(benchmark::State& state) {
  const ObstacleIndex index(barn());  // Only for its list of shapes.
  const std::vector<Shape>& shapes = index.static_shapes();
  const LaserModel laser(nav245());
  const LaserConfig& c = laser.config();
  const Pose2D lp = laser.laser_pose(kPoses[state.range(0)]);
  const Eigen::Vector2d origin(lp.x, lp.y);
  const double inc = c.angle_increment();
  std::vector<float> ranges(c.beams);
  for (auto _ : state) {
    for (int i = 0; i < c.beams; ++i) {
      const double angle = lp.yaw + c.angle_min + i * inc;
      std::optional<double> best;
      for (const auto& s : shapes) {
        const auto t = ray_cast(origin, angle, best ? *best : c.range_max, s);
        if (t && (!best || *t < *best)) best = t;
      }
      ranges[i] = best ? static_cast<float>(*best) : std::numeric_limits<float>::infinity();
    }
    benchmark::DoNotOptimize(ranges.data());
  }
}

// One sim second of a robot driving a slow arc through the BARN field (no noise), with the
// scans of the laser given by the argument: 0 the NAV245 (1440 beams at 25 Hz), 1 the BARN
// laser (720 beams at 10 Hz).
void BM_SimulateOneSecond(benchmark::State& state) {
  SimulationConfig c;
  c.robot = RobotConfig::barn();
  c.laser = state.range(0) == 0 ? nav245() : LaserConfig::barn();
  c.laser.noise_stddev = 0.0;
  World world = barn();
  world.time_limit_s = 1e9;
  int64_t steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    Simulation sim(world, c);
    state.ResumeTiming();
    for (int i = 0; i < 100; ++i) {
      sim.set_command(0.3, 0.05);
      if (sim.step().scan) benchmark::DoNotOptimize(sim.scan().ranges.data());
      ++steps;
    }
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_SimulateOneSecond)->DenseRange(0, 1)->Unit(benchmark::kMicrosecond)->Repetitions(5)
    ->ReportAggregatesOnly(true);

// Arguments: the pose's number and the cell size in millimetres (500 is the default).
BENCHMARK(BM_ScanIndex)->ArgsProduct({{0, 1, 2, 3}, {250, 500, 1000}})->Unit(benchmark::kMicrosecond)->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_ScanBruteForce)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond)->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
