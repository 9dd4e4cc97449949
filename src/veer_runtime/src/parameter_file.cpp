// ParameterFile: reading ROS 2 parameter YAML into node sections of typed overrides.
#include "veer_runtime/parameter_file.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <vector>

#include "parameter_file_text.hpp"
#include "veer_runtime/error.hpp"

namespace veer {
namespace {

constexpr const char* kParametersKey = "ros__parameters";

int line_of(const YAML::Node& node) {
  const int line = node.Mark().line;
  return line >= 0 ? line + 1 : 0;
}

// Records where the root node of each document starts. Used instead of YAML::LoadAll, which
// in yaml-cpp 0.7 loops forever, allocating, on some malformed input (e.g. a stray ',' after
// a flow sequence; fixed upstream by jbeder/yaml-cpp#1319): only two documents are ever read.
class RootMarks : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> roots;
  void OnDocumentStart(const YAML::Mark&) override { in_root_ = true; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { root(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { root(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                const std::string&) override { root(m); }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override { root(m); }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override { root(m); }
  void OnMapEnd() override {}

 private:
  void root(const YAML::Mark& m) {
    if (in_root_) roots.push_back(m);
    in_root_ = false;
  }
  bool in_root_{false};
};

bool is_name_token(const std::string& token) {
  if (token.empty()) return false;
  for (char c : token) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

// The node key with a leading '/', or empty when it is not a valid ROS 2 node key.
std::string normalized_node_key(const std::string& key) {
  std::string absolute = (!key.empty() && key.front() == '/') ? key : "/" + key;
  size_t start = 1;
  while (true) {
    const size_t slash = absolute.find('/', start);
    const std::string token = absolute.substr(start, slash - start);
    if (token != "*" && token != "**" && !is_name_token(token)) return "";
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return absolute;
}

// Collects the parameters of one ros__parameters map, nested maps joined with '.'.
class SectionReader {
 public:
  SectionReader(const std::string& file, const std::string& node_key, bool from_wildcard)
      : file_(file), node_key_(node_key), from_wildcard_(from_wildcard) {}

  void read(const YAML::Node& map, const std::string& prefix,
            std::vector<ParameterOverride>& out) const {
    for (auto it = map.begin(); it != map.end(); ++it) {
      const YAML::Node key = it->first;
      const YAML::Node value = it->second;
      if (!key.IsScalar() || key.Scalar().empty()) {
        throw ConfigError(file_, line_of(key), prefix, "a parameter name must be a plain name");
      }
      const std::string name = prefix.empty() ? key.Scalar() : prefix + "." + key.Scalar();
      if (value.IsMap()) {
        read(value, name, out);
        continue;
      }
      try {
        out.push_back(ParameterOverride{ParameterValue::from_yaml(value), file_, line_of(key), name,
                                        from_wildcard_, node_key_});
      } catch (const ParameterValueError& e) {
        // A null value has the mark of whatever follows it, so it is reported at its key.
        const int line = (e.line() > 0 && !value.IsNull()) ? e.line() : line_of(key);
        throw ConfigError(file_, line, name, e.reason());
      }
    }
  }

 private:
  const std::string& file_;
  const std::string& node_key_;
  bool from_wildcard_;
};

}  // namespace

namespace detail {

std::string read_text_file(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    throw ConfigError(path, 0, "", std::string("cannot open: ") + std::strerror(errno));
  }
  std::string text;
  char buffer[4096];
  size_t count = 0;
  while ((count = std::fread(buffer, 1, sizeof buffer, file)) > 0) text.append(buffer, count);
  const bool failed = std::ferror(file) != 0;
  const int error = errno;
  std::fclose(file);
  if (failed) throw ConfigError(path, 0, "", std::string("cannot read: ") + std::strerror(error));
  return text;
}

}  // namespace detail

ParameterFile ParameterFile::load(const std::string& path) {
  return parse(detail::read_text_file(path), path);
}

ParameterFile ParameterFile::parse(const std::string& text, const std::string& name_for_errors) {
  const std::string& file = name_for_errors;
  YAML::Node root;
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    RootMarks marks;
    int documents = 0;
    while (documents < 2 && parser.HandleNextDocument(marks)) ++documents;
    if (documents > 1) {
      const int line = marks.roots.size() > 1 && marks.roots[1].line >= 0 ? marks.roots[1].line + 1 : 0;
      throw ConfigError(file, line, "", "a parameter file holds one YAML document");
    }
    if (documents == 1) root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", e.msg);
  }
  if (!root || root.IsNull()) {
    throw ConfigError(file, 0, "", "the file is empty: expected '<node>: {ros__parameters: ...}'");
  }
  if (!root.IsMap()) {
    throw ConfigError(file, line_of(root), "",
                      "the top level must map node names to '{ros__parameters: ...}'");
  }

  ParameterFile result;
  result.name_ = file;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const YAML::Node key = it->first;
    const YAML::Node entry = it->second;
    const std::string written = key.IsScalar() ? key.Scalar() : "";
    const std::string node_key = normalized_node_key(written);
    if (node_key.empty()) {
      throw ConfigError(file, line_of(key), written,
                        "not a node name: expected names of letters, digits and '_' "
                        "separated by '/', or the wildcards '*' and '**'");
    }
    if (!entry.IsMap() || !entry[kParametersKey]) {
      throw ConfigError(file, line_of(key), written,
                        std::string("a node entry must hold '") + kParametersKey + "'");
    }
    for (auto inner = entry.begin(); inner != entry.end(); ++inner) {
      const std::string inner_key = inner->first.IsScalar() ? inner->first.Scalar() : "";
      if (inner_key != kParametersKey) {
        throw ConfigError(file, line_of(inner->first), inner_key,
                          std::string("unexpected key beside '") + kParametersKey +
                              "' in the entry of node '" + written + "'");
      }
    }
    const YAML::Node parameters = entry[kParametersKey];
    Section section{node_key, {}};
    if (parameters.IsMap()) {
      const bool wildcard = node_key.find('*') != std::string::npos;
      SectionReader(file, node_key, wildcard).read(parameters, "", section.entries);
    } else if (!parameters.IsNull()) {
      throw ConfigError(file, line_of(parameters), kParametersKey,
                        "must map parameter names to values");
    }
    result.sections_.push_back(std::move(section));
  }
  return result;
}

ParameterOverrides ParameterFile::for_node(const std::string& node_fqn) const {
  ParameterOverrides overrides;
  for (const Section& section : sections_) {
    if (!node_key_matches(section.node_key, node_fqn)) continue;
    for (const ParameterOverride& entry : section.entries)
      overrides.insert_or_assign(entry.key, entry);
  }
  return overrides;
}

std::vector<ParameterOverride> ParameterFile::wildcard_entries() const {
  std::vector<ParameterOverride> entries;
  for (const Section& section : sections_) {
    for (const ParameterOverride& entry : section.entries) {
      if (entry.from_wildcard) entries.push_back(entry);
    }
  }
  return entries;
}

std::vector<std::string> ParameterFile::node_keys() const {
  std::vector<std::string> keys;
  for (const Section& section : sections_) keys.push_back(section.node_key);
  return keys;
}

}  // namespace veer
