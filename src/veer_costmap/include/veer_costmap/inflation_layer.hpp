// The inflation layer: costmap_2d's lethal, inscribed and decaying costs around lethal cells,
// from exact distances, recomputed only where something changed.
#pragma once

#include <cstdint>
#include <vector>

#include "veer_core/cost_values.hpp"
#include "veer_core/grid_geometry.hpp"
#include "veer_costmap/cell_box.hpp"

namespace veer::costmap {

/// Each cell's cost follows `law` from its exact Euclidean distance (between cell centres) to
/// the nearest lethal cell of the base grid: a squared distance transform (Felzenszwalb and
/// Huttenlocher's lower envelope of parabolas, two separable passes) over the changed region
/// grown by twice the inflation radius, written back over the changed region grown by the
/// radius, the only cells whose nearest obstacle can have changed.
class InflationLayer {
 public:
  /// `law.inflation_radius` and `resolution` are in metres.
  InflationLayer(const core::InflationLaw& law, double resolution);

  const core::InflationLaw& law() const { return law_; }
  /// The inflation radius in whole cells (rounded up).
  int cell_radius() const { return cell_radius_; }

  /// Recomputes `master` from `base` (both g.cell_count() costs) for every cell within the
  /// inflation radius of `changed`, the box of base cells that changed; other master cells
  /// are left as they are. A master cell is the base cell's cost raised to the inflation
  /// cost, except that unknown base cells stay unknown unless inscribed or lethal (costmap_2d
  /// with inflate_unknown off). Returns the box of master cells written.
  CellBox update(const core::GridGeometry& g, const std::vector<uint8_t>& base,
                 const CellBox& changed, std::vector<uint8_t>& master);

 private:
  core::InflationLaw law_;
  double resolution_;
  int cell_radius_;
  int max_d2_;                 // Largest squared cell distance within the radius.
  std::vector<uint8_t> cost_by_d2_;
  // Scratch of the distance transform.
  std::vector<int32_t> column_distance_;
  std::vector<int32_t> f_;
  std::vector<int32_t> v_;
  std::vector<double> z_;
};

}  // namespace veer::costmap
