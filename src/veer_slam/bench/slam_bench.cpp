// veer bench slam [LOG...]: per CARMEN log, local SLAM's scans per second, the loop-closure
// search per scan (branch and bound, with the brute-force correlative search of the same
// candidates as the same-run baseline), and one solve of the whole pose graph. Without LOG
// arguments: the Intel and ACES logs of ../shared/data/carmen.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "veer_slam/slam_replay.hpp"

namespace {

namespace fs = std::filesystem;
using veer::slam::CorrelativeMatcher;
using veer::slam::CorrelativeSearchWindow;
using veer::slam::GraphSlam;
using veer::slam::GraphSlamConfig;
using veer::slam::Pose2D;

// One log, replayed once; its closures are the search problems.
struct Case {
  veer::localization::CarmenLog log;
  std::unique_ptr<GraphSlam> slam;
  struct Search {
    std::shared_ptr<CorrelativeMatcher> matcher;
    const std::vector<Eigen::Vector2d>* points;
    Pose2D initial;
  };
  std::vector<Search> searches;
};

std::map<std::string, std::unique_ptr<Case>>& cases() {
  static std::map<std::string, std::unique_ptr<Case>> c;
  return c;
}

Case& load(const std::string& path) {
  auto& c = cases()[path];
  if (c) return *c;
  c = std::make_unique<Case>();
  c->log = veer::localization::read_carmen_log(path);
  c->slam = std::make_unique<GraphSlam>(GraphSlamConfig{});
  veer::slam::replay_graph_slam(c->log, *c->slam);
  const auto& g = c->slam->global();
  const auto submaps = g.submaps();
  std::map<int, std::shared_ptr<CorrelativeMatcher>> matchers;
  // Up to 40 accepted closures, each searched from 0.3 m, -0.2 m, 0.05 rad off its match.
  for (const auto& k : g.graph().constraints()) {
    if (k.kind != veer::slam::PoseConstraint::Kind::kLoopClosure || c->searches.size() >= 40) continue;
    auto& m = matchers[k.from];
    const auto& submap = *submaps[k.from].first;
    if (!m) m = std::make_shared<CorrelativeMatcher>(submap.finest(), g.config().branch_and_bound_depth, g.config().blur_sigma);
    c->searches.push_back({m, &g.node_points(k.to), submap.local_pose() * k.relative * Pose2D{0.3, -0.2, 0.05}});
  }
  return *c;
}

void local_slam(benchmark::State& state, const std::string& path) {
  Case& c = load(path);
  std::size_t scans = 0;
  for (auto _ : state) {
    veer::slam::LocalSlam local(GraphSlamConfig{}.local);
    local.set_initial_pose(c.log.scans.front().reference);
    for (const auto& s : c.log.scans) {
      benchmark::DoNotOptimize(local.process(veer::slam::carmen_scan(s), s.has_odometry ? std::optional<Pose2D>(s.odometry) : std::nullopt));
    }
    scans += c.log.scans.size();
  }
  state.counters["scans_per_s"] = benchmark::Counter(static_cast<double>(scans), benchmark::Counter::kIsRate);
}

void closure_search(benchmark::State& state, const std::string& path, bool brute_force) {
  Case& c = load(path);
  if (c.searches.empty()) return state.SkipWithError("no loop closures in this log");
  const CorrelativeSearchWindow window{1.0, 0.2, GraphSlamConfig{}.global.angular_step_range};
  const double min_score = GraphSlamConfig{}.global.min_score;
  std::size_t searches = 0, evaluations = 0;
  for (auto _ : state) {
    for (const auto& s : c.searches) {
      std::size_t e = 0;
      benchmark::DoNotOptimize(brute_force ? s.matcher->match_brute_force(*s.points, s.initial, window, min_score, &e)
                                           : s.matcher->match(*s.points, s.initial, window, min_score, &e));
      evaluations += e;
      ++searches;
    }
  }
  state.counters["searches_per_s"] = benchmark::Counter(static_cast<double>(searches), benchmark::Counter::kIsRate);
  state.counters["scores_per_search"] = static_cast<double>(evaluations) / static_cast<double>(std::max<std::size_t>(searches, 1));
}

void optimize(benchmark::State& state, const std::string& path) {
  Case& c = load(path);
  const veer::slam::PoseGraph& graph = c.slam->global().graph();
  for (auto _ : state) {
    veer::slam::PoseGraph g = graph;
    benchmark::DoNotOptimize(g.optimize());
  }
  state.counters["nodes"] = static_cast<double>(graph.num_nodes());
  state.counters["constraints"] = static_cast<double>(graph.constraints().size());
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::vector<std::string> logs(argv + 1, argv + argc);
  if (logs.empty()) {
    for (const char* name : {"intel-corrected.log.gz", "aces-corrected.log.gz"}) {
      logs.push_back((fs::path(VEER_SHARED_DATA_DIR) / "carmen" / name).string());
    }
  }
  for (const auto& log : logs) {
    if (!fs::exists(log)) {
      std::cerr << "veer_slam_bench: " << log << ": no such log\n";
      return 1;
    }
    const std::string name = fs::path(log).filename().string();
    benchmark::RegisterBenchmark(("local_slam/" + name).c_str(), local_slam, log)->Unit(benchmark::kMillisecond)->Iterations(1);
    benchmark::RegisterBenchmark(("closure_search_bnb/" + name).c_str(), closure_search, log, false)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("closure_search_brute_force/" + name).c_str(), closure_search, log, true)->Unit(benchmark::kMillisecond)->Iterations(1);
    benchmark::RegisterBenchmark(("optimize/" + name).c_str(), optimize, log)->Unit(benchmark::kMillisecond);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
