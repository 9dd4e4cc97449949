// The MovingAI benchmark of the global planner (`veer bench planner` runs it):
//
//   veer_planner_bench MAP.map SCEN.scen [--planner NAME|all|A,B,...] [--time-limit S]
//                      [--queries N] [--select spread|first] [--seed N] --out FILE.json
//
// loads MAP.map as a costmap for a point robot (1 m cells, no inflation), runs the
// scenario's queries with each planner named and writes, per planner and query, whether a
// path was found, its length, the planning time, the scenario's optimal octile length and
// their ratio, and per planner the summary `queries`, `success_rate`, `median_ratio`,
// `p95_ratio`, `median_time_s`, `p95_time_s`. The first planner's summary and results are
// also the top level of the file. Ratios are over the queries that found a path; times over
// all queries.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "veer_planner/global_planner.hpp"
#include "veer_planner/movingai.hpp"
#include "veer_planner/planner_config.hpp"

namespace {

// Keys in the order they are written, the planners in the order they ran.
using json = nlohmann::ordered_json;
using veer::planner::GlobalPlanner;
using veer::planner::MovingAiQuery;
using veer::planner::PlannerConfig;
using veer::planner::PlanResult;

// The planners of `--planner all`: the default first, the grid baseline, then OMPL's.
const std::vector<std::string> kAll = {"hybrid",           "astar",   "rrtconnect", "rrtstar",
                                       "informed_rrtstar", "prmstar", "bitstar"};

// The q-quantile (0..1) of `values` by linear interpolation between order statistics; NaN
// when empty.
double quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const double pos = q * (values.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(values.size() - 1, lo + 1);
  return values[lo] + (pos - lo) * (values[hi] - values[lo]);
}

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item == "all") {
      out.insert(out.end(), kAll.begin(), kAll.end());
    } else if (!item.empty()) {
      out.push_back(item);
    }
  }
  return out;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  }
  return "unknown";
}

