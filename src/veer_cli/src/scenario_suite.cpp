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
#include <map>
#include <thread>

#include <nlohmann/json.hpp>

#include "scenario.hpp"
#include "veer_runtime/error.hpp"

namespace veer::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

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
  pid_t pid{-1};
  int status{-1};
};

pid_t start_run(const Job& job, const SuiteOptions& o) {
  std::vector<std::string> argv{"veer", "scenario", "run", job.world, "--out", job.out.string(),
                                "--quiet"};
  for (const auto& p : o.params) argv.insert(argv.end(), {"--params", p});
  if (o.seed) argv.insert(argv.end(), {"--seed", std::to_string(*o.seed)});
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
    jobs.push_back(Job{w, fs::path(o.out_dir) / stem});
    fs::create_directories(jobs.back().out);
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

  // The summary: rates over all runs, the mean time over successes, the BARN score over the
  // worlds that have one (a failure scores 0).
  json results = json::array();
  int n = 0, succeeded = 0, collided = 0, timed_out = 0, aborted = 0, errors = 0;
  double time_sum = 0.0, barn_sum = 0.0;
  int barn_n = 0;
  std::string runs_csv = "world,outcome,time_to_goal_s,path_length_m,min_clearance_m,collisions,"
                         "mean_speed_mps,max_speed_mps,barn_score,seed,reason\n";
  for (const auto& job : jobs) {
    ++n;
    json r = read_result(job.out);
    json row{{"world", job.world}, {"dir", job.out.string()}};
    if (r.is_null()) {
      ++errors;
      row["outcome"] = "error";
      row["reason"] = "no result.json; see " + (job.out / "run.log").string();
      runs_csv += "\"" + job.world + "\",error,,,,,,,,,\"see run.log\"\n";
      results.push_back(row);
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
    for (const char* k : {"outcome", "time_to_goal_s", "barn_score", "reason"}) row[k] = r[k];
    results.push_back(row);
    std::string reason = cell(r["reason"]);
    std::replace(reason.begin(), reason.end(), '"', '\'');
    runs_csv += "\"" + job.world + "\"," + outcome + "," + cell(r["time_to_goal_s"]) + "," +
                cell(r["path_length_m"]) + "," + cell(r["min_clearance_m"]) + "," +
                cell(r["collisions"]) + "," + cell(r["mean_speed_mps"]) + "," +
                cell(r["max_speed_mps"]) + "," + cell(r["barn_score"]) + "," + cell(r["seed"]) +
                ",\"" + reason + "\"\n";
  }
  auto rate = [n](int k) { return n ? static_cast<double>(k) / n : 0.0; };
  json summary;
  summary["runs"] = n;
  summary["success_rate"] = rate(succeeded);
  summary["collision_rate"] = rate(collided);
  summary["timeout_rate"] = rate(timed_out);
  summary["abort_rate"] = rate(aborted);
  summary["errors"] = errors;
  summary["mean_time_s"] = succeeded ? json(time_sum / succeeded) : json(nullptr);
  summary["mean_barn_score"] = barn_n ? json(barn_sum / barn_n) : json(nullptr);
  summary["results"] = results;
  const fs::path out(o.out_dir);
  std::ofstream(out / "summary.json") << summary.dump(2) << "\n";
  std::ofstream(out / "summary.csv")
      << "runs,success_rate,collision_rate,timeout_rate,abort_rate,errors,mean_time_s,"
         "mean_barn_score\n"
      << n << "," << rate(succeeded) << "," << rate(collided) << "," << rate(timed_out) << ","
      << rate(aborted) << "," << errors << "," << cell(summary["mean_time_s"]) << ","
      << cell(summary["mean_barn_score"]) << "\n";
  std::ofstream(out / "runs.csv") << runs_csv;
  std::cerr << "veer scenario suite: " << n << " runs: " << succeeded << " succeeded, " << collided
            << " collided, " << timed_out << " timed out, " << aborted << " aborted, " << errors
            << " errors; summary in " << (out / "summary.json").string() << std::endl;
  return errors == 0 ? 0 : 1;
}

}  // namespace veer::cli
