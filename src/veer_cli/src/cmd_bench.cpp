// veer bench ...: benchmarks that measure against a baseline in the same run.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "bench_pubsub.hpp"
#include "commands.hpp"
#include "veer_runtime/component_loader.hpp"
#include "veer_runtime/error.hpp"

namespace veer::cli {

namespace {

// Runs the Google Benchmark program `program` from the bin folder of an install prefix (a
// colcon install keeps each package under its own prefix), with `args`.
[[noreturn]] void exec_benchmark(const std::string& program, std::vector<std::string> args) {
  std::filesystem::path path;
  const ComponentLoader loader;
  for (const auto& prefix : loader.prefixes()) {
    const auto candidate = std::filesystem::path(prefix) / "bin" / program;
    if (std::filesystem::exists(candidate)) {
      path = candidate;
      break;
    }
  }
  if (path.empty()) {
    throw Error(program + " is not installed in any prefix (is the workspace sourced? it is "
                "built when libbenchmark-dev is present)");
  }
  args.insert(args.begin(), path.string());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(path.c_str(), argv.data());
  throw Error("cannot run " + path.string() + ": " + std::strerror(errno));
}

}  // namespace

void add_bench_commands(CLI::App& root, int& rc) {
  auto* bench =
      root.add_subcommand("bench", "Benchmarks (medians and ratios, same-run baselines).");
  bench->require_subcommand(1);
  static PubSubBenchOptions o;
  auto* pubsub = bench->add_subcommand(
      "pubsub", "Latency and throughput of Twist and LaserScan: Veer vs a plain Fast DDS pair.");
  pubsub->add_option("--latency-count", o.latency_count, "Messages in the latency phase (1 kHz).")
      ->capture_default_str();
  pubsub
      ->add_option("--throughput-count", o.throughput_count,
                   "Messages sent back to back in the throughput phase.")
      ->capture_default_str();
  pubsub->add_option("--scan-ranges", o.scan_ranges, "Beams of the LaserScan.")
      ->capture_default_str();
  pubsub->add_option("--rounds", o.rounds, "Rounds per configuration (medians are reported).")
      ->capture_default_str();
  pubsub->add_option("--out", o.out_json, "Write the results as JSON to this file.");
  pubsub->add_option("--role", o.role, "Internal.")->group("");
  pubsub->add_option("--impl", o.impl, "Internal.")->group("");
  pubsub->add_option("--type", o.type, "Internal.")->group("");
  pubsub->add_option("--phase", o.phase, "Internal.")->group("");
  pubsub->add_option("--count", o.count, "Internal.")->group("");
  pubsub->callback([&] { rc = run_pubsub_bench(o); });

  // The benchmark programs of the algorithm packages; extra arguments go to them.
  const std::vector<std::pair<std::string, std::string>> programs = {
      {"sim", "Simulator: laser ray casting (grid index vs all obstacles) and physics steps on "
              "BARN worlds (Google Benchmark)."},
      {"costmap", "Costmap: scan insertion into the octree vs OctoMap's own and a plain grid, "
                  "incremental vs full inflation, a full local update (Google Benchmark)."},
      {"dwa", "DWA: one control cycle with the distance field vs the straightforward search "
              "(Google Benchmark)."},
      {"planner", "Planner on MovingAI maps: MAP.map SCEN.scen [--planner NAME|all] "
                  "[--time-limit S] [--queries N] --out FILE.json."},
  };
  for (const auto& [name, help] : programs) {
    auto* sub = bench->add_subcommand(name, help + " Extra arguments go to the program.");
    sub->allow_extras();
    sub->callback([sub, program = "veer_" + name + "_bench"] {
      exec_benchmark(program, sub->remaining());
    });
  }
}

}  // namespace veer::cli
