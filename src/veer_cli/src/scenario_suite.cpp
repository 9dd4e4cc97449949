// veer scenario suite: many worlds, each its own `veer scenario run` process, then a summary.
#include <fcntl.h>
#include <glob.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "scenario.hpp"
#include "veer_runtime/error.hpp"

namespace veer::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// A collision at which the robot drove towards what it touched faster than this is the
// planner's fault (local-planning.md: "report collisions by who moved").
constexpr double kApproachingSpeed = 0.1;

std::vector<std::string> expand_worlds(const std::string& pattern) {
  std::vector<std::string> worlds;
  if (fs::is_directory(pattern)) {
    for (const auto& e : fs::directory_iterator(pattern)) {
      if (e.is_regular_file() && e.path().extension() == ".yaml") worlds.push_back(e.path().string());
    }
  } else {
    glob_t g{};
    if (::glob(pattern.c_str(), 0, nullptr, &g) == 0) {
      for (size_t i = 0; i < g.gl_pathc; ++i) worlds.emplace_back(g.gl_pathv[i]);
    }
    ::globfree(&g);
  }
  std::sort(worlds.begin(), worlds.end());
  if (worlds.empty()) throw Error("'" + pattern + "': no world files (a folder of .yaml or a glob)");
  return worlds;
}

struct Job {
  std::string world;
  fs::path out;
  std::optional<int64_t> seed;
  pid_t pid{-1};
  int status{-1};
};

pid_t start_run(const Job& job, const SuiteOptions& o) {
  std::vector<std::string> argv{"veer", "scenario", "run", job.world, "--out", job.out.string(),
                                "--quiet"};
  for (const auto& p : o.params) argv.insert(argv.end(), {"--params", p});
  if (job.seed) argv.insert(argv.end(), {"--seed", std::to_string(*job.seed)});
  if (o.oracle) argv.push_back("--oracle");
  if (!o.stack.empty()) argv.insert(argv.end(), {"--stack", o.stack});
  if (!o.reports) argv.push_back("--no-report");
  const pid_t pid = fork();
  if (pid < 0) throw Error("fork failed");
  if (pid == 0) {
    // The run's own messages go to its folder, not over the progress bar.
    const std::string log = (job.out / "run.log").string();
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(fd);
    }
    std::vector<char*> cargv;
    for (auto& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    execv("/proc/self/exe", cargv.data());
    _exit(127);
  }
  return pid;
}

void progress(size_t done, size_t total, const std::string& last) {
  if (!::isatty(2)) return;
  const int width = 30;
  const int filled = total ? static_cast<int>(width * done / total) : width;
  std::fprintf(stderr, "\r[%s%s] %zu/%zu %-40.40s", std::string(filled, '#').c_str(),
               std::string(width - filled, ' ').c_str(), done, total, last.c_str());
  if (done == total) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

json read_result(const fs::path& dir) {
  std::ifstream in(dir / "result.json");
  if (!in) return nullptr;
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    return nullptr;
  }
}

std::string cell(const json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

}  // namespace

