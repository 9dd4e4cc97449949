// ROS 2 parameter files (`<node>: {ros__parameters: {...}}`) and command-line overrides.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "veer_runtime/parameter_value.hpp"

namespace veer {

/// One value for one parameter, with where it was written.
struct ParameterOverride {
  ParameterValue value;
  std::string file;        ///< The file as it was named, or "<command line>".
  int line;                ///< 1-based line of the key; 0 when there is none (command line).
  std::string key;         ///< The parameter name, nested maps joined with '.'.
  bool from_wildcard;      ///< True when the node key of its section holds '*' or '**'.
  std::string node_key{};  ///< The node key of its section, with a leading '/' ("/**").
};

/// Parameter name -> the override that applies to it.
using ParameterOverrides = std::map<std::string, ParameterOverride>;

/// A parsed parameter file: its node sections in file order.
///
/// Node keys follow ROS 2: `talker` and `/talker` mean the node talker in the root
/// namespace, `/ns/talker` a node in /ns, `*` stands for exactly one name and `**` for any
/// number of names (`/**` is every node, `/**/talker` every node named talker, `/ns/*` every
/// node directly in /ns). Namespaces nested as maps are not supported: write `/ns/talker`.
class ParameterFile {
 public:
  /// Reads and parses the file at 'path'; errors are ConfigError naming 'path'.
  static ParameterFile load(const std::string& path);
  /// Parses 'text'; 'name_for_errors' is the file name that errors carry.
  /// Throws ConfigError with file and line for malformed YAML, an empty file, a top level
  /// that is not a map, a node entry without 'ros__parameters' or with other keys beside it,
  /// an invalid node key, and a value that is not a parameter value.
  static ParameterFile parse(const std::string& text, const std::string& name_for_errors);

  const std::string& name() const { return name_; }

  /// The overrides for the node 'node_fqn' ("/ns/talker"): every matching section in file
  /// order, later entries winning over earlier ones.
  ParameterOverrides for_node(const std::string& node_fqn) const;

  /// The entries of the sections whose node key holds a wildcard, in file order.
  std::vector<ParameterOverride> wildcard_entries() const;

  /// The node keys of the sections, in file order, each with a leading '/'.
  std::vector<std::string> node_keys() const;

 private:
  struct Section {
    std::string node_key;
    std::vector<ParameterOverride> entries;
  };

  std::string name_;
  std::vector<Section> sections_;
};

/// True when the node key 'pattern' ("/**/talker", with or without the leading '/') matches
/// the fully qualified node name 'node_fqn' ("/ns/talker").
bool node_key_matches(const std::string& pattern, const std::string& node_fqn);

/// Overrides from command-line items "name:=value" (values typed as YAML); the file of each
/// is "<command line>". A malformed item throws ConfigError naming it.
ParameterOverrides parse_command_line_overrides(const std::vector<std::string>& args);

/// All the overrides of 'layers', a later layer winning over an earlier one.
ParameterOverrides merge(const std::vector<ParameterOverrides>& layers);

/// The entries of wildcard sections in 'files' that no matching node declares:
/// 'declared_by_node' maps each node's fully qualified name to its declared parameters.
/// This finds keys under `/**` that are misspelt or that nothing reads.
std::vector<ParameterOverride> unused_wildcard_keys(
    const std::vector<ParameterFile>& files,
    const std::map<std::string, std::set<std::string>>& declared_by_node);

}  // namespace veer
