// Shared pieces of the veer subcommands.
#pragma once

#include <memory>
#include <string>

#include "veer_runtime/container.hpp"
#include "veer_runtime/context.hpp"
#include "veer_runtime/launch_description.hpp"
#include "veer_runtime/node.hpp"

namespace veer::cli {

/// A context and a hidden node ("_veer_cli_<pid>") for commands that look at the graph.
struct CliSession {
  std::shared_ptr<Context> context;
  std::unique_ptr<Node> node;
  /// Creates both; throws veer::Error (e.g. on a bad ROS_DOMAIN_ID).
  static CliSession create(bool parameter_services = false);
  /// Waits a little for discovery so that the graph is complete enough to read.
  void settle(double seconds) const;
};

/// "veer: error: <msg>" on stderr; returns the exit status 1.
int fail(const std::string& msg);

/// Finds the type of `topic` (fully qualified) in the graph, waiting up to `timeout_s`;
/// throws veer::Error when none or several types are seen.
std::string discover_topic_type(const CliSession& s, const std::string& topic, double timeout_s);

/// The share folder of an installed package (for $(find-pkg-share PKG)); throws veer::Error
/// naming the package when no prefix has it.
std::string find_package_share(const std::string& package);

/// Replaces this process with the program at `relative` (e.g. "bin/veer_dwa_bench" or
/// "lib/veer_slam/veer_slam_replay") in the first install prefix that has it, passing `args`;
/// throws veer::Error naming the program (and `hint`) when no prefix has it.
[[noreturn]] void exec_installed(const std::string& relative, std::vector<std::string> args,
                                 const std::string& hint = "");

/// What the container loads for one component of a launch file.
ComponentSpec to_spec(const ComponentDescription& c);

}  // namespace veer::cli
