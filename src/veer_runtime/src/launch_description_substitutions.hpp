// Private part of the launch loader: the $(...) substitutions of ROS 2 launch files.
#pragma once

#include <functional>
#include <map>
#include <string>

namespace veer::detail {

/// What substitutions can see at one point of a launch file.
struct SubstitutionContext {
  const std::map<std::string, std::string>& variables;    ///< From `arg` and `let`.
  const std::map<std::string, std::string>& environment;  ///< From `set_env`, over the process'.
  const std::string& dirname;                             ///< The launch file's directory.
  const std::function<std::string(const std::string&)>& find_package_share;
};

/// True when 'text' holds a substitution ("$(").
bool has_substitution(const std::string& text);

/// 'text' with every `$(var NAME)`, `$(env NAME [DEFAULT])`, `$(dirname)` and
/// `$(find-pkg-share PKG)` replaced; arguments may nest substitutions and may be quoted with
/// ' or ". Throws veer::Error with the reason for an unknown substitution, a wrong number of
/// arguments, an unset variable or environment variable, an unknown package, or an
/// unterminated `$(`.
std::string substitute(const std::string& text, const SubstitutionContext& context);

}  // namespace veer::detail
