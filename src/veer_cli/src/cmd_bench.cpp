// veer bench ...: benchmarks that measure against a baseline in the same run.
#include "bench_pubsub.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "veer_runtime/component_loader.hpp"
#include "veer_runtime/error.hpp"

namespace veer::cli {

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
      {"slam", "SLAM on CARMEN logs [LOG...]: local matching's scans per second, the loop-closure "
               "search (branch and bound vs brute force), one pose-graph solve (Google Benchmark)."},
  };
  for (const auto& [name, help] : programs) {
    auto* sub = bench->add_subcommand(name, help + " Extra arguments go to the program.");
    sub->allow_extras();
    sub->callback([sub, program = "veer_" + name + "_bench"] {
      exec_installed("bin/" + program, sub->remaining(), "it is built when libbenchmark-dev is present");
    });
  }
  add_bench_bridge_command(*bench, rc);
}

}  // namespace veer::cli
