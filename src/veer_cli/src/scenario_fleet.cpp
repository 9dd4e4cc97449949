// veer scenario run on a fleet world: ten robots (or any number) in one world and one domain,
// each with its own stack in its own namespace, in lockstep.
//
// Over DDS each robot's stack is a participant (a Context with its own executor) and the
// simulator and the runner another, so that every sample between the simulator and a stack
// crosses Fast DDS (over UDPv4 loopback: Fast DDS's own intra-process shortcut is off). The
// lockstep barrier after each physics step runs every executor until none has work and
// DeliveryStats says no sample is in flight; the same counts prove that no reliable sample
// was lost.
#include <algorithm>
#include <chrono>
#include <thread>
#include <filesystem>
#include <iostream>
#include <memory>

#include <veer_msgs/msg/navigation_status.hpp>

#include "scenario.hpp"
#include "scenario_stack.hpp"
#include "veer_runtime/delivery_stats.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/tf.hpp"

namespace veer::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// How long one barrier may wait for samples in flight before it counts them as lost, and how
// long discovery may take before the run gives up.
constexpr auto kBarrierTimeout = std::chrono::seconds(2);
constexpr auto kDiscoveryTimeout = std::chrono::seconds(60);

// One robot's stack: its context (shared with the simulator's when not over DDS), its
// components and the runner's view of it.
struct Stack {
  std::shared_ptr<Context> context;
  std::unique_ptr<Container> container;
  double cpu_s{0.0};          // callbacks of its executor (CPU time of the runner's thread)
  int64_t load_rss_kb{0};     // VmRSS that loading it added
  std::unique_ptr<TransformBuffer> tf;
  std::unique_ptr<TransformListener> listener;
  std::unique_ptr<TrajectoryRecorder> recorder;
  std::shared_ptr<Publisher<geometry_msgs::msg::PoseStamped>> goal_pub;
  std::shared_ptr<Subscription<veer_msgs::msg::NavigationStatus>> nav_sub;
  std::optional<veer_msgs::msg::NavigationStatus> nav_status;
};

const char* nav_state(uint8_t st) {
  static const char* const kStates[] = {"idle",      "planning", "controlling", "recovering",
                                        "succeeded", "aborted",  "stopped",     "rejected"};
  return st < 8 ? kStates[st] : "unknown";
}

}  // namespace

