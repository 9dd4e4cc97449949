// The cost values of a 2D costmap, as costmap_2d defines them, and the inflation law that
// turns a distance to the nearest obstacle into a cost.
#pragma once

#include <cmath>
#include <cstdint>

namespace veer::core {

/// Nothing is known about the cell.
inline constexpr uint8_t kNoInformation = 255;
/// An obstacle is in the cell.
inline constexpr uint8_t kLethalObstacle = 254;
/// An obstacle is within the footprint's inscribed radius of the cell's centre: a robot
/// centred there collides whatever its heading.
inline constexpr uint8_t kInscribedInflatedObstacle = 253;
/// No obstacle near enough to matter.
inline constexpr uint8_t kFreeSpace = 0;

/// The cost of a cell at some distance from the nearest lethal cell, as costmap_2d's
/// InflationLayer::computeCost within the inflation radius: kLethalObstacle at distance 0;
/// kFreeSpace beyond `inflation_radius`; within it, kInscribedInflatedObstacle up to
/// `inscribed_radius`, then (kInscribedInflatedObstacle - 1) * exp(-cost_scaling_factor *
/// (distance - inscribed_radius)) truncated to an integer. Distances are in metres between
/// cell centres.
struct InflationLaw {
  double inscribed_radius{0.0};     ///< Metres; the footprint's inscribed radius.
  double inflation_radius{0.55};    ///< Metres; costs reach this far from an obstacle.
  double cost_scaling_factor{10.0};  ///< 1/metres; how fast the cost decays.

  /// The cost at `distance` metres from the nearest lethal cell.
  uint8_t cost(double distance) const {
    if (distance <= 0.0) return kLethalObstacle;
    if (distance > inflation_radius) return kFreeSpace;
    if (distance <= inscribed_radius) return kInscribedInflatedObstacle;
    const double factor = std::exp(-cost_scaling_factor * (distance - inscribed_radius));
    return static_cast<uint8_t>((kInscribedInflatedObstacle - 1) * factor);
  }
};

}  // namespace veer::core
