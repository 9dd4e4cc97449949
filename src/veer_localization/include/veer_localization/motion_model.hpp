// The odometry motion model of a differential drive (Thrun et al., Probabilistic Robotics,
// table 5.6, as Nav2's nav2_amcl DifferentialMotionModel): the odometry step is split into
// rotate, translate, rotate, each perturbed with noise set by alpha1..alpha4.
#pragma once

#include <random>

#include "veer_localization/pose2d.hpp"

namespace veer::localization {

struct DiffDriveNoise {
  double alpha1{0.2};  ///< Rotation noise from rotation.
  double alpha2{0.2};  ///< Rotation noise from translation.
  double alpha3{0.2};  ///< Translation noise from translation.
  double alpha4{0.2};  ///< Translation noise from rotation.
};

/// The three parts of the step from `odom_before` to `odom_after` (odometry frame).
struct OdometryStep {
  double rot1{0.0}, trans{0.0}, rot2{0.0};
};
OdometryStep decompose(const Pose2D& odom_before, const Pose2D& odom_after);

/// Samples the pose after the step from `pose` (map frame). A backward step's rotations are
/// measured against the reverse heading, as Nav2 does, so reversing is not read as a half turn.
Pose2D sample_motion(const Pose2D& pose, const Pose2D& odom_before, const Pose2D& odom_after,
                     const DiffDriveNoise& noise, std::mt19937& rng);

}  // namespace veer::localization
