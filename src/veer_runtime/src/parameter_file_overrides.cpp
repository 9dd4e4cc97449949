// Node key matching, command-line overrides, merging, and unused wildcard keys.
#include <string>
#include <vector>

#include "veer_runtime/error.hpp"
#include "veer_runtime/parameter_file.hpp"

namespace veer {
namespace {

constexpr const char* kCommandLine = "<command line>";

std::vector<std::string> tokens_of(const std::string& name) {
  std::vector<std::string> tokens;
  size_t start = 0;
  while (start <= name.size()) {
    const size_t slash = name.find('/', start);
    const size_t end = slash == std::string::npos ? name.size() : slash;
    if (end > start) tokens.push_back(name.substr(start, end - start));
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return tokens;
}

// '*' matches exactly one name, '**' any number of names, anything else itself.
bool tokens_match(const std::vector<std::string>& pattern, size_t p,
                  const std::vector<std::string>& name, size_t n) {
  if (p == pattern.size()) return n == name.size();
  if (pattern[p] == "**") {
    for (size_t skip = n; skip <= name.size(); ++skip) {
      if (tokens_match(pattern, p + 1, name, skip)) return true;
    }
    return false;
  }
  if (n == name.size()) return false;
  if (pattern[p] != "*" && pattern[p] != name[n]) return false;
  return tokens_match(pattern, p + 1, name, n + 1);
}

}  // namespace

bool node_key_matches(const std::string& pattern, const std::string& node_fqn) {
  return tokens_match(tokens_of(pattern), 0, tokens_of(node_fqn), 0);
}

ParameterOverrides parse_command_line_overrides(const std::vector<std::string>& args) {
  ParameterOverrides overrides;
  for (const std::string& item : args) {
    const size_t separator = item.find(":=");
    if (separator == std::string::npos || separator == 0) {
      throw ConfigError(kCommandLine, 0, item, "expected a parameter as NAME:=VALUE");
    }
    const std::string name = item.substr(0, separator);
    try {
      ParameterValue value = ParameterValue::parse(item.substr(separator + 2));
      overrides.insert_or_assign(
          name, ParameterOverride{std::move(value), kCommandLine, 0, name, false, ""});
    } catch (const ParameterValueError& e) {
      throw ConfigError(kCommandLine, 0, name, e.reason());
    }
  }
  return overrides;
}

ParameterOverrides merge(const std::vector<ParameterOverrides>& layers) {
  ParameterOverrides merged;
  for (const ParameterOverrides& layer : layers) {
    for (const auto& [name, source] : layer) merged.insert_or_assign(name, source);
  }
  return merged;
}

std::vector<ParameterOverride> unused_wildcard_keys(
    const std::vector<ParameterFile>& files,
    const std::map<std::string, std::set<std::string>>& declared_by_node) {
  std::vector<ParameterOverride> unused;
  for (const ParameterFile& file : files) {
    for (const ParameterOverride& entry : file.wildcard_entries()) {
      bool used = false;
      for (const auto& [node, declared] : declared_by_node) {
        if (node_key_matches(entry.node_key, node) && declared.count(entry.key) > 0) {
          used = true;
          break;
        }
      }
      if (!used) unused.push_back(entry);
    }
  }
  return unused;
}

}  // namespace veer
