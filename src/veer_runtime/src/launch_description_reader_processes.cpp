// LaunchFileReader: the actions that declare processes and components, and `include`.
#include <filesystem>

#include "launch_description_reader.hpp"
#include "launch_description_substitutions.hpp"

namespace veer::detail {
namespace {

namespace fs = std::filesystem;

const std::set<std::string> kComponentKeys = {"pkg",       "plugin", "name",
                                              "namespace", "param",  "remap"};

int line_of(const YAML::Node& node) {
  const int line = node.Mark().line;
  return line >= 0 ? line + 1 : 0;
}

std::string absolute_namespace(std::string ns) {
  while (ns.size() > 1 && ns.back() == '/') ns.pop_back();
  if (ns.empty() || ns.front() != '/') ns = "/" + ns;
  return ns;
}

// Splits a command line on blanks; '...' and "..." group words.
std::vector<std::string> split_words(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  char quote = 0;
  for (char c : text) {
    if (quote != 0) {
      if (c == quote) {
        quote = 0;
      } else {
        word += c;
      }
    } else if (c == '\'' || c == '"') {
      quote = c;
      in_word = true;
    } else if (c == ' ' || c == '\t' || c == '\n') {
      if (in_word) words.push_back(word);
      word.clear();
      in_word = false;
    } else {
      word += c;
      in_word = true;
    }
  }
  if (in_word) words.push_back(word);
  return words;
}

}  // namespace

ProcessDescription LaunchFileReader::process_at(ProcessKind kind, const YAML::Node& key) const {
  ProcessDescription process{kind, "", "/", {}, "", "", {}, environment_, file_, line_of(key)};
  return process;
}

ComponentDescription LaunchFileReader::read_component(const YAML::Node& body,
                                                      const std::string& action,
                                                      const YAML::Node& at) const {
  std::set<std::string> allowed = kComponentKeys;
  if (action == "node") allowed.insert("env");
  check_keys(body, action, allowed, {"pkg", "plugin", "name"}, at);
  ComponentDescription component;
  component.package = nonempty_text(body, "pkg");
  component.plugin = nonempty_text(body, "plugin");
  component.name = nonempty_text(body, "name");
  component.ns = absolute_namespace(text_or(body, "namespace", ""));
  component.file = file_;
  component.line = line_of(at);
  read_parameters(body, component);
  component.remaps = read_remaps(body);
  return component;
}

void LaunchFileReader::read_parameters(const YAML::Node& body,
                                       ComponentDescription& component) const {
  for (const YAML::Node& entry : sequence_of(body, "param")) {
    const YAML::Node item = map_of(entry, "param");
    if (item["from"]) {
      check_keys(item, "param", {"from"}, {"from"}, item);
      const std::string path = text(item, "from");
      std::error_code error;
      if (!fs::is_regular_file(path, error)) {
        fail(item["from"], "from", "parameter file '" + path + "' does not exist");
      }
      component.parameter_files.push_back(fs::weakly_canonical(fs::absolute(path)).string());
      continue;
    }
    check_keys(item, "param", {"name", "value"}, {"name", "value"}, item);
    const std::string name = nonempty_text(item, "name");
    component.parameters.push_back(Parameter{name, inline_value(item["value"], name)});
    component.parameter_lines.push_back(line_of(item));
  }
}

std::vector<RemapRule> LaunchFileReader::read_remaps(const YAML::Node& body) const {
  std::vector<RemapRule> remaps;
  for (const YAML::Node& entry : sequence_of(body, "remap")) {
    const YAML::Node item = map_of(entry, "remap");
    check_keys(item, "remap", {"from", "to"}, {"from", "to"}, item);
    remaps.push_back(RemapRule{text(item, "from"), text(item, "to")});
  }
  return remaps;
}

std::map<std::string, std::string> LaunchFileReader::read_process_env(
    const YAML::Node& body) const {
  std::map<std::string, std::string> env = environment_;
  for (const YAML::Node& entry : sequence_of(body, "env")) {
    const YAML::Node item = map_of(entry, "env");
    check_keys(item, "env", {"name", "value"}, {"name", "value"}, item);
    env[text(item, "name")] = text(item, "value");
  }
  return env;
}

ProcessDescription LaunchFileReader::run_node(const YAML::Node& key, const YAML::Node& body) const {
  ComponentDescription component = read_component(body, "node", key);
  ProcessDescription process = process_at(ProcessKind::Node, key);
  process.name = component.name;
  process.ns = component.ns;
  process.package = component.package;
  process.env = read_process_env(body);
  process.components.push_back(std::move(component));
  return process;
}

ProcessDescription LaunchFileReader::run_container(const YAML::Node& key,
                                                   const YAML::Node& body) const {
  check_keys(body, "node_container", {"pkg", "exec", "name", "namespace", "composable_node", "env"},
             {"pkg", "exec", "name"}, key);
  ProcessDescription process = process_at(ProcessKind::Container, key);
  process.package = nonempty_text(body, "pkg");
  process.command = nonempty_text(body, "exec");
  process.name = nonempty_text(body, "name");
  process.ns = absolute_namespace(text_or(body, "namespace", ""));
  process.env = read_process_env(body);
  for (const YAML::Node& entry : sequence_of(body, "composable_node")) {
    process.components.push_back(
        read_component(map_of(entry, "composable_node"), "composable_node", entry));
  }
  return process;
}

ProcessDescription LaunchFileReader::run_executable(const YAML::Node& key,
                                                    const YAML::Node& body) const {
  check_keys(body, "executable", {"cmd", "name", "args", "env"}, {"cmd"}, key);
  std::vector<std::string> words = split_words(text(body, "cmd"));
  if (words.empty()) fail(body["cmd"], "cmd", "the command is empty");
  const std::vector<std::string> extra = split_words(text_or(body, "args", ""));
  words.insert(words.end(), extra.begin(), extra.end());
  ProcessDescription process = process_at(ProcessKind::Executable, key);
  process.command = words.front();
  process.args.assign(words.begin() + 1, words.end());
  process.name = text_or(body, "name", fs::path(process.command).filename().string());
  process.env = read_process_env(body);
  return process;
}

void LaunchFileReader::run_include(const YAML::Node& key, const YAML::Node& body,
                                   std::vector<ProcessDescription>& processes) const {
  check_keys(body, "include", {"file", "arg"}, {"file"}, key);
  const std::string path = text(body, "file");
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    fail(body["file"], "file", "cannot open '" + path + "': No such file or directory");
  }
  const std::string canonical = fs::weakly_canonical(fs::absolute(path)).string();
  std::vector<std::string> chain = include_chain_;
  chain.push_back(canonical);
  for (size_t i = 0; i + 1 < chain.size(); ++i) {
    if (chain[i] != canonical) continue;
    std::string loop;
    for (size_t j = i; j < chain.size(); ++j) loop += (j > i ? " -> " : "") + chain[j];
    fail(body["file"], "file", "include loop: " + loop);
  }
  std::map<std::string, std::string> values;
  for (const YAML::Node& entry : sequence_of(body, "arg")) {
    const YAML::Node item = map_of(entry, "arg");
    check_keys(item, "include arg", {"name", "value"}, {"name", "value"}, item);
    values[text(item, "name")] = text(item, "value");
  }
  LaunchFileReader included(path, values, ArgumentSource{file_, line_of(key), true}, environment_,
                            find_package_share_, chain);
  included.read(processes);
}

}  // namespace veer::detail
