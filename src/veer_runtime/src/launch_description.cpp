// Launch files: loading, command-line arguments, and the parameter overrides of a component.
#include "veer_runtime/launch_description.hpp"

#include <filesystem>

#include "launch_description_reader.hpp"

namespace veer {

LaunchDescription load_launch_file(
    const std::string& path, const std::map<std::string, std::string>& arg_values,
    const std::function<std::string(const std::string&)>& find_package_share) {
  namespace fs = std::filesystem;
  const std::string canonical = fs::weakly_canonical(fs::absolute(path)).string();
  detail::LaunchFileReader reader(path, arg_values,
                                  detail::ArgumentSource{"<command line>", 0, false}, {},
                                  find_package_share, {canonical});
  LaunchDescription description;
  description.file = path;
  reader.read(description.processes);
  description.arguments = reader.arguments();
  description.env = reader.environment();
  return description;
}

std::map<std::string, std::string> parse_launch_arguments(const std::vector<std::string>& items) {
  std::map<std::string, std::string> values;
  for (const std::string& item : items) {
    const size_t separator = item.find(":=");
    if (separator == std::string::npos || separator == 0) {
      throw ConfigError("<command line>", 0, item, "expected a launch argument as NAME:=VALUE");
    }
    values[item.substr(0, separator)] = item.substr(separator + 2);
  }
  return values;
}

std::string node_fqn(const std::string& ns, const std::string& name) {
  if (ns.empty() || ns == "/") return "/" + name;
  return (ns.front() == '/' ? ns : "/" + ns) + "/" + name;
}

ParameterOverrides parameter_overrides_for(const ComponentDescription& component) {
  const std::string fqn = node_fqn(component.ns, component.name);
  std::vector<ParameterOverrides> layers;
  for (const std::string& path : component.parameter_files) {
    layers.push_back(ParameterFile::load(path).for_node(fqn));
  }
  ParameterOverrides inline_overrides;
  for (size_t i = 0; i < component.parameters.size(); ++i) {
    const Parameter& parameter = component.parameters[i];
    const int line = i < component.parameter_lines.size() ? component.parameter_lines[i] : 0;
    inline_overrides.insert_or_assign(
        parameter.name,
        ParameterOverride{parameter.value, component.file, line, parameter.name, false, ""});
  }
  layers.push_back(std::move(inline_overrides));
  return merge(layers);
}

}  // namespace veer