// Runs `planner` over `queries` and returns its summary with the per-query results.
json run_planner(const std::string& planner, double time_limit,
                 const veer::core::CostmapView& costmap,
                 const std::vector<std::pair<std::size_t, MovingAiQuery>>& queries) {
  PlannerConfig config;
  config.planner = planner;
  config.time_budget_s = time_limit;
  GlobalPlanner global_planner(config);
  json results = json::array();
  std::vector<double> ratios, times;
  int found = 0;
  for (const auto& [index, q] : queries) {
    const PlanResult r = global_planner.plan(costmap, q.start(), q.goal());
    times.push_back(r.planning_time);
    json entry = {{"index", index},
                  {"bucket", q.bucket},
                  {"start", {q.start_x, q.start_y}},
                  {"goal", {q.goal_x, q.goal_y}},
                  {"found", r.ok},
                  {"time_s", r.planning_time},
                  {"optimal_length", q.optimal_length}};
    if (r.ok) {
      ++found;
      double ratio = std::nan("");
      if (q.optimal_length > 0.0) {
        ratio = r.length / q.optimal_length;
      } else if (r.length == 0.0) {
        ratio = 1.0;
      }
      if (std::isfinite(ratio)) ratios.push_back(ratio);
      entry["length"] = r.length;
      entry["ratio"] = number_or_null(ratio);
    } else {
      entry["length"] = nullptr;
      entry["ratio"] = nullptr;
      entry["error"] = r.error;
    }
    results.push_back(std::move(entry));
  }
  const double n = static_cast<double>(queries.size());
  json summary = {{"planner", planner},
                  {"time_limit_s", time_limit},
                  {"queries", queries.size()},
                  {"found", found},
                  {"success_rate", n > 0 ? found / n : 0.0},
                  {"median_ratio", number_or_null(quantile(ratios, 0.5))},
                  {"p95_ratio", number_or_null(quantile(ratios, 0.95))},
                  {"max_ratio", number_or_null(quantile(ratios, 1.0))},
                  {"median_time_s", number_or_null(quantile(times, 0.5))},
                  {"p95_time_s", number_or_null(quantile(times, 0.95))},
                  {"max_time_s", number_or_null(quantile(times, 1.0))}};
  std::printf(
      "%-18s queries %5zu  success %6.1f %%  ratio median %.4f p95 %.4f  time median "
      "%.4f s p95 %.4f s\n",
      planner.c_str(), queries.size(), 100.0 * summary["success_rate"].get<double>(),
      quantile(ratios, 0.5), quantile(ratios, 0.95), quantile(times, 0.5), quantile(times, 0.95));
  std::fflush(stdout);
  summary["results"] = std::move(results);
  return summary;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Runs the global planner on a MovingAI map and scenario (point robot, 1 m cells)"};
  std::string map_path, scen_path, out_path, planners = "hybrid", select = "spread";
  double time_limit = 1.0;
  std::size_t max_queries = 0;
  unsigned seed = 1;
  app.add_option("map", map_path, "the MovingAI .map file")->required();
  app.add_option("scen", scen_path, "its .scen scenario")->required();
  app.add_option("--planner", planners,
                 "planner name, a comma-separated list, or 'all' (hybrid, astar, rrtconnect, "
                 "rrtstar, informed_rrtstar, prmstar, bitstar)")
      ->capture_default_str();
  app.add_option("--time-limit", time_limit, "time budget per query, seconds")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--queries", max_queries, "run at most N queries (0: all)")->capture_default_str();
  app.add_option("--select", select,
                 "with --queries: 'spread' (evenly over the scenario, all buckets) or 'first'")
      ->capture_default_str()
      ->check(CLI::IsMember({"spread", "first"}));
  app.add_option("--seed", seed, "OMPL's random seed")->capture_default_str();
  app.add_option("--out", out_path, "the JSON file to write")->required();
  CLI11_PARSE(app, argc, argv);

  const std::vector<std::string> names = split(planners);
  if (names.empty()) {
    std::cerr << "no planner named\n";
    return 2;
  }
  for (const std::string& name : names) {
    if (!veer::planner::is_known_planner(name)) {
      std::cerr << "unknown planner '" << name << "'\n";
      return 2;
    }
  }
  veer::planner::set_random_seed(seed);

  veer::planner::MovingAiMap map;
  std::vector<MovingAiQuery> all;
  try {
    map = veer::planner::load_movingai_map(map_path);
    all = veer::planner::load_movingai_scenario(scen_path);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  std::vector<std::pair<std::size_t, MovingAiQuery>> queries;
  const std::size_t count = max_queries == 0 ? all.size() : std::min(max_queries, all.size());
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t index = select == "first" || count == all.size() ? k : k * all.size() / count;
    queries.emplace_back(index, all[index]);
  }
  std::printf("%s: %dx%d, %zu of %zu queries, time limit %.3f s\n", map_path.c_str(),
              map.geometry.size_x, map.geometry.size_y, queries.size(), all.size(), time_limit);

  const veer::core::CostmapView costmap = map.view();
  json planners_json = json::object();
  json first;
  for (const std::string& name : names) {
    json summary = run_planner(name, time_limit, costmap, queries);
    if (first.is_null()) first = summary;
    planners_json[name] = std::move(summary);
  }
  json out = first;
  out["map"] = map_path;
  out["scenario"] = scen_path;
  out["map_size"] = {map.geometry.size_x, map.geometry.size_y};
  out["scenario_queries"] = all.size();
  out["select"] = select;
  out["seed"] = seed;
  out["machine"] = {{"cores", std::thread::hardware_concurrency()}, {"cpu", cpu_model()}};
  out["planners"] = std::move(planners_json);
  std::ofstream file(out_path);
  if (!file) {
    std::cerr << "cannot write " << out_path << "\n";
    return 1;
  }
  file << out.dump(1) << "\n";
  return 0;
}
