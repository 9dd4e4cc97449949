// veer scenario run | suite.
#include "commands.hpp"
#include "scenario.hpp"

namespace veer::cli {

void add_scenario_commands(CLI::App& root, int& rc) {
  auto* scenario = root.add_subcommand(
      "scenario", "Drive the simulator and the stack on world files, to an outcome.");
  scenario->require_subcommand(1);

  static ScenarioOptions o;
  static int64_t seed = 0;
  static bool realtime = false, lockstep = false, no_report = false, dds = false, no_dds = false;
  auto* run = scenario->add_subcommand(
      "run", "One world: writes result.json, trajectory.csv, world.json, report.png/svg. Exit "
             "status 0 when the robot reached the goal, 3 for any other outcome.");
  run->add_option("world", o.world, "World file (world-format.md).")->required();
  run->add_option("--params", o.params,
                  "Parameter file(s) for every component (default: the robot set of the world's "
                  "robot.profile, params/robot_<profile>.yaml).");
  run->add_option("--out", o.out_dir, "Output folder (default: veer_runs/<world name>).");
  auto* lock_flag = run->add_flag("--lockstep", lockstep, "Lockstep on sim time (the default).");
  run->add_flag("--realtime", realtime, "Step against the wall clock, as a launched system.")
      ->excludes(lock_flag);
  auto* seed_opt = run->add_option("--seed", seed, "Seed of the simulated noise.");
  run->add_option("--stack", o.stack,
                  "Stack launch file (components only; it declares the arg 'world'). Default: "
                  "launch-scripts/scenario_nav.launch.yaml (the whole stack).");
  auto* dds_flag = run->add_flag("--dds", dds, "Carry the topics over Fast DDS too.");
  run->add_flag("--no-dds", no_dds, "Keep the topics in the process.")->excludes(dds_flag);
  run->add_flag("--no-report", no_report, "Do not draw report.png/svg.");
  run->add_option("--record-hz", o.record_hz, "Rows of trajectory.csv per sim second.")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 1000.0));
  run->add_flag("--quiet", o.quiet, "Print nothing but errors.");
  run->add_flag("--oracle", o.oracle,
                "The oracle run: the controller gets the movers' true future paths from the "
                "simulator instead of its tracker's estimates (the ceiling of a world set).");
  static std::string kidnap;
  auto* kidnap_opt = run->add_option(
      "--kidnap", kidnap,
      "T,X,Y,YAW: at sim time T teleport the robot to (X, Y, YAW) in the map frame (a kidnapped "
      "robot: odometry does not see it); result.json gets kidnap_recovery_s.");
  run->callback([seed_opt, kidnap_opt, &rc] {
    if (*kidnap_opt) {
      try {
        o.kidnap = parse_kidnap(kidnap);
      } catch (const std::invalid_argument& e) {
        throw CLI::ValidationError("--kidnap", e.what());
      }
    }
    o.realtime = realtime;
    if (*seed_opt) {
      if (seed < 0) throw CLI::ValidationError("--seed", "must not be negative");
      o.seed = seed;
    }
    if (dds) o.dds = true;
    if (no_dds) o.dds = false;
    o.report = !no_report;
    rc = run_scenario(o);
  });

  static SoakOptions ko;
  static int64_t soak_seed = 0;
  auto* soak = scenario->add_subcommand(
      "soak", "One robot, goal after goal (the world's goal, then its start, ...) in lockstep, "
              "with VmRSS and VmHWM sampled: soak.json. A collision is counted and the robot set "
              "down at the start. Exit status 0 when VmRSS grew no more than the tolerance "
              "after the warm-up, 3 when it grew more.");
  soak->add_option("world", ko.world, "World file (one robot).")->required();
  soak->add_option("--goals", ko.goals, "Goals in a row.")->capture_default_str()->check(
      CLI::Range(1, 10000000));
  soak->add_option("--sample-every", ko.sample_every, "A memory sample every N goals.")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000000));
  soak->add_option("--warmup", ko.warmup,
                   "Goals before the reference sample of the growth check.")
      ->capture_default_str();
  soak->add_option("--rss-tolerance-mib", ko.rss_tolerance_mib,
                   "Largest VmRSS growth after the warm-up (MiB).")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e6));
  soak->add_option("--params", ko.params, "Parameter file(s) for every component.");
  soak->add_option("--out", ko.out_dir, "Output folder (default: veer_runs/<world name>_soak).");
  auto* soak_seed_opt = soak->add_option("--seed", soak_seed, "Seed of the simulated noise.");
  soak->add_option("--stack", ko.stack, "Stack launch file (default: the whole stack).");
  soak->add_flag("--quiet", ko.quiet, "Print nothing but errors.");
  soak->callback([soak_seed_opt, &rc] {
    if (*soak_seed_opt) {
      if (soak_seed < 0) throw CLI::ValidationError("--seed", "must not be negative");
      ko.seed = soak_seed;
    }
    rc = run_soak(ko);
  });

  static SuiteOptions so;
  static int64_t suite_seed = 0;
  auto* suite = scenario->add_subcommand(
      "suite", "Many worlds, each in its own process: summary.json, summary.csv, runs.csv.");
  suite->add_option("worlds", so.worlds, "A folder of world files or a glob ('barn/*.yaml').")
      ->required();
  suite->add_option("--out", so.out_dir, "Output folder: one subfolder per world.")->required();
  suite->add_option("--jobs,-j", so.jobs, "Runs at once (default: one per core).")
      ->check(CLI::Range(0, 256));
  suite->add_option("--params", so.params, "Parameter file(s) for every run.");
  auto* suite_seed_opt = suite->add_option("--seed", suite_seed, "Seed of every run.");
  suite->add_option("--stack", so.stack, "Stack launch file of every run.");
  suite->add_flag("--reports", so.reports, "Draw every run's report.png (slower).");
  suite->add_flag("--oracle", so.oracle, "Every run an oracle run (see scenario run --oracle).");
  static std::string seeds;
  auto* seeds_opt = suite->add_option(
      "--seeds", seeds,
      "Every world on each of these noise seeds: a range 0-7, a list 0,3,5 or both (0-3,9); "
      "summary.json then aggregates per seed and overall, with 95 % intervals.");
  seeds_opt->excludes(suite_seed_opt);
  suite->callback([suite_seed_opt, seeds_opt, &rc] {
    if (*seeds_opt) {
      try {
        so.seeds = parse_seeds(seeds);
      } catch (const std::invalid_argument& e) {
        throw CLI::ValidationError("--seeds", e.what());
      }
    }
    if (*suite_seed_opt) {
      if (suite_seed < 0) throw CLI::ValidationError("--seed", "must not be negative");
      so.seed = suite_seed;
    }
    rc = run_suite(so);
  });
}

}  // namespace veer::cli
