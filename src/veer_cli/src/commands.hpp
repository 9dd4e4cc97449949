// Each veer subcommand adds itself to the root app; its callback sets `rc` to the exit status.
#pragma once

#include <CLI/CLI.hpp>

namespace veer::cli {

void add_topic_commands(CLI::App& root, int& rc);
void add_node_commands(CLI::App& root, int& rc);
void add_param_commands(CLI::App& root, int& rc);
void add_run_command(CLI::App& root, int& rc);
void add_launch_commands(CLI::App& root, int& rc);
void add_bench_commands(CLI::App& root, int& rc);
void add_scenario_commands(CLI::App& root, int& rc);
void add_costmap_commands(CLI::App& root, int& rc);
void add_nav_commands(CLI::App& root, int& rc);
void add_map_commands(CLI::App& root, int& rc);
void add_security_commands(CLI::App& root, int& rc);
void add_action_commands(CLI::App& root, int& rc);
void add_bag_commands(CLI::App& root, int& rc);
// `veer bench bridge`, under the bench command.
void add_bench_bridge_command(CLI::App& bench, int& rc);

}  // namespace veer::cli
