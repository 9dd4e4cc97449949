// Components: classes built into shared libraries, registered by name with one macro, and
// instantiated by a container (`veer launch`, `veer container`) or alone (`veer run`), as
// rclcpp_components does. A component's one constructor takes ComponentOptions; it has no main.
//
//   class Talker : public veer::Component {
//    public:
//     explicit Talker(const veer::ComponentOptions& options);
//   };
//   VEER_REGISTER_COMPONENT(veer_demo::Talker)
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "veer_runtime/node.hpp"

namespace veer {

struct ComponentOptions {
  std::shared_ptr<Context> context;
  NodeOptions node;
};

class Component {
 public:
  explicit Component(const ComponentOptions& options)
      : node_(std::make_unique<Node>(options.context, options.node)) {}
  virtual ~Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  Node& node() { return *node_; }
  const Node& node() const { return *node_; }

 private:
  std::unique_ptr<Node> node_;
};

using ComponentFactory = std::function<std::unique_ptr<Component>(const ComponentOptions&)>;

/// The process's table of component classes; libraries add theirs when loaded.
class ComponentRegistry {
 public:
  static ComponentRegistry& instance();
  void add(const std::string& class_name, ComponentFactory factory);
  void remove(const std::string& class_name);
  /// nullptr when the class is not registered.
  const ComponentFactory* find(const std::string& class_name) const;
  std::vector<std::string> class_names() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, ComponentFactory> factories_;
};

/// Registers one class for the lifetime of its library.
class ComponentRegistrar {
 public:
  ComponentRegistrar(const char* class_name, ComponentFactory factory);
  ~ComponentRegistrar();

 private:
  std::string class_name_;
};

}  // namespace veer

#define VEER_COMPONENT_CONCAT_INNER(a, b) a##b
#define VEER_COMPONENT_CONCAT(a, b) VEER_COMPONENT_CONCAT_INNER(a, b)
/// Registers `Class` (fully qualified) as a component of the library it is compiled into.
#define VEER_REGISTER_COMPONENT(Class)                                                         \
  namespace {                                                                                  \
  const ::veer::ComponentRegistrar VEER_COMPONENT_CONCAT(veer_component_registrar_, __LINE__)( \
      #Class, [](const ::veer::ComponentOptions& options) {                                    \
        return std::unique_ptr<::veer::Component>(new Class(options));                         \
      });                                                                                      \
  }
