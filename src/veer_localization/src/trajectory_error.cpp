#include "veer_localization/trajectory_error.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace veer::localization {

TrajectoryError trajectory_error(const std::vector<Pose2D>& estimate,
                                 const std::vector<Pose2D>& reference, double rpe_distance_m,
                                 double rpe_angle_rad) {
  if (estimate.size() != reference.size()) {
    throw std::invalid_argument("trajectory_error: estimate and reference differ in length");
  }
  const std::size_t n = estimate.size();
  if (n < 2) throw std::invalid_argument("trajectory_error: need at least 2 poses");
  TrajectoryError e;
  // Dynamic sizes: GCC 12 warns falsely inside Eigen 3.4's umeyama for fixed 2-row input.
  Eigen::MatrixXd src(2, n), dst(2, n);
  for (std::size_t i = 0; i < n; ++i) {
    src.col(i) << estimate[i].x, estimate[i].y;
    dst.col(i) << reference[i].x, reference[i].y;
  }
  const Eigen::MatrixXd t = Eigen::umeyama(src, dst, false);
  e.reference_from_estimate = {t(0, 2), t(1, 2), std::atan2(t(1, 0), t(0, 0))};
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = t.block<2, 2>(0, 0) * src.col(i) + t.block<2, 1>(0, 2);
    const double d = (a - dst.col(i)).norm();
    sum += d * d;
    e.ate_max_m = std::max(e.ate_max_m, d);
  }
  e.ate_rmse_m = std::sqrt(sum / static_cast<double>(n));

  double sum_t = 0.0, sum_r = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    double travelled = 0.0, turned = 0.0;
    bool trans_done = false, rot_done = false;
    for (std::size_t j = i + 1; j < n && !(trans_done && rot_done); ++j) {
      const Pose2D step = reference[j - 1].between(reference[j]);
      travelled += step.norm();
      turned += std::abs(step.theta);
      const Pose2D err =
          reference[i].between(reference[j]).inverse() * estimate[i].between(estimate[j]);
      if (!trans_done && travelled >= rpe_distance_m) {
        sum_t += err.x * err.x + err.y * err.y;
        ++e.rpe_trans_pairs;
        trans_done = true;
      }
      if (!rot_done && turned >= rpe_angle_rad) {
        sum_r += err.theta * err.theta;
        ++e.rpe_rot_pairs;
        rot_done = true;
      }
    }
  }
  if (e.rpe_trans_pairs > 0) e.rpe_trans_m = std::sqrt(sum_t / e.rpe_trans_pairs);
  if (e.rpe_rot_pairs > 0) e.rpe_rot_rad = std::sqrt(sum_r / e.rpe_rot_pairs);
  return e;
}

double unaligned_rmse(const std::vector<Pose2D>& estimate, const std::vector<Pose2D>& reference) {
  if (estimate.empty()) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    sum += std::pow(estimate[i].x - reference.at(i).x, 2) + std::pow(estimate[i].y - reference.at(i).y, 2);
  }
  return std::sqrt(sum / static_cast<double>(estimate.size()));
}

}  // namespace veer::localization
