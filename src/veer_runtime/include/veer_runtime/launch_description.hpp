// Launch files in the shape of ROS 2 YAML launch files, resolved to processes and components.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "veer_runtime/parameter_file.hpp"
#include "veer_runtime/parameters.hpp"

namespace veer {

/// An `arg` action: a value the launch file takes from the command line or its default.
struct LaunchArgument {
  std::string name;
  std::optional<std::string> default_value{};  ///< As written, before substitution.
  std::string description{};
};

/// A `remap` entry: topic or service name 'from' becomes 'to'.
struct RemapRule {
  std::string from, to;
};

/// One component to instantiate: a `composable_node` entry, or the one of a `node` action.
struct ComponentDescription {
  std::string package, plugin, name;
  std::string ns;                            ///< Absolute namespace, "/" for the root.
  std::vector<std::string> parameter_files;  ///< `param: [{from: ...}]`, absolute, in order.
  std::vector<Parameter> parameters;         ///< `param: [{name: ..., value: ...}]`, in order.
  std::vector<int> parameter_lines;          ///< The launch file line of each of 'parameters'.
  std::vector<RemapRule> remaps;
  std::string file;  ///< The launch file that declares it.
  int line;          ///< Its line there.
};

enum class ProcessKind { Container, Node, Executable };

/// One process to start.
struct ProcessDescription {
  ProcessKind kind;
  std::string name;  ///< Container name, component name, or executable name.
  std::string ns;    ///< Absolute namespace, "/" for the root.
  std::vector<ComponentDescription> components;  ///< One for Node, any number for Container.
  std::string package;  ///< The package of a container or node; empty for an executable.
  std::string command;  ///< A container's `exec`; an executable's program; empty for Node.
  std::vector<std::string> args;  ///< An executable's arguments: the rest of `cmd`, then `args`.
  std::map<std::string, std::string> env;  ///< `set_env` in effect, then the process' `env`.
  std::string file;
  int line;
};

/// A resolved launch file: all substitutions done, includes expanded in place.
struct LaunchDescription {
  std::string file;
  std::vector<LaunchArgument> arguments;  ///< Those of the top file, in order.
  std::vector<ProcessDescription> processes;
  std::map<std::string, std::string> env;  ///< `set_env` of the top file.
};

/// Loads and resolves the launch file at 'path'.
///
/// The top level is `launch:`, a list of actions, each a map with one key: `arg`, `let`,
/// `set_env`, `node`, `node_container`, `executable`, `include`. Strings may use
/// `$(var NAME)`, `$(env NAME)`, `$(env NAME DEFAULT)`, `$(dirname)` and
/// `$(find-pkg-share PKG)` (answered by 'find_package_share'); substitutions nest. Inline
/// parameter values are typed by YAML rules; a quoted value without substitutions stays a
/// string. Actions run in order: a variable is visible after its `arg` or `let`, a `set_env`
/// applies to the processes after it. An included file sees only the arguments its
/// `include` passes; its `let` and `set_env` do not leak out.
///
/// 'arg_values' are the command-line arguments ("name" -> "value"); each must be declared
/// by the file. Every error is a ConfigError with the file, line and key: a missing file,
/// malformed YAML, no `launch` list, an unknown action or key, a missing required key, an
/// argument without value ("launch argument 'world' has no value: pass world:=..."), an
/// undeclared argument, an unknown substitution, an unterminated `$(`, an include loop, a
/// `from:` parameter file that does not exist.
LaunchDescription load_launch_file(
    const std::string& path, const std::map<std::string, std::string>& arg_values,
    const std::function<std::string(const std::string&)>& find_package_share = {});

/// Launch arguments from command-line items "name:=value"; a later item wins. A malformed
/// item throws ConfigError naming it.
std::map<std::string, std::string> parse_launch_arguments(const std::vector<std::string>& items);

/// The fully qualified name of a node: "/ns/name", or "/name" in the root namespace.
std::string node_fqn(const std::string& ns, const std::string& name);

/// The parameter overrides of 'component': its parameter files in order (the sections that
/// match its name), then its inline parameters, later ones winning. Throws ConfigError
/// for a parameter file that cannot be loaded.
ParameterOverrides parameter_overrides_for(const ComponentDescription& component);

}  // namespace veer
