#include "veer_slam/hector_slam.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace veer::slam {

std::string HectorSlamConfig::validate() const {
  if (!(resolution > 0.0)) return "resolution must be positive";
  if (levels < 1 || levels > 8) return "levels must be 1..8";
  if (!(map_size > resolution * std::pow(2.0, levels))) return "map_size is too small";
  if (map_size / resolution > 20000) return "map_size / resolution exceeds 20000 cells";
  if (!(laser_min_range >= 0.0 && laser_min_range < laser_max_range)) {
    return "need 0 <= laser_min_range < laser_max_range";
  }
  if (min_valid_beams < 3) return "min_valid_beams must be at least 3";
  if (!(update.free_log_odds < 0.0f && update.occupied_log_odds > 0.0f)) {
    return "free log-odds must be negative and occupied positive";
  }
  return "";
}

HectorSlam::HectorSlam(const HectorSlamConfig& config) : config_(config) {
  if (const std::string bad = config_.validate(); !bad.empty()) {
    throw std::invalid_argument("HectorSlamConfig: " + bad);
  }
  make_levels({0.0, 0.0});
}

void HectorSlam::make_levels(const Eigen::Vector2d& centre) {
  levels_.clear();
  for (int l = 0; l < config_.levels; ++l) {
    const double res = config_.resolution * std::pow(2.0, l);
    const int cells = static_cast<int>(std::ceil(config_.map_size / res));
    // Corners on multiples of the coarsest cell, so that the levels' cells nest.
    const double coarsest = config_.resolution * std::pow(2.0, config_.levels - 1);
    const Eigen::Vector2d corner =
        ((centre.array() - 0.5 * cells * res) / coarsest).floor() * coarsest;
    levels_.emplace_back(res, cells, cells, corner);
  }
}

void HectorSlam::set_initial_pose(const Pose2D& pose) {
  pose_ = pose;
  if (map_updates_ == 0) make_levels({pose.x, pose.y});
}

std::vector<Eigen::Vector2d> scan_points_in_range(const LaserScan2D& scan, double min_range,
                                                  double max_range) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(scan.ranges.size());
  const double lo = std::max(min_range, scan.range_min);
  const double hi = scan.range_max > 0.0 ? std::min(max_range, scan.range_max) : max_range;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    // A reading at the sensor's maximum is "no return", not an obstacle.
    if (!std::isfinite(r) || r < lo || r >= hi) continue;
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    points.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return points;
}

std::optional<Pose2D> odometry_guess(const Pose2D& pose, const Pose2D& last_odometry,
                                     const Pose2D& odometry, double max_step_m,
                                     double max_step_rad, std::string& warning) {
  const Pose2D step = last_odometry.between(odometry);
  if (!std::isfinite(step.x) || !std::isfinite(step.y) || !std::isfinite(step.theta) ||
      step.norm() > max_step_m || std::abs(step.theta) > max_step_rad) {
    std::ostringstream m;
    m << "odometry jump of " << step.norm() << " m, " << step.theta
      << " rad since the last scan (limits " << max_step_m << " m, " << max_step_rad
      << " rad): odometry ignored for this scan";
    warning = m.str();
    return std::nullopt;
  }
  return pose * step;
}

std::vector<Eigen::Vector2d> HectorSlam::scan_points(const LaserScan2D& scan) const {
  return scan_points_in_range(scan, config_.laser_min_range, config_.laser_max_range);
}

