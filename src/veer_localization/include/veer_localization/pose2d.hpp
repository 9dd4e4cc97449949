// A planar rigid transform (x, y, theta) with composition, inverse and angle wrapping.
#pragma once

#include <cmath>

namespace veer::localization {

/// Wraps `angle` (rad) into (-pi, pi].
inline double normalize_angle(double angle) {
  return std::atan2(std::sin(angle), std::cos(angle));
}

/// A pose in the plane (metres, radians counter-clockwise), also the transform from its own
/// frame to its parent's: named by frames where used, e.g. `map_from_odom`.
struct Pose2D {
  double x{0.0};
  double y{0.0};
  double theta{0.0};

  /// `*this` followed by `b` (b expressed in this pose's frame).
  Pose2D operator*(const Pose2D& b) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * b.x - s * b.y, y + s * b.x + c * b.y, normalize_angle(theta + b.theta)};
  }
  Pose2D inverse() const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {-c * x - s * y, s * x - c * y, normalize_angle(-theta)};
  }
  /// The motion from `*this` to `to`, in this pose's frame.
  Pose2D between(const Pose2D& to) const { return inverse() * to; }
  double norm() const { return std::hypot(x, y); }
};

}  // namespace veer::localization
