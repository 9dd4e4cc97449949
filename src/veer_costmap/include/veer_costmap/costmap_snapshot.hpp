// An immutable copy of a costmap's costs with a view of them, for sharing across components.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "veer_core/costmap_view.hpp"

namespace veer::costmap {

/// Owns its costs; never changes after construction, so any thread may read it.
class CostmapSnapshot {
 public:
  CostmapSnapshot(const core::GridGeometry& geometry, std::string frame_id,
                  std::vector<uint8_t> costs, std::optional<core::InflationLaw> inflation,
                  uint64_t version)
      : costs_(std::move(costs)),
        view_(geometry, std::move(frame_id), costs_.data(), inflation),
        version_(version) {}
  CostmapSnapshot(const CostmapSnapshot&) = delete;
  CostmapSnapshot& operator=(const CostmapSnapshot&) = delete;

  const core::CostmapView& view() const { return view_; }
  /// The costmap's update count when the snapshot was taken.
  uint64_t version() const { return version_; }

 private:
  std::vector<uint8_t> costs_;
  core::CostmapView view_;
  uint64_t version_;
};

/// The view inside `snapshot`, keeping the snapshot alive (std::shared_ptr's aliasing form).
inline std::shared_ptr<const core::CostmapView> share_view(
    const std::shared_ptr<const CostmapSnapshot>& snapshot) {
  if (!snapshot) return nullptr;
  return std::shared_ptr<const core::CostmapView>(snapshot, &snapshot->view());
}

}  // namespace veer::costmap