SlamStep HectorSlam::process(const LaserScan2D& scan, const std::optional<Pose2D>& odometry) {
  SlamStep out;
  ++scans_;
  Pose2D guess = pose_;
  if (odometry && last_odometry_) {
    if (const auto g = odometry_guess(pose_, *last_odometry_, *odometry, config_.max_odom_step_m,
                                      config_.max_odom_step_rad, out.warning)) {
      guess = *g;
      out.odometry_used = true;
    }
  }
  if (odometry) last_odometry_ = odometry;

  const std::vector<Eigen::Vector2d> points = scan_points(scan);
  if (static_cast<int>(points.size()) < config_.min_valid_beams) {
    std::ostringstream m;
    m << "scan has " << points.size() << " usable beams, fewer than min_valid_beams "
      << config_.min_valid_beams << ": not matched, map not updated";
    if (!out.warning.empty()) m << "; " << out.warning;
    out.warning = m.str();
    pose_ = guess;
    out.pose = pose_;
    return out;
  }

  std::vector<Eigen::Vector2d> hits(points.size());
  auto update_map = [&](const Pose2D& at) {
    const double c = std::cos(at.theta), s = std::sin(at.theta);
    for (std::size_t i = 0; i < points.size(); ++i) {
      hits[i] = {at.x + c * points[i].x() - s * points[i].y(),
                 at.y + s * points[i].x() + c * points[i].y()};
    }
    for (auto& level : levels_) level.update({at.x, at.y}, hits, config_.update);
    last_update_pose_ = at;
    ++map_updates_;
    out.map_updated = true;
  };

  if (map_updates_ == 0) {  // the first usable scan starts the map
    pose_ = guess;
    update_map(pose_);
    out.pose = pose_;
    return out;
  }

  Pose2D estimate = guess;
  MatchPrior prior{guess, config_.odometry_translation_weight, config_.odometry_rotation_weight};
  const bool use_prior = out.odometry_used && (prior.translation_weight > 0.0 ||
                                               prior.rotation_weight > 0.0);
  for (int l = config_.levels - 1; l >= 0; --l) {
    estimate = match_scan(levels_[l], points, estimate, config_.iterations_per_level,
                          use_prior ? &prior : nullptr)
                   .pose;
  }
  const Pose2D correction = guess.between(estimate);
  if (out.odometry_used && (correction.norm() > config_.max_correction_m ||
                            std::abs(correction.theta) > config_.max_correction_rad)) {
    std::ostringstream m;
    m << "scan match moved the odometry guess by " << correction.norm() << " m, "
      << correction.theta << " rad (limits " << config_.max_correction_m << " m, "
      << config_.max_correction_rad << " rad): match rejected, odometry kept";
    out.warning = out.warning.empty() ? m.str() : out.warning + "; " + m.str();
    estimate = guess;
  } else {
    out.matched = true;
  }
  pose_ = estimate;
  const Pose2D moved = last_update_pose_.between(pose_);
  if (moved.norm() >= config_.map_update_distance ||
      std::abs(moved.theta) >= config_.map_update_angle) {
    update_map(pose_);
  }
  out.pose = pose_;
  return out;
}

void HectorSlam::integrate_at(const LaserScan2D& scan, const Pose2D& pose) {
  const std::vector<Eigen::Vector2d> points = scan_points(scan);
  std::vector<Eigen::Vector2d> hits;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  for (const auto& q : points) {
    hits.emplace_back(pose.x + c * q.x() - s * q.y(), pose.y + s * q.x() + c * q.y());
  }
  for (auto& level : levels_) level.update({pose.x, pose.y}, hits, config_.update);
  pose_ = last_update_pose_ = pose;
  ++scans_;
  ++map_updates_;
}

veer::localization::OccupancyMap HectorSlam::occupancy_map(int margin) const {
  const LogOddsGrid& g = levels_.front();
  veer::localization::OccupancyMap map;
  map.resolution = g.resolution();
  Eigen::Vector2i lo = g.known_min(), hi = g.known_max();
  if (lo.x() > hi.x()) {  // nothing known yet: a small unknown map around the origin
    lo = g.cell_of({0.0, 0.0}) - Eigen::Vector2i(margin, margin);
    hi = lo + Eigen::Vector2i(2 * margin, 2 * margin);
  } else {
    lo -= Eigen::Vector2i(margin, margin);
    hi += Eigen::Vector2i(margin, margin);
  }
  lo = lo.cwiseMax(Eigen::Vector2i(0, 0));
  hi = hi.cwiseMin(Eigen::Vector2i(g.width() - 1, g.height() - 1));
  map.width = hi.x() - lo.x() + 1;
  map.height = hi.y() - lo.y() + 1;
  map.origin = {g.origin().x() + lo.x() * g.resolution(), g.origin().y() + lo.y() * g.resolution(),
                0.0};
  map.data.resize(static_cast<std::size_t>(map.width) * map.height);
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      const int gx = lo.x() + x, gy = lo.y() + y;
      map.data[static_cast<std::size_t>(y) * map.width + x] =
          g.known(gx, gy) ? static_cast<int8_t>(std::lround(100.0 * g.probability(gx, gy)))
                          : int8_t{-1};
    }
  }
  return map;
}

}  // namespace veer::slam
