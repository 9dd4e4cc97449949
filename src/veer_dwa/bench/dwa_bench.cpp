// One DWA control cycle on a realistic local costmap: a 200 x 200 window of 0.05 m cells
// (10 m x 10 m) holding a BARN-like field of posts, the paper's robot at the centre at
// 0.5 m/s. The fast search (distance field, precomputed once a cycle, and the skip of steps
// far from obstacles) runs beside the straightforward one (a brute-force cell search for
// every disc of every step) on the same window; both must pick the same command.
#include <cmath>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "veer_dwa/dwa.hpp"
#include "veer_dwa/spacetime.hpp"

namespace {

using namespace veer;
using namespace veer::dwa;

struct Scene {
  core::GridGeometry geometry;
  std::vector<uint8_t> costs;
  core::CostmapView view() const { return core::CostmapView(geometry, "odom", costs.data()); }
};

const Scene& scene() {
  static const Scene s = [] {
    Scene s;
    s.geometry.size_x = s.geometry.size_y = 200;
    s.geometry.resolution = 0.05;
    s.geometry.origin = {-5.0, -5.0};
    s.costs.assign(200 * 200, 0);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> pos(-5.0, 5.0), radius(0.075, 0.15);
    int placed = 0;
    while (placed < 60) {
      const double cx = pos(rng), cy = pos(rng), r = radius(rng);
      if (std::hypot(cx, cy) < 0.8) continue;  // leave the robot room
      ++placed;
      for (int my = 0; my < 200; ++my) {
        for (int mx = 0; mx < 200; ++mx) {
          const Eigen::Vector2d c = s.geometry.map_to_world(mx, my);
          if (std::hypot(c.x() - cx, c.y() - cy) <= r) s.costs[my * 200 + mx] = core::kLethalObstacle;
        }
      }
    }
    return s;
  }();
  return s;
}

const core::Footprint kFootprint =
    core::Footprint::polygon({{0.25, 0.2}, {-0.25, 0.2}, {-0.25, -0.2}, {0.25, -0.2}});

Dwa make_dwa(int samples) {
  DwaConfig c;
  c.v_samples = samples;
  c.w_samples = samples;
  c.sim_time = 2.0;
  c.sim_dt = 0.05;
  c.acc_v = 3.0;  // a window wide enough that the samples differ
  c.acc_w = 6.0;
  return Dwa(c, kFootprint);
}

const Pose2 kPose{0.0, 0.0, 0.4};
const Eigen::Vector2d kTarget{4.0, 3.0};

void BM_DistanceField(benchmark::State& state) {
  const Dwa dwa = make_dwa(10);
  DistanceField field;
  for (auto _ : state) {
    field.update(scene().view(), dwa.field_max_distance(0.05));
    benchmark::DoNotOptimize(field.cell(100, 100));
  }
}

void BM_CycleFast(benchmark::State& state) {
  const int samples = static_cast<int>(state.range(0));
  const Dwa dwa = make_dwa(samples);
  DistanceField field;
  int64_t trajectories = 0;
  DwaResult r;
  for (auto _ : state) {
    // A cycle builds its field from the newest costmap, then searches.
    field.update(scene().view(), dwa.field_max_distance(0.05));
    r = dwa.compute(kPose, 0.5, 0.0, kTarget, field);
    trajectories += r.candidates;
  }
  state.counters["trajectories"] = r.candidates;
  state.counters["admissible"] = r.admissible;
  state.counters["traj/s"] = benchmark::Counter(static_cast<double>(trajectories),
                                                benchmark::Counter::kIsRate);
}

void BM_CycleStraightforward(benchmark::State& state) {
  const int samples = static_cast<int>(state.range(0));
  const Dwa dwa = make_dwa(samples);
  // The result must equal the fast search's.
  const DistanceField field(scene().view(), dwa.field_max_distance(0.05));
  const DwaResult fast = dwa.compute(kPose, 0.5, 0.0, kTarget, field);
  int64_t trajectories = 0;
  DwaResult r;
  for (auto _ : state) {
    r = dwa.compute_reference(kPose, 0.5, 0.0, kTarget, scene().view());
    trajectories += r.candidates;
  }
  if (r.v != fast.v || r.w != fast.w || r.admissible != fast.admissible) {
    state.SkipWithError("the straightforward search picked another command");
  }
  state.counters["trajectories"] = r.candidates;
  state.counters["traj/s"] = benchmark::Counter(static_cast<double>(trajectories),
                                                benchmark::Counter::kIsRate);
}

// A cycle of params/moving_obstacles.yaml's controller (the paper robot's 21 x 41 samples,
// movers predicted 5 s ahead with continuations and growth) on an empty 6 m x 6 m window:
// Arg 1, an evasion (moving_solid/moving_03 at 16.5 s: every arc meets a grown disc, and the
// evasion checks the arcs against the predicted discs without growth, and the first it checks
// keeps clear of them); Arg 2, an evasion from a disc 0.75 m off coming at the robot, which
// no arc keeps clear of even without growth (every arc checked); Arg 0, the movers of Arg 1
// 4 m further off, an ordinary cycle, the baseline.
void BM_CycleMovers(benchmark::State& state) {
  DwaConfig c;
  c.predict_moving_obstacles = true;
  c.moving_continuations = true;
  c.prediction_time = 5.0;
  c.moving_growth = 0.15;
  c.min_v = -0.2;
  const Dwa dwa(c, kFootprint);
  core::GridGeometry g;
  g.size_x = g.size_y = 120;
  g.resolution = 0.05;
  g.origin = {-3.0, -3.0};
  const std::vector<uint8_t> costs(120 * 120, 0);
  const DistanceField field(core::CostmapView(g, "odom", costs.data()), dwa.field_max_distance(0.05));
  const double off = state.range(0) ? 0.0 : 4.0;
  std::vector<MovingObstacle> movers{{{-0.05, -1.70 - off}, {0.0, 0.39}, 0.30},
                                     {{1.05 + off, -0.06}, {0.08, -0.41}, 0.29}};
  if (state.range(0) == 2) movers = {{{0.0, -0.75}, {0.0, 0.4}, 0.30}};
  DwaResult r;
  for (auto _ : state) {
    r = dwa.compute({0.0, 0.0, 0.01}, -0.18, 0.0, {2.7, 0.17}, field, movers);
    benchmark::DoNotOptimize(r.v);
  }
  if (r.evading != (state.range(0) != 0)) state.SkipWithError("not the cycle it is meant to be");
  state.counters["trajectories"] = r.candidates;
}

// A cycle of the space-time planner with its defaults (the paper robot's window of 21 x 41
// first commands, each with its profiles: about 10,000 sequences over 5 s, each checked step
// by step in time) on the BARN-like window of BM_CycleFast, at 0.5 m/s, among Arg movers
// (0, 3 or 6 discs crossing round the robot, predicted at constant velocity with the default
// growth). The prediction's table is made in the loop, as the controller makes it a cycle.
void BM_SpaceTime(benchmark::State& state) {
  DwaConfig c;
  const SpaceTimePlanner planner(c, kFootprint);
  DistanceField field;
  std::vector<MovingObstacle> movers;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pos(-2.5, 2.5), vel(-0.5, 0.5);
  while (static_cast<int>(movers.size()) < state.range(0)) {
    MovingObstacle m;
    m.position = {pos(rng), pos(rng)};
    if (m.position.norm() < 1.0) continue;
    m.velocity = {vel(rng), vel(rng)};
    m.radius = 0.25;
    movers.push_back(m);
  }
  PlanTargets targets;
  targets.target = kTarget;
  targets.progress_point = kTarget;
  const ConstantVelocityModel model(c.moving_growth, c.moving_growth_cap);
  DwaResult r;
  int64_t trajectories = 0;
  for (auto _ : state) {
    field.update(scene().view(), planner.field_max_distance(0.05));
    const Prediction p = predict(movers, model, c.sim_dt, planner.steps(), c.moving_margin, c.moving_buffer);
    r = planner.compute(kPose, 0.5, 0.0, targets, field, p);
    trajectories += r.candidates;
  }
  state.counters["trajectories"] = r.candidates;
  state.counters["admissible"] = r.admissible;
  state.counters["traj/s"] = benchmark::Counter(static_cast<double>(trajectories),
                                                benchmark::Counter::kIsRate);
}

// 20 x 20 = 400 trajectories (about DWB's default), 100 x 100 = 10,000 (the target).
BENCHMARK(BM_DistanceField)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_CycleFast)->Arg(20)->Arg(100)->Unit(benchmark::kMicrosecond)->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_CycleMovers)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_SpaceTime)->Arg(0)->Arg(3)->Arg(6)->Unit(benchmark::kMillisecond)->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_CycleStraightforward)->Arg(20)->Unit(benchmark::kMillisecond)->Repetitions(3)
    ->Iterations(2)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
