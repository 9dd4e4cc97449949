// LaunchFileReader: the actions of one launch file, run in order.
#include "launch_description_reader.hpp"

#include <filesystem>

#include "launch_description_substitutions.hpp"
#include "parameter_file_text.hpp"

namespace veer::detail {
namespace {

namespace fs = std::filesystem;

constexpr const char* kActions = "arg, let, set_env, node, node_container, executable, include";

int line_of(const YAML::Node& node) {
  const int line = node.Mark().line;
  return line >= 0 ? line + 1 : 0;
}

std::string joined(const std::set<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}
}  // namespace

LaunchFileReader::LaunchFileReader(std::string file,
                                   const std::map<std::string, std::string>& arg_values,
                                   ArgumentSource arg_source,
                                   std::map<std::string, std::string> environment,
                                   const FindPackageShare& find_package_share,
                                   std::vector<std::string> include_chain)
    : file_(std::move(file)),
      arg_values_(arg_values),
      arg_source_(std::move(arg_source)),
      environment_(std::move(environment)),
      find_package_share_(find_package_share),
      include_chain_(std::move(include_chain)) {}

void LaunchFileReader::fail(const YAML::Node& at, const std::string& key,
                            const std::string& reason) const {
  throw ConfigError(file_, line_of(at), key, reason);
}

void LaunchFileReader::check_keys(const YAML::Node& map, const std::string& action,
                                  const std::set<std::string>& allowed,
                                  const std::vector<std::string>& required,
                                  const YAML::Node& action_key) const {
  for (auto it = map.begin(); it != map.end(); ++it) {
    const YAML::Node key = it->first;
    const std::string name = key.IsScalar() ? key.Scalar() : "";
    if (allowed.count(name) == 0) {
      fail(key, name, "unknown key in '" + action + "' (allowed: " + joined(allowed) + ")");
    }
  }
  for (const std::string& name : required) {
    if (!map[name]) fail(action_key, name, "'" + action + "' needs '" + name + "'");
  }
}

YAML::Node LaunchFileReader::map_of(const YAML::Node& node, const std::string& what) const {
  if (!node.IsMap()) fail(node, what, "'" + what + "' must be a map of keys to values");
  return node;
}

YAML::Node LaunchFileReader::sequence_of(const YAML::Node& map, const std::string& key) const {
  const YAML::Node node = map[key];
  if (!node) return YAML::Node(YAML::NodeType::Sequence);
  if (!node.IsSequence()) fail(node, key, "'" + key + "' must be a list");
  return node;
}

std::string LaunchFileReader::substituted(const YAML::Node& scalar, const std::string& key) const {
  if (scalar.IsNull()) return "";
  if (!scalar.IsScalar()) fail(scalar, key, "must be a string");
  try {
    return substitute(scalar.Scalar(), {variables_, environment_, dirname_, find_package_share_});
  } catch (const ConfigError&) {
    throw;
  } catch (const Error& e) {
    fail(scalar, key, e.what());
  }
}

std::string LaunchFileReader::text(const YAML::Node& map, const std::string& key) const {
  return substituted(map[key], key);
}

std::string LaunchFileReader::nonempty_text(const YAML::Node& map, const std::string& key) const {
  std::string value = text(map, key);
  if (value.empty()) fail(map[key], key, "'" + key + "' must not be empty");
  return value;
}

std::string LaunchFileReader::text_or(const YAML::Node& map, const std::string& key,
                                      const std::string& fallback) const {
  return map[key] ? text(map, key) : fallback;
}

ParameterValue LaunchFileReader::inline_value(const YAML::Node& value,
                                              const std::string& name) const {
  try {
    if (value.IsScalar() && has_substitution(value.Scalar())) {
      return ParameterValue::parse(substituted(value, name));
    }
    if (!value.IsSequence()) return ParameterValue::from_yaml(value);
    YAML::Node elements(YAML::NodeType::Sequence);
    for (const YAML::Node& element : value) {
      const bool dynamic = element.IsScalar() && has_substitution(element.Scalar());
      elements.push_back(dynamic ? YAML::Node(substituted(element, name)) : element);
    }
    return ParameterValue::from_yaml(elements);
  } catch (const ParameterValueError& e) {
    throw ConfigError(file_, e.line() > 0 ? e.line() : line_of(value), name, e.reason());
  }
}

void LaunchFileReader::read(std::vector<ProcessDescription>& processes) {
  const std::string text_of_file = read_text_file(file_);
  dirname_ = fs::weakly_canonical(fs::absolute(file_)).parent_path().string();
  YAML::Node root;
  try {
    root = YAML::Load(text_of_file);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file_, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", e.msg);
  }
  if (!root.IsMap() || !root["launch"]) {
    fail(root, "launch", "a launch file needs a top-level 'launch' list of actions");
  }
  for (auto it = root.begin(); it != root.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar() || key.Scalar() != "launch") {
      fail(key, key.IsScalar() ? key.Scalar() : "", "unknown top-level key (expected 'launch')");
    }
  }
  const YAML::Node actions = root["launch"];
  if (!actions.IsSequence()) fail(actions, "launch", "'launch' must be a list of actions");
  check_given_arguments(actions);
  for (const YAML::Node& item : actions) {
    if (!item.IsMap() || item.size() != 1) {
      fail(item, "", "each launch action is a map with one key, as in '- node: {...}'");
    }
    const YAML::Node key = item.begin()->first;
    const YAML::Node body = item.begin()->second;
    run(key.IsScalar() ? key.Scalar() : "", key, body, processes);
  }
}

