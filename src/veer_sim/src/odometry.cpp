#include "veer_sim/odometry.hpp"

#include <cmath>

#include "veer_sim/robot.hpp"

namespace veer::sim {
namespace {

// A Gaussian draw; no draw at all when the stddev is zero, so noiseless runs use no randomness.
double gaussian(double stddev, std::mt19937_64& rng) {
  if (!(stddev > 0.0)) return 0.0;
  return std::normal_distribution<double>(0.0, stddev)(rng);
}

}  // namespace

void OdometryModel::update(double v_true, double w_true, double dt, std::mt19937_64& rng) {
  v_ = v_true * (1.0 - noise_.slip_fraction) +
       gaussian(noise_.v_stddev_per_mps * std::abs(v_true), rng);
  w_ = w_true + gaussian(noise_.w_stddev_per_radps * std::abs(w_true), rng);
  if (!(dt > 0.0)) return;
  pose_ = integrate_arc(pose_, v_, w_, dt);
  distance_ += std::abs(v_) * dt;
}

void OdometryModel::reset() {
  pose_ = Pose2D{};
  v_ = 0.0;
  w_ = 0.0;
  distance_ = 0.0;
}

}  // namespace veer::sim
