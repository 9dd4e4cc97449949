#include "veer_slam/scan_matcher.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace veer::slam {

namespace {

using veer::localization::normalize_angle;

// The difference pose - prior (x, y, wrapped theta).
Eigen::Vector3d prior_error(const Pose2D& pose, const MatchPrior& prior) {
  return {pose.x - prior.pose.x, pose.y - prior.pose.y, normalize_angle(pose.theta - prior.pose.theta)};
}

Eigen::Vector3d prior_weights(const MatchPrior& prior) {
  const double t = prior.translation_weight * prior.translation_weight;
  const double r = prior.rotation_weight * prior.rotation_weight;
  return {t, t, r};
}

// The cost at `pose`: mean (1 - M)^2 plus the prior term.
double cost(const LogOddsGrid& grid, const std::vector<Eigen::Vector2d>& points,
            const Pose2D& pose, const MatchPrior* prior) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  double sum = 0.0;
  for (const auto& q : points) {
    const double r =
        1.0 - grid.interpolate({pose.x + c * q.x() - s * q.y(), pose.y + s * q.x() + c * q.y()});
    sum += r * r;
  }
  double total = points.empty() ? 0.0 : sum / static_cast<double>(points.size());
  if (prior != nullptr) {
    const Eigen::Vector3d e = prior_error(pose, *prior);
    total += e.cwiseProduct(e).dot(prior_weights(*prior));
  }
  return total;
}

// H and b of the normal equations at `pose`; returns the mean occupancy of the end points.
double accumulate(const LogOddsGrid& grid, const std::vector<Eigen::Vector2d>& points,
                  const Pose2D& pose, const MatchPrior* prior, Eigen::Matrix3d& h,
                  Eigen::Vector3d& b) {
  h.setZero();
  b.setZero();
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  double sum = 0.0;
  for (const auto& q : points) {
    const Eigen::Vector2d w(pose.x + c * q.x() - s * q.y(), pose.y + s * q.x() + c * q.y());
    Eigen::Vector2d g;
    const double m = grid.interpolate(w, &g);
    sum += m;
    const double r = 1.0 - m;
    // dM/dtheta through the rotated point.
    const double dth = g.x() * (-s * q.x() - c * q.y()) + g.y() * (c * q.x() - s * q.y());
    const Eigen::Vector3d j(g.x(), g.y(), dth);
    h.noalias() += j * j.transpose();
    b.noalias() += j * r;
  }
  if (points.empty()) return 0.0;
  const double inv_n = 1.0 / static_cast<double>(points.size());
  h *= inv_n;
  b *= inv_n;
  if (prior != nullptr) {
    const Eigen::Vector3d w = prior_weights(*prior);
    h.diagonal() += w;
    b -= w.cwiseProduct(prior_error(pose, *prior));
  }
  return sum * inv_n;
}

}  // namespace

MatchResult match_scan(const LogOddsGrid& grid, const std::vector<Eigen::Vector2d>& points,
                       const Pose2D& initial, int max_iterations, const MatchPrior* prior) {
  MatchResult out;
  out.pose = initial;
  Eigen::Matrix3d h;
  Eigen::Vector3d b;
  double current = cost(grid, points, out.pose, prior);
  for (int it = 0; it < max_iterations; ++it) {
    accumulate(grid, points, out.pose, prior, h, b);
    if (std::abs(h.determinant()) < 1e-18) break;  // no structure to match against
    Eigen::Vector3d step = h.ldlt().solve(b);
    if (!step.allFinite()) break;
    // Plain Gauss-Newton overshoots on the piecewise-bilinear surface: halve a step that
    // does not lower the cost, up to four times, and stop when none does.
    bool improved = false;
    for (int halvings = 0; halvings < 5 && !improved; ++halvings, step *= 0.5) {
      const Pose2D trial{out.pose.x + step.x(), out.pose.y + step.y(),
                         normalize_angle(out.pose.theta + step.z())};
      const double c = cost(grid, points, trial, prior);
      if (c < current) {
        out.pose = trial;
        current = c;
        improved = true;
      }
    }
    out.iterations = it + 1;
    if (!improved || (step.head<2>().norm() < 1e-4 && std::abs(step.z()) < 1e-4)) break;
  }
  out.mean_occupancy = accumulate(grid, points, out.pose, prior, h, b);
  out.hessian = h;
  return out;
}

}  // namespace veer::slam
