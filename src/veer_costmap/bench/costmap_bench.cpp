// `veer bench costmap`: one local costmap update per scan, and its parts, against same-run
// baselines. Scans: a SICK NAV245 (1440 beams) from the simulator's laser model in a room whose
// walls lie 1 to 4 m from the robot, with a box crossing; a 200 x 200 window at 0.05 m.
//
//   Insert/Veer            the obstacle layer: one scan into the octree, projection included
//   Insert/OctoMapPointCloud      OctoMap's own insertPointCloud of the same scan (baseline)
//   Insert/OctoMapPointCloudLazy  the same with its lazy evaluation and one updateInnerOccupancy
//   Insert/PlainGrid       the same beams on a plain 2D log-odds grid, no octree (baseline)
//   Inflate/OneNewCell     inflation of the window after one obstacle cell appears or goes
//   Inflate/WholeWindow    inflation of the whole window (what costmap_2d does each update)
//   Update/Veer            a full local update: recentre, insert, project, inflate
//   Update/PlainGrid       the same with the plain grid in place of the octree (baseline)
//   FootprintCollides      the controller's footprint check at random poses (one call)
#include <cmath>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include "plain_ray_grid.hpp"
#include "veer_core/footprint_checker.hpp"
#include "veer_costmap/inflation_layer.hpp"
#include "veer_costmap/layered_costmap.hpp"
#include "veer_costmap/obstacle_layer.hpp"
#include "veer_sim/laser.hpp"
#include "veer_sim/obstacle_index.hpp"
#include "veer_sim/shapes.hpp"