int run_suite(const SuiteOptions& o) {
  if (o.out_dir.empty()) throw Error("veer scenario suite: --out DIR is required");
  const auto worlds = expand_worlds(o.worlds);
  fs::create_directories(o.out_dir);
  std::vector<Job> jobs;
  std::map<std::string, int> stems;
  for (const auto& w : worlds) {
    std::string stem = fs::path(w).stem().string();
    if (stems[stem]++ > 0) stem += "_" + std::to_string(stems[stem]);
    if (o.seeds.empty()) {
      jobs.push_back(Job{w, fs::path(o.out_dir) / stem, o.seed});
      fs::create_directories(jobs.back().out);
    }
    for (const int64_t seed : o.seeds) {
      jobs.push_back(Job{w, fs::path(o.out_dir) / ("seed_" + std::to_string(seed)) / stem, seed});
      fs::create_directories(jobs.back().out);
    }
  }
  const size_t parallel = o.jobs > 0 ? static_cast<size_t>(o.jobs)
                                     : std::max(1u, std::thread::hardware_concurrency());
  size_t next = 0, done = 0, running = 0;
  std::map<pid_t, size_t> by_pid;
  progress(0, jobs.size(), "");
  while (done < jobs.size()) {
    while (running < parallel && next < jobs.size()) {
      jobs[next].pid = start_run(jobs[next], o);
      by_pid[jobs[next].pid] = next;
      ++next;
      ++running;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) break;
    const auto it = by_pid.find(pid);
    if (it == by_pid.end()) continue;
    jobs[it->second].status = status;
    --running;
    ++done;
    progress(done, jobs.size(), fs::path(jobs[it->second].world).stem().string());
  }

  // The summary: rates over all runs (and per seed, with --seeds), each with its 95 %
  // interval, the mean time over successes, the BARN score over the worlds that have one (a
  // failure scores 0).
  json results = json::array();
  std::string runs_csv = "world,outcome,time_to_goal_s,path_length_m,min_clearance_m,collisions,"
                         "mean_speed_mps,max_speed_mps,barn_score,seed,reason,collision_with,"
                         "approach_speed_mps,safety_slowed_cycles,safety_stopped_cycles\n";
  std::vector<json> read(jobs.size());
  for (size_t i = 0; i < jobs.size(); ++i) {
    const Job& job = jobs[i];
    json r = read_result(job.out);
    read[i] = r;
    json row{{"world", job.world}, {"dir", job.out.string()}};
    if (job.seed) row["seed"] = *job.seed;
    if (r.is_null()) {
      row["outcome"] = "error";
      row["reason"] = "no result.json; see " + (job.out / "run.log").string();
      runs_csv += "\"" + job.world + "\",error,,,,,,,,,\"see run.log\",,,,\n";
      results.push_back(row);
      continue;
    }
    for (const char* k : {"outcome", "time_to_goal_s", "barn_score", "reason", "min_clearance_m",
                          "collision", "controller"}) {
      row[k] = r.contains(k) ? r[k] : json(nullptr);
    }
    results.push_back(row);
    std::string reason = cell(r["reason"]);
    std::replace(reason.begin(), reason.end(), '"', '\'');
    const json collision = r.contains("collision") ? r["collision"] : json(nullptr);
    const json controller = r.contains("controller") ? r["controller"] : json(nullptr);
    const auto sub = [](const json& j, const char* k) { return j.is_object() && j.contains(k) ? cell(j[k]) : ""; };
    runs_csv += "\"" + job.world + "\"," + r.value("outcome", "error") + "," + cell(r["time_to_goal_s"]) + "," +
                cell(r["path_length_m"]) + "," + cell(r["min_clearance_m"]) + "," +
                cell(r["collisions"]) + "," + cell(r["mean_speed_mps"]) + "," +
                cell(r["max_speed_mps"]) + "," + cell(r["barn_score"]) + "," + cell(r["seed"]) +
                ",\"" + reason + "\"," + sub(collision, "with") + "," + sub(collision, "approach_speed_mps") +
                "," + sub(controller, "safety_slowed_cycles") + "," + sub(controller, "safety_stopped_cycles") + "\n";
  }
  const auto aggregate = [&](const std::function<bool(const Job&)>& take) {
    int64_t n = 0, succeeded = 0, collided = 0, timed_out = 0, aborted = 0, errors = 0;
    int64_t approaching = 0, safety_runs = 0, barn_n = 0;
    double time_sum = 0.0, barn_sum = 0.0;
    for (size_t i = 0; i < jobs.size(); ++i) {
      if (!take(jobs[i])) continue;
      ++n;
      const json& r = read[i];
      if (r.is_null()) {
        ++errors;
        continue;
      }
      const std::string outcome = r.value("outcome", "error");
      succeeded += outcome == "succeeded";
      collided += outcome == "collided";
      timed_out += outcome == "timed_out";
      aborted += outcome == "aborted";
      if (outcome == "succeeded") time_sum += r["time_to_goal_s"].get<double>();
      if (r.contains("barn_score") && !r["barn_score"].is_null()) {
        barn_sum += r["barn_score"].get<double>();
        ++barn_n;
      }
      const json c = r.value("collision", json(nullptr));
      if (c.is_object() && c.value("approach_speed_mps", 0.0) > kApproachingSpeed) ++approaching;
      const json k = r.value("controller", json(nullptr));
      if (k.is_object() && k.value("safety_slowed_cycles", 0) + k.value("safety_stopped_cycles", 0) > 0) ++safety_runs;
    }
    const auto rate = [n](int64_t k) { return n ? static_cast<double>(k) / n : 0.0; };
    const auto interval = [n](int64_t k) {
      const auto [lo, hi] = wilson_interval(k, n);
      return json::array({lo, hi});
    };
    json a;
    a["runs"] = n;
    a["succeeded"] = succeeded;
    a["collided"] = collided;
    a["success_rate"] = rate(succeeded);
    a["success_rate_95"] = interval(succeeded);
    a["collision_rate"] = rate(collided);
    a["collision_rate_95"] = interval(collided);
    a["collisions_approaching"] = approaching;
    a["timeout_rate"] = rate(timed_out);
    a["abort_rate"] = rate(aborted);
    a["errors"] = errors;
    a["safety_layer_runs"] = safety_runs;
    a["mean_time_s"] = succeeded ? json(time_sum / succeeded) : json(nullptr);
    a["mean_barn_score"] = barn_n ? json(barn_sum / barn_n) : json(nullptr);
    return a;
  };
  json summary = aggregate([](const Job&) { return true; });
  summary["oracle"] = o.oracle;
  if (!o.seeds.empty()) {
    summary["seeds"] = o.seeds;
    json per_seed = json::object();
    for (const int64_t seed : o.seeds) {
      per_seed[std::to_string(seed)] = aggregate([seed](const Job& j) { return j.seed && *j.seed == seed; });
    }
    summary["per_seed"] = per_seed;
  }
  summary["results"] = results;
  const fs::path out(o.out_dir);
  std::ofstream(out / "summary.json") << summary.dump(2) << "\n";
  std::ofstream(out / "summary.csv")
      << "runs,success_rate,collision_rate,timeout_rate,abort_rate,errors,mean_time_s,"
         "mean_barn_score\n"
      << summary["runs"] << "," << summary["success_rate"] << "," << summary["collision_rate"] << ","
      << summary["timeout_rate"] << "," << summary["abort_rate"] << "," << summary["errors"] << ","
      << cell(summary["mean_time_s"]) << "," << cell(summary["mean_barn_score"]) << "\n";
  std::ofstream(out / "runs.csv") << runs_csv;
  std::cerr << "veer scenario suite: " << summary["runs"] << " runs: " << summary["succeeded"]
            << " succeeded, " << summary["collided"] << " collided ("
            << summary["collisions_approaching"] << " approaching), errors " << summary["errors"]
            << "; summary in " << (out / "summary.json").string() << std::endl;
  return summary["errors"].get<int64_t>() == 0 ? 0 : 1;
}

