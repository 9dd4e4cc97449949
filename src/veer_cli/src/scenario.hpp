// veer scenario run | suite: the simulator and the navigation stack on a world, to an outcome.
//
// A run loads a stack launch file (the simulator and the components that drive the robot),
// puts every component of it into one container in this process, sends the world's goal on
// goal_pose, and ends on the world's outcome (world-format.md). In lockstep (the default)
// one executor on sim time runs everything: each physics step, then every message and timer
// it made due, until nothing is pending; so the same world, parameters and seed give the same
// run on any machine, whatever its load. --realtime lets the simulator step against the wall
// clock instead, as a launched system does.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace veer::cli {

/// A scheduled kidnapping: at sim time t the robot is teleported to (x, y, yaw) in the map
/// frame (on the simulator's sim/teleport topic); odometry does not see it.
struct Kidnap {
  double t{0.0}, x{0.0}, y{0.0}, yaw{0.0};
};

/// Parses "T,X,Y,YAW" (four finite numbers, T >= 0); throws std::invalid_argument naming the
/// problem.
Kidnap parse_kidnap(const std::string& text);

/// Parses a set of seeds: "0-7", "0,3,5", "0-3,9" (non-negative, each range ascending); in
/// the order given, without repeats. Throws std::invalid_argument naming the bad part.
std::vector<int64_t> parse_seeds(const std::string& text);

/// The Wilson score interval of a proportion k / n at 95 %: {low, high} ({0, 1} for n == 0).
std::pair<double, double> wilson_interval(int64_t k, int64_t n);

/// A kidnapped robot counts as recovered once the estimate is this close to the truth and
/// stays so to the end of the run.
inline constexpr double kRecoveredXy = 0.2;    // m
inline constexpr double kRecoveredYaw = 0.2;   // rad

struct ScenarioOptions {
  std::string world;
  /// Parameter files for every component; when empty, the robot set of the world's
  /// robot.profile (share/veer/params/robot_<profile>.yaml).
  std::vector<std::string> params;
  /// Where the results go; default: veer_runs/<world name>.
  std::string out_dir;
  bool realtime{false};
  std::optional<int64_t> seed;
  /// The stack launch file; default: share/veer/launch-scripts/scenario_nav.launch.yaml.
  std::string stack;
  /// Carry the topics over Fast DDS too (default: only with --realtime).
  std::optional<bool> dds;
  bool report{true};
  double record_hz{20.0};
  bool quiet{false};
  std::optional<Kidnap> kidnap;
  /// The oracle run: the controller takes the movers, with their true future paths, from
  /// the simulator (sim/moving_obstacles) instead of its tracker.
  bool oracle{false};
};

/// Exit status: 0 succeeded, 3 the run ended otherwise (collided, timed_out, aborted);
/// a bad world, parameter or launch file throws veer::Error (exit status 1 in main).
int run_scenario(const ScenarioOptions& options);

struct StackFiles;
/// A fleet world (`robots:`): one simulator holds every robot, each robot gets the stack's
/// other components in its namespace; over DDS (--dds) each robot's stack is a participant
/// of its own and the sim and runner another, their samples going over UDPv4 loopback, and
/// every DDS sample is counted (written against taken). Writes DIR/NAME/result.json and
/// trajectory.csv per robot and DIR/result.json for the whole; exit status 0 when every
/// robot reached its goal (and, over DDS, no reliable sample was lost), 3 otherwise.
int run_fleet(const ScenarioOptions& options, const StackFiles& files);

struct SoakOptions {
  std::string world;
  int goals{1000};
  /// Memory samples every this many goals (and at the start and the end).
  int sample_every{100};
  /// Goals before the reference sample of the growth check.
  int warmup{100};
  /// Largest allowed growth of VmRSS after the warm-up (MiB).
  double rss_tolerance_mib{8.0};
  std::vector<std::string> params;
  std::string out_dir;
  std::optional<int64_t> seed;
  std::string stack;
  bool quiet{false};
};

/// `veer scenario soak`: one robot, goal after goal (the world's goal, then its start, and so
/// on) in lockstep, with VmRSS and VmHWM sampled; writes DIR/soak.json. A collision is
/// counted and the robot set down at the start. Exit status 0 when every goal was run and
/// VmRSS grew no more than the tolerance after the warm-up, 3 when it grew more.
int run_soak(const SoakOptions& options);

struct SuiteOptions {
  std::string worlds;  // A folder (its *.yaml) or a glob pattern.
  std::string out_dir;
  int jobs{0};  // 0: one per core.
  std::vector<std::string> params;
  std::optional<int64_t> seed;
  std::string stack;
  bool reports{false};
  /// Every world on each of these noise seeds (empty: once, with --seed or the world's).
  std::vector<int64_t> seeds;
  bool oracle{false};
};

/// Runs every world as its own `veer scenario run` process and writes summary.json,
/// summary.csv and runs.csv. Exit status 0 when every run produced a result.
int run_suite(const SuiteOptions& options);

/// The installed share folder of the repository's launch-scripts/, params/ and scripts.
std::string veer_share_dir();

}  // namespace veer::cli
