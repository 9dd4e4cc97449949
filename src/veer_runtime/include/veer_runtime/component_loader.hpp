// Finds component classes through the index each package installs
// (share/veer_components/<package>: one "CLASS lib/LIBRARY" line a class) and loads their
// libraries with dlopen. Libraries stay loaded as long as the loader lives; instances must be
// destroyed before it (the Container takes care of the order).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "veer_runtime/component.hpp"

namespace veer {

struct IndexedComponent {
  std::string package;
  std::string class_name;
  std::string library;  // absolute path
};

class ComponentLoader {
 public:
  /// Prefixes to search: VEER_PREFIX_PATH, AMENT_PREFIX_PATH, CMAKE_PREFIX_PATH (colcon sets
  /// it), then the install tree this executable runs from.
  ComponentLoader();
  explicit ComponentLoader(std::vector<std::string> prefixes) : prefixes_(std::move(prefixes)) {}
  ~ComponentLoader();
  ComponentLoader(const ComponentLoader&) = delete;
  ComponentLoader& operator=(const ComponentLoader&) = delete;

  /// Every indexed component.
  std::vector<IndexedComponent> available() const;
  /// The index entry of `class_name` in `package`; throws veer::Error naming what is known.
  IndexedComponent find(const std::string& package, const std::string& class_name) const;
  /// Loads `library` (once); throws veer::Error with dlerror's reason.
  void load_library(const std::string& library);
  /// Loads the class's library if needed and constructs an instance.
  std::unique_ptr<Component> create(const std::string& package, const std::string& class_name,
                                    const ComponentOptions& options);
  /// Constructs a class already registered in this process (linked in, or loaded).
  std::unique_ptr<Component> create_registered(const std::string& class_name,
                                               const ComponentOptions& options);
  const std::vector<std::string>& prefixes() const { return prefixes_; }

 private:
  std::vector<std::string> prefixes_;
  std::map<std::string, void*> libraries_;
};

}  // namespace veer
