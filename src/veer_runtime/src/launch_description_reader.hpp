// Private part of the launch loader: reads one launch file, and its includes, in order.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "veer_runtime/launch_description.hpp"

namespace veer::detail {

using FindPackageShare = std::function<std::string(const std::string&)>;

/// Where the argument values of a launch file come from, for errors about them.
struct ArgumentSource {
  std::string file;  ///< "<command line>", or the including file.
  int line;          ///< 0, or the line of the `include`.
  bool from_include;
};

/// Reads one launch file: runs its actions in order and appends the processes they declare.
class LaunchFileReader {
 public:
  /// 'include_chain' holds the canonical paths of the files that include this one, outermost
  /// first; 'environment' is the `set_env` state inherited from them.
  LaunchFileReader(std::string file, const std::map<std::string, std::string>& arg_values,
                   ArgumentSource arg_source, std::map<std::string, std::string> environment,
                   const FindPackageShare& find_package_share,
                   std::vector<std::string> include_chain);

  /// Runs the file; its processes and those of its includes go to 'processes'.
  void read(std::vector<ProcessDescription>& processes);

  const std::vector<LaunchArgument>& arguments() const { return arguments_; }
  const std::map<std::string, std::string>& environment() const { return environment_; }

 private:
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key,
                         const std::string& reason) const;
  void check_keys(const YAML::Node& map, const std::string& action,
                  const std::set<std::string>& allowed, const std::vector<std::string>& required,
                  const YAML::Node& action_key) const;
  YAML::Node map_of(const YAML::Node& node, const std::string& what) const;
  YAML::Node sequence_of(const YAML::Node& map, const std::string& key) const;
  std::string text(const YAML::Node& map, const std::string& key) const;
  /// Like 'text', but an empty result is an error.
  std::string nonempty_text(const YAML::Node& map, const std::string& key) const;
  std::string text_or(const YAML::Node& map, const std::string& key,
                      const std::string& fallback) const;
  std::string substituted(const YAML::Node& scalar, const std::string& key) const;
  ParameterValue inline_value(const YAML::Node& value, const std::string& name) const;

  void check_given_arguments(const YAML::Node& actions) const;
  void run(const std::string& action, const YAML::Node& key, const YAML::Node& body,
           std::vector<ProcessDescription>& processes);
  void run_arg(const YAML::Node& key, const YAML::Node& body);
  void run_let(const YAML::Node& key, const YAML::Node& body);
  void run_set_env(const YAML::Node& key, const YAML::Node& body);
  ProcessDescription run_node(const YAML::Node& key, const YAML::Node& body) const;
  ProcessDescription run_container(const YAML::Node& key, const YAML::Node& body) const;
  ProcessDescription run_executable(const YAML::Node& key, const YAML::Node& body) const;
  void run_include(const YAML::Node& key, const YAML::Node& body,
                   std::vector<ProcessDescription>& processes) const;

  ComponentDescription read_component(const YAML::Node& body, const std::string& action,
                                      const YAML::Node& at) const;
  void read_parameters(const YAML::Node& body, ComponentDescription& component) const;
  std::vector<RemapRule> read_remaps(const YAML::Node& body) const;
  std::map<std::string, std::string> read_process_env(const YAML::Node& body) const;
  ProcessDescription process_at(ProcessKind kind, const YAML::Node& key) const;

  const std::string file_;
  const std::map<std::string, std::string>& arg_values_;
  const ArgumentSource arg_source_;
  std::map<std::string, std::string> environment_;
  const FindPackageShare& find_package_share_;
  const std::vector<std::string> include_chain_;
  std::string dirname_{};
  std::map<std::string, std::string> variables_{};
  std::vector<LaunchArgument> arguments_{};
};

}  // namespace veer::detail