int run_fleet(const ScenarioOptions& o, const StackFiles& files) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_s();
  if (o.realtime) {
    throw Error(files.world_path + ": a world with robots: runs in lockstep only (--realtime "
                "drives one robot)");
  }
  if (o.kidnap) throw Error("--kidnap: not for a world with robots:");
  const sim::World& world = files.world;
  const bool dds = o.dds.value_or(false);
  const fs::path out_dir = o.out_dir.empty() ? fs::path("veer_runs") / world.name : fs::path(o.out_dir);
  fs::create_directories(out_dir);
  if (dds) {
    DeliveryStats::instance().enable();
    set_fastdds_intraprocess(false);
  }

  auto make_context = [dds] { return sim_time_context(dds); };
  const Memory before = process_memory();

  // The simulator, alone in its container.
  auto sim_context = make_context();
  Container sim_container(sim_context);
  veer_sim::Simulator* simulator = nullptr;
  const auto components = stack_components(files);
  for (const auto& c : components) {
    if (c.plugin != kSimulatorClass) continue;
    if (simulator != nullptr) throw ConfigError(c.file, c.line, "plugin", "a second simulator");
    simulator = dynamic_cast<veer_sim::Simulator*>(
        &sim_container.load(scenario_spec(c, files, {true, o.seed, nullptr})));
  }
  if (simulator == nullptr) {
    throw ConfigError(files.stack, 0, "", "the stack has no veer_sim::Simulator component");
  }
  sim_container.check_wildcard_parameters();
  const Memory after_sim = process_memory();

  // Each robot's stack: the other components, in its namespace.
  NodeOptions nopts;
  nopts.name = "scenario_runner";
  nopts.parameter_services = false;
  Node runner(sim_context, nopts);
  std::vector<Stack> stacks(world.robots.size());
  for (size_t i = 0; i < stacks.size(); ++i) {
    const sim::RobotEntry& robot = world.robots[i];
    Stack& st = stacks[i];
    const int64_t rss0 = process_memory().rss_kb;
    st.context = dds ? make_context() : sim_context;
    st.container = std::make_unique<Container>(st.context);
    for (const auto& c : components) {
      if (c.plugin == kSimulatorClass) continue;
      st.container->load(scenario_spec(c, files, {true, o.seed, &robot}));
    }
    st.load_rss_kb = process_memory().rss_kb - rss0;
    const std::string ns = "/" + robot.name;
    st.tf = std::make_unique<TransformBuffer>();
    st.listener = std::make_unique<TransformListener>(runner, *st.tf, ns + "/tf", ns + "/tf_static");
    st.recorder = std::make_unique<TrajectoryRecorder>(*simulator, i, *st.tf, o.record_hz);
    st.goal_pub = runner.create_publisher<geometry_msgs::msg::PoseStamped>(
        ns + "/goal_pose", qos::default_profile());
    auto* slot = &st.nav_status;
    st.nav_sub = runner.create_subscription<veer_msgs::msg::NavigationStatus>(
        ns + "/navigation/status", qos::default_profile(),
        [slot](const veer_msgs::msg::NavigationStatus& m) { *slot = m; });
  }
  const Memory loaded = process_memory();

  // Every executor until none has work and, over DDS, nothing is in flight.
  DeliveryStats& stats = DeliveryStats::instance();
  uint64_t barrier_timeouts = 0;
  double sim_cpu_s = 0.0;       // the simulator's steps (and, over DDS, its executor)
  double shared_exec_s = 0.0;   // without DDS: the one executor of every stack and the sim
  auto settle = [&] {
    const auto deadline = std::chrono::steady_clock::now() + kBarrierTimeout;
    for (;;) {
      const uint64_t seen = dds ? stats.arrivals() : 0;
      size_t ran = 0;
      {
        const double t0 = thread_cpu_s();
        ran += sim_context->executor().spin_until_idle();
        (dds ? sim_cpu_s : shared_exec_s) += thread_cpu_s() - t0;
      }
      if (dds) {
        for (auto& st : stacks) {
          const double t0 = thread_cpu_s();
          ran += st.context->executor().spin_until_idle();
          st.cpu_s += thread_cpu_s() - t0;
        }
      }
      if (ran > 0) continue;
      if (!dds || stats.in_flight() == 0) return;
      if (std::chrono::steady_clock::now() > deadline) {
        ++barrier_timeouts;
        return;
      }
      stats.wait_for_arrival(seen, std::chrono::milliseconds(10));
    }
  };

  if (dds) {
    const auto deadline = std::chrono::steady_clock::now() + kDiscoveryTimeout;
    while (!stats.discovery_complete()) {
      if (std::chrono::steady_clock::now() > deadline) {
        throw Error("the " + std::to_string(stacks.size() + 1) +
                    " participants of the fleet did not discover each other within " +
                    std::to_string(kDiscoveryTimeout.count()) + " s");
      }
      settle();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  settle();
  for (size_t i = 0; i < stacks.size(); ++i) {
    stacks[i].goal_pub->publish(goal_message(world.robots[i].goal, simulator->map_frame()));
  }
  settle();
  for (auto& st : stacks) st.recorder->record_if_due();

  const double cpu_run_start = process_cpu_s();
  const double thread_run_start = thread_cpu_s();
  for (;;) {
    const double t0 = thread_cpu_s();
    const bool running = simulator->step();
    sim_cpu_s += thread_cpu_s() - t0;
    const Time now{simulator->time_ns()};
    if (dds) {
      for (auto& st : stacks) st.context->time_source()->set_sim_time(now);
    }
    settle();
    for (auto& st : stacks) st.recorder->record_if_due();
    if (!running) break;
  }
  const double run_cpu_s = process_cpu_s() - cpu_run_start;
  const double runner_thread_s = thread_cpu_s() - thread_run_start;
  for (auto& st : stacks) st.recorder->finish();
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const Memory end = process_memory();

  // The results: one per robot, and the whole.
  json overall;
  json robots = json::array();
  bool all_succeeded = true;
  for (size_t i = 0; i < stacks.size(); ++i) {
    const sim::Simulation& s = simulator->simulation(i);
    const sim::World robot_world = world.for_robot(i);
    json r = outcome_json(s, robot_world);
    r["name"] = world.robots[i].name;
    r["namespace"] = "/" + world.robots[i].name;
    r["world"] = files.world_path;
    r["world_name"] = world.name;
    r["robot_profile"] = world.robot_profile;
    r["seed"] = s.config().seed;
    r["estimated_pose"] =
        stacks[i].recorder->estimate_from_tf() ? "tf map -> base_link" : "odometry from the start";
    localization_json(stacks[i].recorder->rows(), std::nullopt, r);
    const auto& nav = stacks[i].nav_status;
    r["navigation"] = nav ? json{{"state", nav_state(nav->state())},
                                 {"reason", nav->reason()},
                                 {"recoveries", nav->recoveries()},
                                 {"distance_remaining_m", nav->distance_remaining()}}
                          : json(nullptr);
    r["cpu_s"] = dds ? json(stacks[i].cpu_s) : json(nullptr);
    r["load_rss_kb"] = stacks[i].load_rss_kb;
    const fs::path dir = out_dir / world.robots[i].name;
    fs::create_directories(dir);
    write_text((dir / "result.json").string(), r.dump(2) + "\n");
    write_text((dir / "trajectory.csv").string(), trajectory_csv(stacks[i].recorder->rows()));
    write_text((dir / "world.json").string(), world_json(s, s.time()).dump() + "\n");
    all_succeeded = all_succeeded && s.outcome() == sim::Outcome::Succeeded;
    robots.push_back({{"name", r["name"]},
                      {"outcome", r["outcome"]},
                      {"reason", r["reason"]},
                      {"time_to_goal_s", r["time_to_goal_s"]},
                      {"path_length_m", r["path_length_m"]},
                      {"min_clearance_m", r["min_clearance_m"]},
                      {"cpu_s", r["cpu_s"]},
                      {"load_rss_kb", r["load_rss_kb"]}});
  }
  uint64_t lost_reliable = 0;
  json delivery = json::array();
  if (dds) {
    for (const auto& c : stats.per_topic()) {
      const uint64_t lost = c.written > c.taken ? c.written - c.taken : 0;
      if (c.reliable) lost_reliable += lost + c.failed_writes;
      delivery.push_back({{"topic", c.topic},
                          {"reliable", c.reliable},
                          {"written", c.written},
                          {"taken", c.taken},
                          {"lost", lost},
                          {"failed_writes", c.failed_writes}});
    }
  }
  const size_t n = stacks.size();
  overall["outcome"] = all_succeeded ? "succeeded" : "failed";
  overall["robots"] = robots;
  overall["succeeded"] = std::count_if(robots.begin(), robots.end(), [](const json& r) {
    return r["outcome"] == "succeeded";
  });
  overall["world"] = files.world_path;
  overall["world_name"] = world.name;
  overall["stack"] = files.stack;
  overall["parameter_files"] = files.param_files;
  overall["mode"] = "lockstep";
  overall["transport"] = dds ? "dds (one participant per robot, UDPv4 loopback)" : "in-process";
  overall["sim_time_s"] = simulator->time_ns() * 1e-9;
  overall["wall_time_s"] = wall_s;
  overall["delivery"] = delivery;
  overall["lost_reliable_samples"] = dds ? json(lost_reliable) : json(nullptr);
  overall["barrier_timeouts"] = barrier_timeouts;
  const double dds_threads_s = run_cpu_s - runner_thread_s;
  overall["resources"] = {
      {"process_cpu_s", process_cpu_s() - cpu_start},
      {"run_cpu_s", run_cpu_s},
      {"simulator_cpu_s", sim_cpu_s},
      {"stacks_cpu_s", dds ? json(runner_thread_s - sim_cpu_s) : json(nullptr)},
      {"shared_executor_cpu_s", dds ? json(nullptr) : json(shared_exec_s)},
      {"other_threads_cpu_s", dds_threads_s},
      {"cpu_s_per_robot", dds ? json((run_cpu_s - sim_cpu_s) / static_cast<double>(n)) : json(nullptr)},
      {"rss_kb_before", before.rss_kb},
      {"rss_kb_simulator_loaded", after_sim.rss_kb},
      {"rss_kb_loaded", loaded.rss_kb},
      {"rss_kb_end", end.rss_kb},
      {"hwm_kb_end", end.hwm_kb},
      {"rss_kb_per_robot_loaded", (loaded.rss_kb - after_sim.rss_kb) / static_cast<int64_t>(n)},
      {"rss_kb_per_robot_end", (end.rss_kb - after_sim.rss_kb) / static_cast<int64_t>(n)}};
  write_text((out_dir / "result.json").string(), overall.dump(2) + "\n");
  if (!o.quiet) {
    std::cerr << "veer scenario: " << world.name << ": " << overall["succeeded"].get<int>() << " of "
              << n << " robots reached their goals at " << simulator->time_ns() * 1e-9
              << " s sim time (" << wall_s << " s wall)";
    if (dds) std::cerr << "; reliable samples lost: " << lost_reliable;
    std::cerr << std::endl;
  }
  return all_succeeded && lost_reliable == 0 ? 0 : 3;
}

}  // namespace veer::cli
