// A planar pose: position and heading in the costmap's frame.
#pragma once

#include "veer_core/pose2d.hpp"

namespace veer::planner {

/// The pose of base_link in the costmap's frame: metres and radians (yaw counter-clockwise
/// from the frame's x axis).
using Pose2D = veer::core::Pose2D;

}  // namespace veer::planner