std::vector<int64_t> parse_seeds(const std::string& text) {
  std::vector<int64_t> out;
  const auto number = [&](const std::string& t) {
    size_t used = 0;
    long long v = -1;
    try {
      v = std::stoll(t, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != t.size() || v < 0) {
      throw std::invalid_argument("'" + t + "' in '" + text + "' is not a non-negative whole number");
    }
    return static_cast<int64_t>(v);
  };
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    const size_t dash = part.find('-', 1);
    int64_t lo, hi;
    if (dash == std::string::npos) {
      lo = hi = number(part);
    } else {
      lo = number(part.substr(0, dash));
      hi = number(part.substr(dash + 1));
      if (hi < lo) throw std::invalid_argument("the range '" + part + "' runs backwards");
      if (hi - lo > 100000) throw std::invalid_argument("the range '" + part + "' is too long");
    }
    for (int64_t s = lo; s <= hi; ++s) {
      if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
    }
  }
  if (out.empty()) throw std::invalid_argument("no seeds in '" + text + "'");
  return out;
}

std::pair<double, double> wilson_interval(int64_t k, int64_t n) {
  if (n <= 0) return {0.0, 1.0};
  constexpr double z = 1.959963984540054;
  const double p = static_cast<double>(k) / n, nn = static_cast<double>(n);
  const double centre = (p + z * z / (2 * nn)) / (1 + z * z / nn);
  const double half = z / (1 + z * z / nn) * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace veer::cli
