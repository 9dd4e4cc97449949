#pragma once
// A pose in the plane: the one planar pose type the algorithm packages share.

namespace veer::core {

struct Pose2D {
  double x{0.0};
  double y{0.0};
  double yaw{0.0};  // [rad]
};

}  // namespace veer::core
