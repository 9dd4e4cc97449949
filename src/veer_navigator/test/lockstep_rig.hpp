// What the component tests of this package share: a context on sim time (from 1 s) with a
// container, and loading a component that is linked into the test.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "veer_runtime/component_loader.hpp"
#include "veer_runtime/container.hpp"

namespace veer_navigator_test {

/// A context on sim time at 1 s (DDS off unless `dds`: then from the environment).
inline std::shared_ptr<veer::Context> sim_time_context(bool dds = false) {
  veer::ContextOptions o = dds ? veer::ContextOptions::from_environment() : veer::ContextOptions{};
  o.dds_enabled = dds;
  auto context = veer::Context::create(o);
  context->time_source()->set_active(true);
  context->time_source()->set_sim_time(veer::Time::from_seconds(1.0));
  return context;
}

/// Loads `plugin` (registered already: linked into the test) as node `name` with the
/// parameter overrides `args` (NAME:=VALUE).
inline void load_linked(veer::Container& container, const std::string& plugin,
                        const std::string& name, const std::vector<std::string>& args) {
  veer::ComponentSpec spec;
  spec.package = "";
  spec.plugin = plugin;
  spec.name = name;
  spec.parameters = veer::parse_command_line_overrides(args);
  container.load(spec);
}

}  // namespace veer_navigator_test