namespace {

using namespace veer;
using namespace veer::costmap;

constexpr double kResolution = 0.05;
constexpr int kWindowCells = 200;
constexpr double kSensorHeight = 0.2;

// One scan and where it was taken.
struct Frame {
  LaserScan scan;
  Eigen::Isometry3d sensor;
  octomap::Pointcloud cloud;  // The end points, for OctoMap's insertPointCloud.
};

// A star-shaped room, walls at 2.5 + 1.5 sin(3 theta) metres from the centre (1 to 4 m), and a
// 0.4 m box driving across it; the robot drives 0.02 m a scan along a 1 m line and back.
const std::vector<Frame>& frames() {
  static const std::vector<Frame> all = [] {
    std::vector<sim::Shape> walls;
    const int sides = 90;
    auto wall_point = [](double t) {
      const double r = 2.5 + 1.5 * std::sin(3.0 * t);
      return Eigen::Vector2d(r * std::cos(t), r * std::sin(t));
    };
    for (int i = 0; i < sides; ++i) {
      walls.push_back(sim::make_segment(wall_point(2 * M_PI * i / sides),
                                        wall_point(2 * M_PI * (i + 1) / sides), 0.1));
    }
    sim::ObstacleIndex index(walls);
    sim::LaserConfig c = sim::LaserConfig::sick_nav245();
    c.noise_stddev = 0.0;
    const sim::LaserModel laser(c);
    std::mt19937_64 rng(1);
    std::vector<Frame> out;
    for (int k = 0; k < 100; ++k) {
      const double along = 0.02 * (k < 50 ? k : 100 - k) - 0.5;
      const sim::Pose2D pose{along, 0.1, 0.3};
      index.set_moving_shapes({sim::make_box(0.8, -1.5 + 0.03 * k, 1.2, -1.1 + 0.03 * k)});
      const sim::Scan s = laser.scan(index, pose, rng);
      Frame f;
      f.scan.angle_min = s.angle_min;
      f.scan.angle_increment = s.angle_increment;
      f.scan.angle_max = s.angle_min + s.angle_increment * (s.ranges.size() - 1.0);
      f.scan.range_min = c.range_min;
      f.scan.range_max = c.range_max;
      f.scan.ranges = s.ranges;
      f.sensor = Eigen::Isometry3d::Identity();
      f.sensor.translation() = Eigen::Vector3d(pose.x, pose.y, kSensorHeight);
      f.sensor.linear() = Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      for (std::size_t i = 0; i < s.ranges.size(); ++i) {
        if (!std::isfinite(s.ranges[i])) continue;
        const double a = pose.yaw + s.angle_min + i * s.angle_increment;
        f.cloud.push_back(static_cast<float>(pose.x + s.ranges[i] * std::cos(a)),
                          static_cast<float>(pose.y + s.ranges[i] * std::sin(a)),
                          static_cast<float>(kSensorHeight));
      }
      out.push_back(std::move(f));
    }
    return out;
  }();
  return all;
}

ObstacleLayerConfig obstacle_config() {
  ObstacleLayerConfig c;
  c.obstacle_max_range = 4.5;  // Every end point (1 to 4 m) is marked.
  c.raytrace_max_range = 5.0;
  return c;
}

core::GridGeometry window() {
  core::GridGeometry g;
  g.size_x = g.size_y = kWindowCells;
  g.resolution = kResolution;
  g.origin = {-0.5 * kWindowCells * kResolution, -0.5 * kWindowCells * kResolution};
  return g;
}

CostmapConfig local_config() {
  CostmapConfig c;
  c.rolling_window = true;
  c.width = c.height = kWindowCells * kResolution;
  c.resolution = kResolution;
  c.global_frame = "odom";
  c.static_layer.enabled = false;
  c.footprint = core::Footprint::circle(0.3);
  c.obstacle = obstacle_config();
  return c;
}

void count_scans(benchmark::State& state) {
  state.SetItemsProcessed(state.iterations());
  state.counters["beams"] = static_cast<double>(frames().front().scan.ranges.size());
}

void BM_Insert_Veer(benchmark::State& state) {
  ObstacleLayer layer(obstacle_config(), window());
  std::vector<std::size_t> changed;
  std::size_t k = 0;
  int64_t cells = 0;
  for (auto _ : state) {
    const Frame& f = frames()[k++ % frames().size()];
    changed.clear();
    cells += layer.insert_scan(f.scan, f.sensor, changed).cells_updated;
  }
  count_scans(state);
  state.counters["cells_per_scan"] = static_cast<double>(cells) / state.iterations();
}

void octomap_insert(benchmark::State& state, bool lazy) {
  octomap::OcTree tree(kResolution);
  const ObstacleLayerConfig c = obstacle_config();
  tree.setProbHit(c.hit_probability);
  tree.setProbMiss(c.miss_probability);
  tree.setClampingThresMin(c.clamping_min);
  tree.setClampingThresMax(c.clamping_max);
  std::size_t k = 0;
  for (auto _ : state) {
    const Frame& f = frames()[k++ % frames().size()];
    const octomap::point3d origin(static_cast<float>(f.sensor.translation().x()),
                                  static_cast<float>(f.sensor.translation().y()),
                                  static_cast<float>(kSensorHeight));
    tree.insertPointCloud(f.cloud, origin, c.raytrace_max_range, lazy);
    if (lazy) tree.updateInnerOccupancy();
  }
  count_scans(state);
}
void BM_Insert_OctoMapPointCloud(benchmark::State& state) { octomap_insert(state, false); }
void BM_Insert_OctoMapPointCloudLazy(benchmark::State& state) { octomap_insert(state, true); }

void BM_Insert_PlainGrid(benchmark::State& state) {
  bench::PlainRayGrid grid(obstacle_config(), window());
  std::vector<std::size_t> changed;
  std::size_t k = 0;
  for (auto _ : state) {
    const Frame& f = frames()[k++ % frames().size()];
    changed.clear();
    grid.insert_scan(f.scan, f.sensor, changed);
  }
  count_scans(state);
  // The baseline must do the same work: both give the same 2D cells on the whole sequence.
  ObstacleLayer layer(obstacle_config(), window());
  bench::PlainRayGrid check(obstacle_config(), window());
  std::vector<std::size_t> a, b;
  int differ = 0;
  for (const Frame& f : frames()) {
    layer.insert_scan(f.scan, f.sensor, a);
    check.insert_scan(f.scan, f.sensor, b);
  }
  for (std::size_t i = 0; i < window().cell_count(); ++i) differ += layer.column(i) != check.column(i);
  if (differ != 0) state.SkipWithError("the plain grid and the octree layer disagree");
}

// A 200 x 200 window inflated around the walls of one scan.
struct InflatedWindow {
  core::GridGeometry g = window();
  core::InflationLaw law;
  InflationLayer layer;
  std::vector<uint8_t> base, master;
  explicit InflatedWindow(double inflation_radius = 0.55)
      : law{0.3, inflation_radius, 10.0}, layer(law, kResolution) {
    ObstacleLayer obstacles(obstacle_config(), g);
    std::vector<std::size_t> changed;
    obstacles.insert_scan(frames()[0].scan, frames()[0].sensor, changed);
    base.assign(g.cell_count(), core::kFreeSpace);
    for (std::size_t i = 0; i < base.size(); ++i) {
      if (obstacles.column(i) == ObstacleLayer::Column::Occupied) base[i] = core::kLethalObstacle;
    }
    master.assign(g.cell_count(), core::kFreeSpace);
    layer.update(g, base, CellBox::all(g), master);
  }
};

void BM_Inflate_OneNewCell(benchmark::State& state) {
  InflatedWindow w;
  // A free cell near the middle of the room, toggled: appears, then goes, then appears...
  const int mx = 120, my = 104;
  for (auto _ : state) {
    uint8_t& c = w.base[w.g.index(mx, my)];
    c = c == core::kLethalObstacle ? core::kFreeSpace : core::kLethalObstacle;
    CellBox changed;
    changed.include(mx, my);
    w.layer.update(w.g, w.base, changed, w.master);
    benchmark::DoNotOptimize(w.master.data());
  }
  state.counters["window_cells"] = static_cast<double>(w.g.cell_count());
}

void BM_Inflate_WholeWindow(benchmark::State& state) {
  InflatedWindow w;
  for (auto _ : state) {
    w.layer.update(w.g, w.base, CellBox::all(w.g), w.master);
    benchmark::DoNotOptimize(w.master.data());
  }
  state.counters["window_cells"] = static_cast<double>(w.g.cell_count());
}

void BM_Update_Veer(benchmark::State& state) {
  LayeredCostmap cm(local_config());
  std::size_t k = 0;
  for (auto _ : state) {
    const Frame& f = frames()[k++ % frames().size()];
    cm.update_origin(f.sensor.translation().x(), f.sensor.translation().y());
    cm.insert_scan(f.scan, f.sensor);
    cm.update();
    benchmark::DoNotOptimize(cm.costs().data());
  }
  count_scans(state);
}

// The same update with the plain grid: recentring is left out (the plain grid does not roll),
// so this baseline does slightly less work.
void BM_Update_PlainGrid(benchmark::State& state) {
  const core::GridGeometry g = window();
  bench::PlainRayGrid grid(obstacle_config(), g);
  InflationLayer inflation(core::InflationLaw{0.3, 0.55, 10.0}, kResolution);
  std::vector<uint8_t> base(g.cell_count(), core::kFreeSpace), master = base;
  std::vector<std::size_t> changed;
  std::size_t k = 0;
  for (auto _ : state) {
    const Frame& f = frames()[k++ % frames().size()];
    changed.clear();
    grid.insert_scan(f.scan, f.sensor, changed);
    CellBox box;
    for (const std::size_t i : changed) {
      const uint8_t b = grid.column(i) == ObstacleLayer::Column::Occupied ? core::kLethalObstacle
                                                                         : core::kFreeSpace;
      if (b == base[i]) continue;
      base[i] = b;
      box.include(static_cast<int>(i % g.size_x), static_cast<int>(i / g.size_x));
    }
    inflation.update(g, base, box, master);
    benchmark::DoNotOptimize(master.data());
  }
  count_scans(state);
}

// Arguments: the footprint (0: a 0.7 x 0.6 m rectangle, 1: a disc of 0.3 m) and the inflation
// radius in cm. With the rectangle (circumscribed radius 0.46 m) an inflation radius of 0.55 m
// is too short for the centre-cost shortcut (0.46 m + 2 cells), so every free pose walks the
// outline; at 1 m the shortcut answers most poses from the centre cell.
void BM_FootprintCollides(benchmark::State& state) {
  InflatedWindow w(state.range(1) / 100.0);
  const core::CostmapView view(w.g, "odom", w.master.data(), w.law);
  const core::Footprint fp =
      state.range(0) == 0
          ? core::Footprint::polygon_from_flat({0.35, 0.3, -0.35, 0.3, -0.35, -0.3, 0.35, -0.3})
          : core::Footprint::circle(0.3);
  const core::FootprintChecker check(view, fp);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> pos(-3.0, 3.0), yaw(-M_PI, M_PI);
  std::vector<Eigen::Vector3d> poses(4096);
  for (auto& p : poses) p = {pos(rng), pos(rng), yaw(rng)};
  std::size_t k = 0;
  int64_t collisions = 0;
  for (auto _ : state) {
    const Eigen::Vector3d& p = poses[k++ & 4095];
    collisions += check.collides(p.x(), p.y(), p.z());
  }
  state.counters["collision_share"] = static_cast<double>(collisions) / state.iterations();
}

#define VEER_BENCH(fn, unit) \
  BENCHMARK(fn)->Unit(unit)->Repetitions(5)->ReportAggregatesOnly(true)

VEER_BENCH(BM_Insert_Veer, benchmark::kMicrosecond);
VEER_BENCH(BM_Insert_OctoMapPointCloud, benchmark::kMicrosecond);
VEER_BENCH(BM_Insert_OctoMapPointCloudLazy, benchmark::kMicrosecond);
VEER_BENCH(BM_Insert_PlainGrid, benchmark::kMicrosecond);
VEER_BENCH(BM_Inflate_OneNewCell, benchmark::kMicrosecond);
VEER_BENCH(BM_Inflate_WholeWindow, benchmark::kMicrosecond);
VEER_BENCH(BM_Update_Veer, benchmark::kMicrosecond);
VEER_BENCH(BM_Update_PlainGrid, benchmark::kMicrosecond);
VEER_BENCH(BM_FootprintCollides, benchmark::kNanosecond)->Args({0, 55})->Args({0, 100})->Args({1, 55});

}  // namespace

BENCHMARK_MAIN();
