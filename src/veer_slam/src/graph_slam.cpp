#include "veer_slam/graph_slam.hpp"

#include <stdexcept>

namespace veer::slam {

std::string GraphSlamConfig::validate() const {
  if (const std::string bad = local.validate(); !bad.empty()) return bad;
  return global.validate();
}

GraphSlam::GraphSlam(const GraphSlamConfig& config)
    : config_(config), local_(config.local), global_(std::make_unique<GlobalSlam>(config.global)) {}

GraphSlam::GraphSlam(const GraphSlamConfig& config, std::unique_ptr<GlobalSlam> loaded)
    : config_(config), local_(config.local), global_(std::move(loaded)) {
  if (!global_) throw std::invalid_argument("GraphSlam: no loaded graph");
  global_->resume(Pose2D{});
  local_.set_next_submap_id(static_cast<int>(global_->num_submaps()));
}

LocalStep GraphSlam::process(const LaserScan2D& scan, const std::optional<Pose2D>& odometry) {
  LocalStep step = local_.process(scan, odometry);
  if (step.new_submap) global_->add_submap(step.new_submap);
  int node = scans_.empty() ? -1 : scans_.back().node;
  if (step.inserted) node = global_->add_node(step.pose, step.points, step.submaps);
  if (step.finished_submap) global_->finish_submap(step.finished_submap->id());
  scans_.push_back({step.pose, node});
  return step;
}

std::vector<Pose2D> GraphSlam::trajectory() const {
  std::vector<Pose2D> out;
  out.reserve(scans_.size());
  for (const auto& s : scans_) {
    out.push_back(s.node < 0 ? s.local_pose : global_->global_pose(s.node, s.local_pose));
  }
  return out;
}

Pose2D GraphSlam::pose() const {
  if (scans_.empty()) return local_.pose();
  const ScanRecord& s = scans_.back();
  return s.node < 0 ? s.local_pose : global_->global_pose(s.node, s.local_pose);
}

veer::localization::OccupancyMap GraphSlam::occupancy_map(int margin) const {
  return assemble_map(global_->submaps(), config_.local.submap.resolution, margin);
}

}  // namespace veer::slam
