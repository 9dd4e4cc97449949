// veer: the command-line entry point of the Veer navigation stack.
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "veer: a ROS 2-compatible navigation stack on Fast DDS.\n"
      "Run components (veer run, veer launch), look at the system (veer topic, node, param),\n"
      "drive worlds to an outcome (veer scenario), and measure it (veer bench)."};
  app.require_subcommand(1);
  int rc = 0;
  veer::cli::add_launch_commands(app, rc);
  veer::cli::add_run_command(app, rc);
  veer::cli::add_topic_commands(app, rc);
  veer::cli::add_node_commands(app, rc);
  veer::cli::add_param_commands(app, rc);
  veer::cli::add_scenario_commands(app, rc);
  veer::cli::add_costmap_commands(app, rc);
  veer::cli::add_nav_commands(app, rc);
  veer::cli::add_map_commands(app, rc);
  veer::cli::add_security_commands(app, rc);
  veer::cli::add_bench_commands(app, rc);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    return veer::cli::fail(e.what());
  }
  return rc;
}
