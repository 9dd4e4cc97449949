#include "veer_costmap/costmap_registry.hpp"

#include <utility>

namespace veer::costmap {

CostmapRegistry& CostmapRegistry::instance() {
  static CostmapRegistry registry;
  return registry;
}

void CostmapRegistry::publish(const std::string& costmap_fqn,
                              std::shared_ptr<const core::CostmapView> view,
                              std::shared_ptr<const core::Footprint> footprint) {
  std::lock_guard<std::mutex> lock(mutex_);
  entries_[costmap_fqn] = Entry{std::move(view), std::move(footprint)};
}

std::shared_ptr<const core::CostmapView> CostmapRegistry::find(
    const std::string& costmap_fqn) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = entries_.find(costmap_fqn);
  return it == entries_.end() ? nullptr : it->second.view;
}

std::shared_ptr<const core::Footprint> CostmapRegistry::find_footprint(
    const std::string& costmap_fqn) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = entries_.find(costmap_fqn);
  return it == entries_.end() ? nullptr : it->second.footprint;
}

void CostmapRegistry::remove(const std::string& costmap_fqn) {
  std::lock_guard<std::mutex> lock(mutex_);
  entries_.erase(costmap_fqn);
}

std::vector<std::string> CostmapRegistry::names() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out;
  for (const auto& [name, entry] : entries_) out.push_back(name);
  return out;
}

}  // namespace veer::costmap
