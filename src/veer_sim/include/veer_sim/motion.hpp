// Where a moving obstacle is at a given time.
#pragma once

#include <Eigen/Core>

#include "veer_sim/world.hpp"

namespace veer::sim {

/// The obstacle's centre at time t (seconds from the start of the run). It waits at the
/// first waypoint until start_time_s, then moves at `speed` along the waypoints: Once stops
/// at the last one, Loop goes on from the last back to the first and round again, PingPong
/// goes back and forth along them. A zero-length path or zero speed stays at the first.
Eigen::Vector2d dynamic_obstacle_center(const DynamicObstacle& obstacle, double t);

}  // namespace veer::sim
