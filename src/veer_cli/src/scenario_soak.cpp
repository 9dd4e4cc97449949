// veer scenario soak: one robot, goal after goal, in lockstep, with the process's resident
// memory sampled: does anything grow over a thousand goals?
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

#include <veer_msgs/msg/navigation_status.hpp>

#include "scenario.hpp"
#include "scenario_stack.hpp"
#include "veer_runtime/error.hpp"

namespace veer::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

}  // namespace

int run_soak(const SoakOptions& o) {
  const auto wall_start = std::chrono::steady_clock::now();
  auto wall_now = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  if (o.goals < 1) throw Error("--goals: must be at least 1");
  if (o.sample_every < 1) throw Error("--sample-every: must be at least 1");
  if (o.warmup < 0 || o.warmup >= o.goals) {
    throw Error("--warmup: must lie in [0, --goals) (got " + std::to_string(o.warmup) + ")");
  }
  const StackFiles files = stack_files(o.world, o.params, o.stack);
  const sim::World& world = files.world;
  if (!world.robots.empty()) {
    throw Error(files.world_path + ": a soak drives one robot; this world has robots:");
  }
  const fs::path out_dir =
      o.out_dir.empty() ? fs::path("veer_runs") / (world.name + "_soak") : fs::path(o.out_dir);
  fs::create_directories(out_dir);

  auto context = sim_time_context(false);
  Container container(context);
  veer_sim::Simulator* simulator = &load_stack(files, container, {true, o.seed, nullptr});
  const sim::Simulation& s = simulator->simulation();

  NodeOptions nopts;
  nopts.name = "scenario_soak";
  nopts.parameter_services = false;
  Node node(context, nopts);
  auto goal_pub = node.create_publisher<geometry_msgs::msg::PoseStamped>("/goal_pose",
                                                                         qos::default_profile());
  Executor& executor = context->executor();
  executor.spin_until_idle();

  // The goals alternate between the world's goal and its start (any heading at the start).
  sim::Goal there = world.goal;
  sim::Goal back;
  back.x = world.start.x;
  back.y = world.start.y;
  back.xy_tolerance = world.goal.xy_tolerance;

  json samples = json::array();
  json goals = json::array();
  std::map<std::string, int> outcomes;
  int succeeded = 0;
  int done = 0;
  int collisions = 0;
  // soak.json, rewritten at every sample so that a long soak shows where it is.
  auto write = [&](bool finished) -> bool {
    // Growth after the warm-up: the largest VmRSS from the warm-up sample on, against it.
    int64_t reference = 0, peak_after = 0;
    for (const auto& m : samples) {
      if (m["goal"].get<int>() < o.warmup) continue;
      const int64_t rss = m["vmrss_kb"].get<int64_t>();
      if (reference == 0) reference = rss;
      peak_after = std::max(peak_after, rss);
    }
    const double growth_mib = static_cast<double>(peak_after - reference) / 1024.0;
    const bool memory_ok = growth_mib <= o.rss_tolerance_mib;
    json result;
    result["finished"] = finished;
    result["world"] = files.world_path;
    result["world_name"] = world.name;
    result["stack"] = files.stack;
    result["parameter_files"] = files.param_files;
    result["mode"] = "lockstep";
    result["goals_requested"] = o.goals;
    result["goals_run"] = done;
    result["goals_succeeded"] = succeeded;
    result["collisions"] = collisions;
    result["outcomes"] = outcomes;
    result["sim_time_s"] = s.time();
    result["wall_time_s"] = wall_now();
    result["cpu_s"] = process_cpu_s();
    result["memory"] = samples;
    result["warmup_goals"] = o.warmup;
    result["rss_reference_kb"] = reference;
    result["rss_peak_after_warmup_kb"] = peak_after;
    result["rss_growth_mib"] = growth_mib;
    result["rss_tolerance_mib"] = o.rss_tolerance_mib;
    result["memory_ok"] = memory_ok;
    result["goals"] = goals;
    write_text((out_dir / "soak.json").string(), result.dump(2) + "\n");
    if (finished && !o.quiet) {
      std::cerr << "veer scenario soak: " << world.name << ": " << succeeded << " of " << done
                << " goals reached in " << s.time() << " s sim time (" << wall_now()
                << " s wall); VmRSS grew " << growth_mib << " MiB after goal " << o.warmup
                << " (tolerance " << o.rss_tolerance_mib << " MiB)" << std::endl;
    }
    return memory_ok;
  };
  auto sample = [&](int goal) {
    const Memory m = process_memory();
    samples.push_back({{"goal", goal},
                       {"sim_time_s", s.time()},
                       {"wall_time_s", wall_now()},
                       {"vmrss_kb", m.rss_kb},
                       {"vmhwm_kb", m.hwm_kb}});
    if (!o.quiet) {
      std::cerr << "veer scenario soak: goal " << goal << "/" << o.goals << ": VmRSS " << m.rss_kb
                << " kB, VmHWM " << m.hwm_kb << " kB" << std::endl;
    }
    write(false);
  };
  sample(0);


  bool from_start = true;  // Where the robot is: at the start, or at the world's goal.
  for (int g = 1; g <= o.goals; ++g) {
    // To the other end from where the robot is.
    const sim::Goal& goal = from_start ? there : back;
    std::string why;
    if (g > 1 && !simulator->set_goal(0, goal, world.time_limit_s, &why)) {
      throw Error("goal " + std::to_string(g) + ": the simulator refused it: " + why);
    }
    const double t0 = s.time();
    const double w0 = wall_now();
    goal_pub->publish(goal_message(goal, simulator->map_frame()));
    executor.spin_until_idle();
    while (simulator->step()) executor.spin_until_idle();
    executor.spin_until_idle();
    const std::string outcome = sim::to_string(s.outcome());
    ++outcomes[outcome];
    if (s.outcome() == sim::Outcome::Succeeded) {
      ++succeeded;
      from_start = !from_start;
    }
    goals.push_back({{"goal", g},
                     {"x", goal.x},
                     {"y", goal.y},
                     {"outcome", outcome},
                     {"reason", s.outcome_reason()},
                     {"time_s", s.time() - t0},
                     {"wall_time_s", wall_now() - w0}});
    done = g;
    if (s.outcome() == sim::Outcome::Collided) {
      // Picked up and set down at the start, as a person would; the soak goes on.
      ++collisions;
      if (!simulator->recover(0, world.start, &why)) {
        throw Error("goal " + std::to_string(g) + ": cannot set the robot down at the start: " + why);
      }
      from_start = true;
    }
    if (g % o.sample_every == 0 || g == o.warmup) sample(g);
  }
  if (samples.back()["goal"] != done) sample(done);

  return write(true) ? 0 : 3;
}

}  // namespace veer::cli
