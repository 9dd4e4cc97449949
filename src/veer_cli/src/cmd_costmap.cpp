// veer costmap clear [NODE ...]: forget every obstacle the costmaps have seen, through Nav2's
// service (nav2_msgs/srv/ClearEntireCostmap at /<node>/clear_entirely_<node name>).
#include <iostream>
#include <nav2_msgs/srv/clear_entire_costmap.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "veer_runtime/error.hpp"

namespace veer::cli {

void add_costmap_commands(CLI::App& root, int& rc) {
  auto* costmap = root.add_subcommand("costmap", "Act on running costmaps.");
  costmap->require_subcommand(1);
  static std::vector<std::string> nodes;
  static double timeout_s = 5.0;
  auto* clear = costmap->add_subcommand(
      "clear", "Clear every obstacle layer (the static map stays), as Nav2's clear_costmaps.");
  clear->add_option("nodes", nodes,
                    "Costmap nodes (default: /global_costmap and /local_costmap, those running).");
  clear->add_option("--timeout", timeout_s, "Longest wait for each service, in seconds.")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 600.0));
  clear->callback([&] {
    const bool defaults = nodes.empty();
    if (defaults) nodes = {"/global_costmap", "/local_costmap"};
    auto s = CliSession::create();
    const auto timeout = std::chrono::milliseconds(static_cast<int64_t>(timeout_s * 1000));
    int cleared = 0;
    std::string missing;
    for (std::string node : nodes) {
      if (node.empty() || node[0] != '/') node = "/" + node;
      const std::string base = node.substr(node.rfind('/') + 1);
      const std::string service = node + "/clear_entirely_" + base;
      auto client = s.node->create_client<nav2_msgs::srv::ClearEntireCostmap>(service);
      if (!client->wait_for_service(defaults ? std::min(timeout, std::chrono::milliseconds(3000))
                                             : timeout)) {
        missing += (missing.empty() ? "" : ", ") + service;
        continue;
      }
      client->call(nav2_msgs::srv::ClearEntireCostmap::Request{}, timeout);
      std::cout << "cleared " << node << std::endl;
      ++cleared;
    }
    if (cleared == 0 || (!defaults && !missing.empty())) {
      throw Error("no costmap answered (" + missing + " not available)");
    }
    rc = 0;
  });
}

}  // namespace veer::cli
