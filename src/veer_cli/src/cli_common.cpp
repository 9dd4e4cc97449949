#include "cli_common.hpp"

#include <filesystem>

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <iostream>
#include <set>
#include <thread>

#include "veer_runtime/component_loader.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/graph.hpp"

namespace veer::cli {

CliSession CliSession::create(bool parameter_services) {
  CliSession s;
  s.context = Context::create();
  NodeOptions o;
  o.name = "_veer_cli_" + std::to_string(::getpid());
  o.parameter_services = parameter_services;
  s.node = std::make_unique<Node>(s.context, o);
  return s;
}

void CliSession::settle(double seconds) const {
  // Discovery has no end marker: wait until what is known stops changing for a while (at
  // least 1 s in all, the time Fast DDS's first announcements take), or `seconds` pass.
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const auto deadline =
      start + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(seconds));
  auto signature = [&] {
    return context->graph().endpoints().size() * 1000 + context->graph().nodes().size();
  };
  std::size_t last = signature();
  auto stable_since = clock::now();
  while (clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const std::size_t now = signature();
    if (now != last) {
      last = now;
      stable_since = clock::now();
    } else if (clock::now() - stable_since > std::chrono::milliseconds(500) &&
               clock::now() - start > std::chrono::milliseconds(1000)) {
      return;
    }
  }
}

int fail(const std::string& msg) {
  std::cerr << "veer: error: " << msg << std::endl;
  return 1;
}

std::string discover_topic_type(const CliSession& s, const std::string& topic, double timeout_s) {
  const std::string dds = names::topic_to_dds(topic);
  std::set<std::string> types;
  auto collect = [&] {
    types.clear();
    for (const auto& e : s.context->graph().endpoints()) {
      if (e.dds_topic == dds && e.is_writer) types.insert(e.dds_type);
    }
    return !types.empty();
  };
  s.context->graph().wait_for(collect,
                              std::chrono::milliseconds(static_cast<int64_t>(timeout_s * 1000)));
  collect();
  if (types.empty()) {
    throw Error("no publisher of topic '" + topic + "' found within " +
                std::to_string(timeout_s).substr(0, 4) + " s; give the type: TOPIC TYPE");
  }
  if (types.size() > 1) {
    std::string list;
    for (const auto& t : types) list += (list.empty() ? "" : ", ") + names::dds_to_ros_type(t);
    throw Error("topic '" + topic + "' has more than one type (" + list + "); give the type");
  }
  return names::dds_to_ros_type(*types.begin());
}

std::string find_package_share(const std::string& package) {
  ComponentLoader loader;
  for (const auto& prefix : loader.prefixes()) {
    const std::filesystem::path p = std::filesystem::path(prefix) / "share" / package;
    if (std::filesystem::is_directory(p)) return p.string();
  }
  throw Error("package '" + package + "' not found (is the workspace sourced?)");
}

ComponentSpec to_spec(const ComponentDescription& c) {
  ComponentSpec s;
  s.package = c.package;
  s.plugin = c.plugin;
  s.name = c.name;
  s.ns = c.ns.empty() ? "/" : c.ns;
  s.parameter_files = c.parameter_files;
  for (std::size_t i = 0; i < c.parameters.size(); ++i) {
    const auto& p = c.parameters[i];
    const int line = i < c.parameter_lines.size() ? c.parameter_lines[i] : c.line;
    s.parameters[p.name] = ParameterOverride{p.value, c.file, line, p.name, false, ""};
  }
  for (const auto& r : c.remaps) s.remaps.push_back(names::Remap{r.from, r.to});
  return s;
}

void exec_installed(const std::string& relative, std::vector<std::string> args,
                    const std::string& hint) {
  std::filesystem::path path;
  const ComponentLoader loader;
  for (const auto& prefix : loader.prefixes()) {
    const auto candidate = std::filesystem::path(prefix) / relative;
    if (std::filesystem::exists(candidate)) {
      path = candidate;
      break;
    }
  }
  const std::string program = std::filesystem::path(relative).filename().string();
  if (path.empty()) {
    throw Error(program + " is not installed in any prefix (is the workspace sourced?" +
                (hint.empty() ? "" : " " + hint) + ")");
  }
  args.insert(args.begin(), path.string());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(path.c_str(), argv.data());
  throw Error("cannot run " + path.string() + ": " + std::strerror(errno));
}

}  // namespace veer::cli
