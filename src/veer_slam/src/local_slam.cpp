#include "veer_slam/local_slam.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace veer::slam {

std::string LocalSlamConfig::validate() const {
  if (const std::string bad = submap.validate(); !bad.empty()) return bad;
  if (scans_per_submap < 1) return "scans_per_submap must be positive";
  if (!(laser_min_range >= 0.0 && laser_min_range < laser_max_range)) {
    return "need 0 <= laser_min_range < laser_max_range";
  }
  if (min_valid_beams < 3) return "min_valid_beams must be at least 3";
  if (iterations_per_level < 1) return "iterations_per_level must be positive";
  if (!(insert_distance >= 0.0 && insert_angle >= 0.0)) return "insertion thresholds must be >= 0";
  return "";
}

LocalSlam::LocalSlam(const LocalSlamConfig& config) : config_(config) {
  if (const std::string bad = config_.validate(); !bad.empty()) {
    throw std::invalid_argument("LocalSlamConfig: " + bad);
  }
}

std::vector<Eigen::Vector2d> LocalSlam::scan_points(const LaserScan2D& scan) const {
  return scan_points_in_range(scan, config_.laser_min_range, config_.laser_max_range);
}

void LocalSlam::insert(const Pose2D& pose, LocalStep& step) {
  const int n = config_.scans_per_submap;
  if (active_.empty() || active_.back()->num_scans() == n) {
    active_.push_back(std::make_shared<Submap>(next_submap_id_++, pose, config_.submap));
    step.new_submap = active_.back();
  }
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  std::vector<Eigen::Vector2d> hits(step.points.size());
  for (std::size_t i = 0; i < step.points.size(); ++i) {
    const Eigen::Vector2d& q = step.points[i];
    hits[i] = {pose.x + c * q.x() - s * q.y(), pose.y + s * q.x() + c * q.y()};
  }
  for (auto& submap : active_) {
    submap->insert({pose.x, pose.y}, hits);
    step.submaps.push_back(submap->id());
  }
  if (active_.front()->num_scans() >= 2 * n) {
    active_.front()->finish();
    step.finished_submap = active_.front();
    active_.pop_front();
  }
  last_insert_pose_ = pose;
  step.inserted = true;
  ++insertions_;
}

LocalStep LocalSlam::process(const LaserScan2D& scan, const std::optional<Pose2D>& odometry) {
  LocalStep out;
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

  out.points = scan_points(scan);
  if (static_cast<int>(out.points.size()) < config_.min_valid_beams) {
    std::ostringstream m;
    m << "scan has " << out.points.size() << " usable beams, fewer than min_valid_beams "
      << config_.min_valid_beams << ": not matched, not inserted";
    if (!out.warning.empty()) m << "; " << out.warning;
    out.warning = m.str();
    out.points.clear();
    pose_ = out.pose = guess;
    return out;
  }

  if (active_.empty()) {  // the first usable scan starts the first submap
    pose_ = out.pose = guess;
    insert(pose_, out);
    return out;
  }

  const Submap& target = *active_.front();
  Pose2D estimate = guess;
  const MatchPrior prior{guess, config_.odometry_translation_weight, config_.odometry_rotation_weight};
  const bool use_prior = out.odometry_used && (prior.translation_weight > 0.0 ||
                                               prior.rotation_weight > 0.0);
  for (int l = static_cast<int>(target.levels().size()) - 1; l >= 0; --l) {
    estimate = match_scan(target.levels()[l], out.points, estimate, config_.iterations_per_level,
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
  pose_ = out.pose = estimate;
  const Pose2D moved = last_insert_pose_->between(pose_);
  if (moved.norm() >= config_.insert_distance || std::abs(moved.theta) >= config_.insert_angle) {
    insert(pose_, out);
  } else {
    out.points.clear();
  }
  return out;
}

}  // namespace veer::slam
