#include "veer_runtime/component_loader.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "veer_runtime/error.hpp"

namespace veer {

namespace fs = std::filesystem;

namespace {

void split_into(const char* value, std::vector<std::string>& out) {
  if (value == nullptr) return;
  std::stringstream ss(value);
  std::string item;
  while (std::getline(ss, item, ':')) {
    if (!item.empty()) out.push_back(item);
  }
}

/// The install tree of the running executable: <prefix>/bin/veer -> <prefix> and, for colcon's
/// isolated layout, every sibling <install>/<package>.
void add_executable_prefixes(std::vector<std::string>& out) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return;
  const fs::path prefix = exe.parent_path().parent_path();
  out.push_back(prefix.string());
  const fs::path install = prefix.parent_path();
  for (const auto& entry : fs::directory_iterator(install, ec)) {
    if (entry.is_directory() && fs::exists(entry.path() / "share")) {
      out.push_back(entry.path().string());
    }
  }
}

}  // namespace

ComponentLoader::ComponentLoader() {
  split_into(std::getenv("VEER_PREFIX_PATH"), prefixes_);
  split_into(std::getenv("AMENT_PREFIX_PATH"), prefixes_);
  split_into(std::getenv("CMAKE_PREFIX_PATH"), prefixes_);
  add_executable_prefixes(prefixes_);
  std::vector<std::string> unique;
  std::set<std::string> seen;
  for (auto& p : prefixes_) {
    if (seen.insert(p).second) unique.push_back(p);
  }
  prefixes_ = std::move(unique);
}

ComponentLoader::~ComponentLoader() {
  for (auto& [path, handle] : libraries_) dlclose(handle);
}

std::vector<IndexedComponent> ComponentLoader::available() const {
  std::vector<IndexedComponent> out;
  std::set<std::string> seen;
  for (const auto& prefix : prefixes_) {
    const fs::path dir = fs::path(prefix) / "share" / "veer_components";
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      std::ifstream in(entry.path());
      std::string line;
      while (std::getline(in, line)) {
        std::istringstream ls(line);
        IndexedComponent c;
        std::string rel;
        if (!(ls >> c.class_name >> rel)) continue;
        c.package = entry.path().filename().string();
        c.library = (fs::path(prefix) / rel).string();
        if (seen.insert(c.package + "/" + c.class_name).second) out.push_back(c);
      }
    }
  }
  return out;
}

IndexedComponent ComponentLoader::find(const std::string& package,
                                       const std::string& class_name) const {
  const auto all = available();
  std::string known;
  bool package_known = false;
  for (const auto& c : all) {
    if (c.package == package) {
      package_known = true;
      if (c.class_name == class_name) return c;
      known += (known.empty() ? "" : ", ") + c.class_name;
    }
  }
  if (!package_known) {
    std::string packages;
    std::set<std::string> ps;
    for (const auto& c : all) ps.insert(c.package);
    for (const auto& p : ps) packages += (packages.empty() ? "" : ", ") + p;
    throw Error(
        "unknown component package '" + package + "' (packages with components: " +
        (packages.empty() ? std::string("none found; is the workspace sourced?") : packages) + ")");
  }
  throw Error("unknown component '" + class_name + "' in package '" + package +
              "' (it has: " + known + ")");
}

void ComponentLoader::load_library(const std::string& library) {
  if (libraries_.count(library)) return;
  if (!fs::exists(library)) {
    throw Error("component library '" + library + "' does not exist");
  }
  void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* err = dlerror();
    throw Error("cannot load component library '" + library + "': " + (err ? err : "unknown"));
  }
  libraries_[library] = handle;
}

std::unique_ptr<Component> ComponentLoader::create_registered(const std::string& class_name,
                                                              const ComponentOptions& options) {
  const ComponentFactory* f = ComponentRegistry::instance().find(class_name);
  if (f == nullptr) {
    std::string known;
    for (const auto& n : ComponentRegistry::instance().class_names()) {
      known += (known.empty() ? "" : ", ") + n;
    }
    throw Error("component class '" + class_name + "' is not registered (registered: " +
                (known.empty() ? std::string("none") : known) + ")");
  }
  return (*f)(options);
}

std::unique_ptr<Component> ComponentLoader::create(const std::string& package,
                                                   const std::string& class_name,
                                                   const ComponentOptions& options) {
  if (ComponentRegistry::instance().find(class_name) == nullptr) {
    load_library(find(package, class_name).library);
  } else {
    // Registered by a library that another loader opened (another container of this
    // process): open it too, so that the class outlives that loader (dlopen counts).
    try {
      load_library(find(package, class_name).library);
    } catch (const Error&) {
      // Registered by the program itself, or its package not indexed: nothing to hold.
    }
  }
  return create_registered(class_name, options);
}

}  // namespace veer
