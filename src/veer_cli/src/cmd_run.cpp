// veer run PACKAGE COMPONENT: one component alone in its own process.
#include <cctype>
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "veer_runtime/container.hpp"
#include "veer_runtime/error.hpp"

namespace veer::cli {

/// "veer_demo::Talker" -> "talker", "veer_dwa::DwaController" -> "dwa_controller".
std::string default_node_name(const std::string& class_name) {
  const auto pos = class_name.rfind("::");
  const std::string base = pos == std::string::npos ? class_name : class_name.substr(pos + 2);
  std::string out;
  for (std::size_t i = 0; i < base.size(); ++i) {
    const char c = base[i];
    if (std::isupper(static_cast<unsigned char>(c))) {
      if (i > 0 && !std::isupper(static_cast<unsigned char>(base[i - 1]))) out += '_';
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else {
      out += c;
    }
  }
  return out;
}

void add_run_command(CLI::App& root, int& rc) {
  static ComponentSpec spec;
  static std::vector<std::string> remaps, params;
  auto* run = root.add_subcommand("run", "Run one component in its own process.");
  run->add_option("package", spec.package, "Package holding the component, e.g. veer_runtime.")
      ->required();
  run->add_option("component", spec.plugin, "Component class, e.g. veer_demo::Talker.")->required();
  run->add_option("--params", spec.parameter_files, "Parameter file(s) in ROS 2 YAML form.");
  run->add_option("-p,--param", params, "Parameter override NAME:=VALUE (repeatable).");
  run->add_option("-r,--remap", remaps, "Remapping FROM:=TO (repeatable).");
  run->add_option("--name", spec.name, "Node name (default: the class name in snake case).");
  run->add_option("--ns", spec.ns, "Node namespace.")->capture_default_str();
  run->callback([&] {
    if (spec.name.empty()) spec.name = default_node_name(spec.plugin);
    for (const auto& r : remaps) spec.remaps.push_back(names::parse_remap(r));
    spec.parameters = parse_command_line_overrides(params);
    auto context = Context::create();
    Container container(context);
    container.load(spec);
    container.check_wildcard_parameters();
    container.spin();
    rc = 0;
  });
}

}  // namespace veer::cli
