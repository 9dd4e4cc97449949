// Costmaps offered in-process to the planner and the controller of the same container.
//
// Choice: the costmap component publishes an immutable snapshot (a copy of its costs, taken
// after each update that changed them) under its node's fully qualified name; a user looks
// it up each cycle and keeps the std::shared_ptr for as long as it reads. A snapshot never
// changes, so readers need no lock and no particular executor, and a reader never sees a
// half-updated map; the price is one copy of the grid an update (10 kB for a 5 m local
// window at 0.05 m, a few MB for a large global map). Users include only veer_core's view
// in their algorithm code; the component that looks the costmap up links veer_costmap
// (libveer_costmap.so is loaded once a process, so every component sees the same registry).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "veer_core/costmap_view.hpp"
#include "veer_core/footprint.hpp"

namespace veer::costmap {

class CostmapRegistry {
 public:
  /// The one registry of the process.
  static CostmapRegistry& instance();

  /// Offers `view` (and the costmap's `footprint`) under `costmap_fqn` ("/local_costmap"),
  /// replacing what was there. Thread-safe.
  void publish(const std::string& costmap_fqn, std::shared_ptr<const core::CostmapView> view,
               std::shared_ptr<const core::Footprint> footprint);
  /// The latest view offered under `costmap_fqn`, or nullptr. Thread-safe.
  std::shared_ptr<const core::CostmapView> find(const std::string& costmap_fqn) const;
  /// The footprint offered with it, or nullptr.
  std::shared_ptr<const core::Footprint> find_footprint(const std::string& costmap_fqn) const;
  /// Records that the costmap took in sensor data stamped `stamp_ns` (nanoseconds of its
  /// clock), whether or not that changed a cell: what tells a reader the map is fresh.
  void observed(const std::string& costmap_fqn, int64_t stamp_ns);
  /// The stamp of the newest sensor data the costmap took in; empty before any, and for a
  /// costmap without sensors. Thread-safe.
  std::optional<int64_t> last_observation(const std::string& costmap_fqn) const;
  /// Withdraws the costmap (its component is going away); readers keep what they hold.
  void remove(const std::string& costmap_fqn);
  /// The names on offer, sorted.
  std::vector<std::string> names() const;

 private:
  struct Entry {
    std::shared_ptr<const core::CostmapView> view;
    std::shared_ptr<const core::Footprint> footprint;
    std::optional<int64_t> observed;
  };
  mutable std::mutex mutex_;
  std::map<std::string, Entry> entries_;
};

}  // namespace veer::costmap