void LaunchFileReader::check_given_arguments(const YAML::Node& actions) const {
  std::set<std::string> declared;
  for (const YAML::Node& item : actions) {
    if (!item.IsMap()) continue;
    const YAML::Node arg = item["arg"];
    if (arg && arg.IsMap() && arg["name"] && arg["name"].IsScalar()) {
      declared.insert(arg["name"].Scalar());
    }
  }
  for (const auto& [name, value] : arg_values_) {
    if (declared.count(name) > 0) continue;
    throw ConfigError(arg_source_.file, arg_source_.line, name,
                      "launch argument '" + name + "' is not declared by " + file_ +
                          " (declared: " + (declared.empty() ? "none" : joined(declared)) + ")");
  }
}

void LaunchFileReader::run(const std::string& action, const YAML::Node& key, const YAML::Node& body,
                           std::vector<ProcessDescription>& processes) {
  if (action == "arg") return run_arg(key, map_of(body, action));
  if (action == "let") return run_let(key, map_of(body, action));
  if (action == "set_env") return run_set_env(key, map_of(body, action));
  if (action == "node") return processes.push_back(run_node(key, map_of(body, action)));
  if (action == "node_container") {
    return processes.push_back(run_container(key, map_of(body, action)));
  }
  if (action == "executable") {
    return processes.push_back(run_executable(key, map_of(body, action)));
  }
  if (action == "include") return run_include(key, map_of(body, action), processes);
  fail(key, action, std::string("unknown action (known: ") + kActions + ")");
}

void LaunchFileReader::run_arg(const YAML::Node& key, const YAML::Node& body) {
  check_keys(body, "arg", {"name", "default", "description"}, {"name"}, key);
  const YAML::Node name_node = body["name"];
  if (!name_node.IsScalar() || name_node.Scalar().empty()) {
    fail(name_node, "name", "an argument name must be a plain string");
  }
  const std::string& name = name_node.Scalar();
  for (const LaunchArgument& argument : arguments_) {
    if (argument.name == name) fail(key, name, "launch argument '" + name + "' is declared twice");
  }
  LaunchArgument argument{name, std::nullopt, ""};
  if (body["default"]) {
    const YAML::Node default_node = body["default"];
    if (!default_node.IsScalar()) fail(default_node, "default", "must be a string");
    argument.default_value = default_node.Scalar();
  }
  if (body["description"]) argument.description = text(body, "description");
  const auto given = arg_values_.find(name);
  if (given != arg_values_.end()) {
    variables_[name] = given->second;
  } else if (argument.default_value) {
    variables_[name] = text(body, "default");
  } else {
    fail(key, name,
         "launch argument '" + name + "' has no value: " +
             (arg_source_.from_include ? "pass it in the 'arg' list of the include"
                                       : "pass " + name + ":=..."));
  }
  arguments_.push_back(std::move(argument));
}

void LaunchFileReader::run_let(const YAML::Node& key, const YAML::Node& body) {
  check_keys(body, "let", {"name", "value"}, {"name", "value"}, key);
  variables_[text(body, "name")] = text(body, "value");
}

void LaunchFileReader::run_set_env(const YAML::Node& key, const YAML::Node& body) {
  check_keys(body, "set_env", {"name", "value"}, {"name", "value"}, key);
  environment_[text(body, "name")] = text(body, "value");
}

}  // namespace veer::detail
