// A component container: one process, one Context (DDS participant), one executor, many
// components loaded by name. Parameter files are checked strictly once the components have
// declared their parameters: an unknown key stops the start with its file, line and key.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "veer_runtime/component_loader.hpp"
#include "veer_runtime/parameter_file.hpp"

namespace veer {

/// What to load: the class, its node name and namespace, parameters and remappings.
struct ComponentSpec {
  std::string package;
  std::string plugin;  // class name, e.g. "veer_demo::Talker"
  std::string name;
  std::string ns{"/"};
  std::vector<std::string> parameter_files;
  /// Inline values (launch files' `param: [{name:, value:}]`, `veer run -p`), applied after
  /// the files.
  ParameterOverrides parameters;
  std::vector<names::Remap> remaps;
};

class Container {
 public:
  explicit Container(std::shared_ptr<Context> context);
  /// Components go first, then the work they left queued on the executor, then the libraries
  /// they came from.
  ~Container();
  Container(const Container&) = delete;
  Container& operator=(const Container&) = delete;

  /// Loads and constructs one component. Throws veer::Error (ConfigError for parameters) with
  /// the component named.
  Component& load(const ComponentSpec& spec);
  /// After every load: keys under wildcard sections (`/**`) that no component declares.
  void check_wildcard_parameters() const;
  /// Removes the component with node name `fqn`; false if none.
  bool unload(const std::string& fqn);

  std::vector<Component*> components() const;
  Context& context() { return *context_; }
  ComponentLoader& loader() { return loader_; }
  /// Spins the executor until shutdown or SIGINT.
  void spin();

 private:
  std::shared_ptr<Context> context_;
  ComponentLoader loader_;
  std::vector<ParameterFile> files_;
  std::vector<std::unique_ptr<Component>> components_;
};

}  // namespace veer
