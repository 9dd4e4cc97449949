// veer: the command-line entry point of the Veer navigation stack.
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"

namespace {

// glibc's libm picks its sin, cos, exp, log, pow and atan2 by the processor at run time: with
// FMA and AVX2 it runs other code, whose results differ from the plain SSE2 code's in the last
// bit for some arguments. So the same lockstep run would give other bytes on a machine with
// FMA than on one without. A scenario run therefore starts itself again with the FMA and
// AVX2 paths of libm switched off (the glibc.cpu.hwcaps tunable), the code every x86-64
// processor runs alike: the same world, parameters and seed give the same trajectory bytes
// on any x86-64 machine.
constexpr const char* kPortableMath = "glibc.cpu.hwcaps=-AVX2,-FMA,-FMA4";
constexpr const char* kPortableMathSet = "VEER_PORTABLE_MATH";

void run_with_portable_math(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "scenario") != 0 || std::getenv(kPortableMathSet) != nullptr) {
    return;
  }
  const char* old = std::getenv("GLIBC_TUNABLES");
  const std::string tunables = old && *old ? std::string(old) + ":" + kPortableMath : kPortableMath;
  ::setenv("GLIBC_TUNABLES", tunables.c_str(), 1);
  ::setenv(kPortableMathSet, "1", 1);
  ::execv("/proc/self/exe", argv);
  // Could not start again: run as we are (the bytes may then differ across machines).
  std::cerr << "veer: warning: could not restart with portable libm paths: " << std::strerror(errno)
            << std::endl;
}

}  // namespace

int main(int argc, char** argv) {
  run_with_portable_math(argc, argv);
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
  veer::cli::add_action_commands(app, rc);
  veer::cli::add_bag_commands(app, rc);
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
