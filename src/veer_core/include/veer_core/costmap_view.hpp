// A read-only view of a 2D costmap: its geometry, frame, costs and, when it was inflated by
// the costmap_2d law, that law. What planners and controllers are given.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include <Eigen/Core>

#include "veer_core/cost_values.hpp"
#include "veer_core/grid_geometry.hpp"

namespace veer::core {

/// Non-owning and cheap to copy, like std::string_view: it points at costs that someone else
/// keeps alive and unchanged for as long as the view is used (veer_costmap hands out views
/// inside immutable snapshots held by std::shared_ptr). Every method is const, inline and
/// free of virtual calls, so a controller may call them in its inner loop; the footprint
/// checks are in footprint_checker.hpp.
class CostmapView {
 public:
  /// An empty view: no cells.
  CostmapView() = default;
  /// A view of `costs` (geometry.cell_count() values, row by row) in frame `frame_id`.
  /// `inflation`, when given, promises that every cost was computed from the exact distance
  /// to the nearest kLethalObstacle cell with that law (cells of kNoInformation excepted);
  /// footprint checks then take shortcuts.
  CostmapView(GridGeometry geometry, std::string frame_id, const uint8_t* costs,
              std::optional<InflationLaw> inflation = std::nullopt)
      : geometry_(std::move(geometry)),
        frame_id_(std::move(frame_id)),
        costs_(costs),
        inflation_(inflation) {}

  const GridGeometry& geometry() const { return geometry_; }
  int size_x() const { return geometry_.size_x; }
  int size_y() const { return geometry_.size_y; }
  double resolution() const { return geometry_.resolution; }
  /// The world position of the outer corner of cell (0, 0).
  const Eigen::Vector2d& origin() const { return geometry_.origin; }
  const std::string& frame_id() const { return frame_id_; }
  /// The costs, row by row (index = my * size_x + mx); nullptr for an empty view.
  const uint8_t* data() const { return costs_; }
  const std::optional<InflationLaw>& inflation() const { return inflation_; }
  bool empty() const { return costs_ == nullptr || geometry_.cell_count() == 0; }

  bool contains(int mx, int my) const { return geometry_.contains(mx, my); }
  /// The cell holding (wx, wy) in frame_id(); false when it is off the map.
  bool world_to_map(double wx, double wy, int& mx, int& my) const {
    return geometry_.world_to_map(wx, wy, mx, my);
  }
  /// The centre of cell (mx, my) in frame_id().
  Eigen::Vector2d map_to_world(int mx, int my) const { return geometry_.map_to_world(mx, my); }

  /// The cost of cell (mx, my), which must be on the map.
  uint8_t cost(int mx, int my) const { return costs_[geometry_.index(mx, my)]; }
  /// The cost of the cell holding (wx, wy); kNoInformation off the map.
  uint8_t cost_at(double wx, double wy) const {
    int mx, my;
    return geometry_.world_to_map(wx, wy, mx, my) ? cost(mx, my) : kNoInformation;
  }

 private:
  GridGeometry geometry_{};
  std::string frame_id_{};
  const uint8_t* costs_{nullptr};
  std::optional<InflationLaw> inflation_{};
};

}  // namespace veer::core
