#include "veer_slam/submap.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace veer::slam {

std::string SubmapConfig::validate() const {
  if (!(resolution > 0.0)) return "submap resolution must be positive";
  if (levels < 1 || levels > 8) return "submap levels must be 1..8";
  if (!(size > resolution * std::pow(2.0, levels))) return "submap size is too small";
  if (size / resolution > 20000) return "submap size / resolution exceeds 20000 cells";
  if (!(update.free_log_odds < 0.0f && update.occupied_log_odds > 0.0f)) {
    return "free log-odds must be negative and occupied positive";
  }
  return "";
}

Submap::Submap(int id, const Pose2D& local_pose, const SubmapConfig& config)
    : id_(id), local_pose_(local_pose), update_(config.update), pack_finished_(config.pack_finished) {
  if (const std::string bad = config.validate(); !bad.empty()) {
    throw std::invalid_argument("SubmapConfig: " + bad);
  }
  // Corners on multiples of the coarsest cell, so that the levels' cells nest.
  const double coarsest = config.resolution * std::pow(2.0, config.levels - 1);
  const Eigen::Vector2d centre(local_pose.x, local_pose.y);
  for (int l = 0; l < config.levels; ++l) {
    const double res = config.resolution * std::pow(2.0, l);
    const int cells = static_cast<int>(std::ceil(config.size / res));
    const Eigen::Vector2d corner =
        ((centre.array() - 0.5 * cells * res) / coarsest).floor() * coarsest;
    levels_.emplace_back(res, cells, cells, corner);
  }
}

Submap::Submap(int id, const Pose2D& local_pose, std::vector<LogOddsGrid> levels, int num_scans)
    : id_(id), local_pose_(local_pose), levels_(std::move(levels)), num_scans_(num_scans), finished_(true) {
  if (levels_.empty()) throw std::invalid_argument("Submap: no levels");
  for (auto& level : levels_) level.pack();
}

void Submap::insert(const Eigen::Vector2d& sensor, const std::vector<Eigen::Vector2d>& hits) {
  if (finished_) throw std::logic_error("Submap::insert: submap " + std::to_string(id_) + " is finished");
  for (auto& level : levels_) level.update(sensor, hits, update_);
  ++num_scans_;
}

void Submap::finish() {
  if (finished_) return;
  // Global SLAM refines closures on the two finest levels; the coarser ones served matching.
  if (levels_.size() > 2) levels_.erase(levels_.begin() + 2, levels_.end());
  for (auto& level : levels_) {
    level = level.cropped(level.known_min(), level.known_max());
    if (pack_finished_) level.pack();
  }
  finished_ = true;
}

std::size_t Submap::memory_bytes() const {
  std::size_t bytes = 0;
  for (const auto& level : levels_) bytes += level.memory_bytes();
  return bytes;
}

}  // namespace veer::slam
