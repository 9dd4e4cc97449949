// veer node list: the nodes that ros_discovery_info announces (as ros2 node list).
#include <algorithm>
#include <iostream>
#include <set>

#include "cli_common.hpp"
#include "commands.hpp"
#include "veer_runtime/graph.hpp"

namespace veer::cli {

void add_node_commands(CLI::App& root, int& rc) {
  auto* node = root.add_subcommand("node", "Inspect nodes (as ros2 node does).");
  node->require_subcommand(1);
  static bool all = false;
  static double wait_s = 3.0;
  auto* list = node->add_subcommand("list", "List the nodes on the network.");
  list->add_flag("-a,--all", all, "Show hidden nodes (names starting with '_') too.");
  list->add_option("--wait", wait_s, "Longest wait for discovery, in seconds.")
      ->capture_default_str();
  list->callback([&] {
    auto s = CliSession::create();
    s.settle(wait_s);
    std::set<std::string> names;
    for (const auto& n : s.context->graph().nodes()) {
      if (!all && !n.name.empty() && n.name[0] == '_') continue;
      names.insert(n.fqn());
    }
    for (const auto& n : names) std::cout << n << "\n";
    rc = 0;
  });
}

}  // namespace veer::cli
