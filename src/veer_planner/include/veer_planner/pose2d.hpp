// A planar pose: position and heading in the costmap's frame.
#pragma once

namespace veer::planner {

/// The pose of base_link in the costmap's frame: metres and radians (yaw counter-clockwise
/// from the frame's x axis). (veer_core has no pose type yet; this one may move there.)
struct Pose2D {
  double x{0.0};
  double y{0.0};
  double yaw{0.0};
};

}  // namespace veer::planner
