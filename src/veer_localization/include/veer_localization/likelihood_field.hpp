// The likelihood-field laser model's field: for every map cell, the distance to the nearest
// occupied cell (capped at `max_distance`), and the model's per-beam likelihood of it.
#pragma once

#include <vector>

#include "veer_localization/occupancy_map.hpp"

namespace veer::localization {

class LikelihoodField {
 public:
  /// Occupied cells are those >= `occupied_threshold` (percent). Distances are exact
  /// Euclidean (a two-pass distance transform), capped at `max_distance` (m).
  LikelihoodField(const OccupancyMap& map, double max_distance, int occupied_threshold = 65);

  /// Distance (m) from map point (`x`, `y`) to the nearest occupied cell; `max_distance` outside
  /// the map or farther.
  double distance(double x, double y) const;
  double max_distance() const { return max_distance_; }
  const OccupancyMap& map() const { return map_; }

  /// z_hit * exp(-d^2 / (2 sigma_hit^2)) + z_rand / range_max for an end point `d` metres from
  /// the nearest obstacle: the likelihood-field beam model (Thrun et al., Probabilistic
  /// Robotics, 6.4).
  static double beam_likelihood(double d, double z_hit, double z_rand, double sigma_hit,
                                double range_max);

 private:
  OccupancyMap map_;
  double max_distance_;
  std::vector<float> distance_;  // metres, per cell
};

}  // namespace veer::localization
