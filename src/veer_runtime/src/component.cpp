#include "veer_runtime/component.hpp"

namespace veer {

ComponentRegistry& ComponentRegistry::instance() {
  static ComponentRegistry registry;
  return registry;
}

void ComponentRegistry::add(const std::string& class_name, ComponentFactory factory) {
  std::lock_guard<std::mutex> lock(mutex_);
  factories_[class_name] = std::move(factory);
}

void ComponentRegistry::remove(const std::string& class_name) {
  std::lock_guard<std::mutex> lock(mutex_);
  factories_.erase(class_name);
}

const ComponentFactory* ComponentRegistry::find(const std::string& class_name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = factories_.find(class_name);
  return it == factories_.end() ? nullptr : &it->second;
}

std::vector<std::string> ComponentRegistry::class_names() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out;
  for (const auto& [name, f] : factories_) out.push_back(name);
  return out;
}

ComponentRegistrar::ComponentRegistrar(const char* class_name, ComponentFactory factory)
    : class_name_(class_name) {
  ComponentRegistry::instance().add(class_name_, std::move(factory));
}

ComponentRegistrar::~ComponentRegistrar() { ComponentRegistry::instance().remove(class_name_); }

}  // namespace veer
