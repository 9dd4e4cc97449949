// What the component tests of this package share: a context on sim time (from 1 s), loading a
// component that is linked into the test, and the costmaps' grid.
#pragma once

#include <chrono>
#include <functional>
#include <future>
#include <memory>
#include <string>
#include <vector>

#include "lifecycle_msgs/srv/change_state.hpp"

#include "veer_core/grid_geometry.hpp"
#include "veer_runtime/component_loader.hpp"
#include "veer_runtime/container.hpp"
#include "veer_runtime/node.hpp"
#include "veer_runtime/testing.hpp"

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

/// Asks `node`'s ~/change_state for `transition` (lifecycle_msgs/msg/Transition's id) from a
/// client in a context of its own (the lifecycle services need DDS), calling `advance` (the
/// rig's sim time and executor) until the answer comes; returns its `success`, or false
/// without an answer.
inline bool change_state(const std::string& node, uint8_t transition,
                         const std::function<void()>& advance) {
  auto other = veer::Context::create();
  veer::Node cli(other, veer::testing::node_options("cli"));
  auto change = cli.create_client<lifecycle_msgs::srv::ChangeState>(node + "/change_state");
  if (!change->wait_for_service(std::chrono::seconds(20))) return false;
  lifecycle_msgs::srv::ChangeState_Request request;
  request.transition().id(transition);
  auto answer = change->async_send_request(request);
  for (int i = 0; i < 2000 && answer.wait_for(std::chrono::milliseconds(0)) != std::future_status::ready;
       ++i) {
    advance();
  }
  if (answer.wait_for(std::chrono::seconds(5)) != std::future_status::ready) return false;
  return answer.get().success();
}

/// The tests' costmaps: 10 m x 10 m of 0.1 m cells around the origin.
inline veer::core::GridGeometry ten_metre_grid() {
  veer::core::GridGeometry g;
  g.size_x = g.size_y = 100;
  g.resolution = 0.1;
  g.origin = {-5.0, -5.0};
  return g;
}

}  // namespace veer_navigator_test
