#include "veer_costmap/costmap_registry.hpp"

#include <algorithm>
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
  Entry& e = entries_[costmap_fqn];
  e.view = std::move(view);
  e.footprint = std::move(footprint);
}

void CostmapRegistry::observed(const std::string& costmap_fqn, int64_t stamp_ns) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<int64_t>& o = entries_[costmap_fqn].observed;
  o = o ? std::max(*o, stamp_ns) : stamp_ns;
}

std::optional<int64_t> CostmapRegistry::last_observation(const std::string& costmap_fqn) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = entries_.find(costmap_fqn);
  return it == entries_.end() ? std::nullopt : it->second.observed;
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
