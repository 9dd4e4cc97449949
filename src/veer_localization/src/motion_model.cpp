#include "veer_localization/motion_model.hpp"

#include <algorithm>
#include <cmath>

namespace veer::localization {

OdometryStep decompose(const Pose2D& a, const Pose2D& b) {
  OdometryStep s;
  const double dx = b.x - a.x, dy = b.y - a.y;
  s.trans = std::hypot(dx, dy);
  // Below 1 cm the direction of travel is noise: all the turn goes into rot2.
  s.rot1 = s.trans < 0.01 ? 0.0 : normalize_angle(std::atan2(dy, dx) - a.theta);
  s.rot2 = normalize_angle(b.theta - a.theta - s.rot1);
  return s;
}

Pose2D sample_motion(const Pose2D& pose, const Pose2D& odom_before, const Pose2D& odom_after,
                     const DiffDriveNoise& n, std::mt19937& rng) {
  const OdometryStep s = decompose(odom_before, odom_after);
  // Noise of a rotation against the nearer of forward and backward travel.
  auto bare = [](double r) { return std::min(std::abs(r), std::abs(normalize_angle(r - M_PI))); };
  const double r1 = bare(s.rot1), r2 = bare(s.rot2);
  auto gauss = [&rng](double variance) {
    if (variance <= 0.0) return 0.0;
    return std::normal_distribution<double>(0.0, std::sqrt(variance))(rng);
  };
  const double rot1 = s.rot1 - gauss(n.alpha1 * r1 * r1 + n.alpha2 * s.trans * s.trans);
  const double trans =
      s.trans - gauss(n.alpha3 * s.trans * s.trans + n.alpha4 * (r1 * r1 + r2 * r2));
  const double rot2 = s.rot2 - gauss(n.alpha1 * r2 * r2 + n.alpha2 * s.trans * s.trans);
  return {pose.x + trans * std::cos(pose.theta + rot1), pose.y + trans * std::sin(pose.theta + rot1),
          normalize_angle(pose.theta + rot1 + rot2)};
}

}  // namespace veer::localization
