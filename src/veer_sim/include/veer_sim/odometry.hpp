// Wheel odometry: the robot's own estimate of its motion, with noise and slip.
#pragma once

#include <random>

#include "veer_sim/world.hpp"

namespace veer::sim {

/// Noise of the measured velocities. Each step the measured v is
/// v_true * (1 - slip_fraction) plus Gaussian noise of stddev v_stddev_per_mps * |v_true|,
/// and the measured w is w_true plus Gaussian noise of stddev w_stddev_per_radps * |w_true|.
struct OdometryNoise {
  double v_stddev_per_mps{0.0};
  double w_stddev_per_radps{0.0};
  double slip_fraction{0.0};  // Systematic under-reading of translation, e.g. 0.02.
};

/// Integrates the measured velocities into a pose in the odom frame, which starts at the
/// identity.
class OdometryModel {
 public:
  explicit OdometryModel(OdometryNoise noise = {}) : noise_(noise) {}

  /// Takes the true motion of one step (constant v_true, w_true for dt seconds), draws the
  /// measured velocities and moves the odometry pose along their arc.
  void update(double v_true, double w_true, double dt, std::mt19937_64& rng);

  /// Back to the identity pose, zero velocities and zero distance.
  void reset();

  const Pose2D& pose() const { return pose_; }
  double v() const { return v_; }
  double w() const { return w_; }
  /// The measured path length so far (the sum of |v| * dt).
  double distance() const { return distance_; }
  const OdometryNoise& noise() const { return noise_; }

 private:
  OdometryNoise noise_;
  Pose2D pose_;
  double v_{0.0};
  double w_{0.0};
  double distance_{0.0};
};

}  // namespace veer::sim
