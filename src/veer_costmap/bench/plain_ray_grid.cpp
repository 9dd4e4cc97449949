#include "plain_ray_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "veer_costmap/grid_ray.hpp"

namespace veer::costmap::bench {
namespace {

float logit(double p) { return static_cast<float>(std::log(p / (1.0 - p))); }

}  // namespace

PlainRayGrid::PlainRayGrid(const ObstacleLayerConfig& config, const core::GridGeometry& window)
    : config_(config),
      window_(window),
      hit_(logit(config.hit_probability)),
      miss_(logit(config.miss_probability)),
      min_(logit(config.clamping_min)),
      max_(logit(config.clamping_max)),
      threshold_(logit(config.occupancy_threshold)) {
  const std::size_t n = window.cell_count();
  log_odds_.assign(n, 0.0f);
  known_.assign(n, 0);
  state_.assign(n, static_cast<uint8_t>(ObstacleLayer::Column::Unknown));
  stamp_.assign(n, 0);
  verdict_.assign(n, 0);
}

void PlainRayGrid::insert_scan(const LaserScan& scan, const Eigen::Isometry3d& global_from_sensor,
                               std::vector<std::size_t>& changed) {
  if (directions_.size() != scan.ranges.size()) {
    directions_.resize(scan.ranges.size());
    for (std::size_t i = 0; i < directions_.size(); ++i) {
      const double a = scan.angle_min + i * scan.angle_increment;
      directions_[i] = {std::cos(a), std::sin(a)};
    }
  }
  const Eigen::Vector3d o = global_from_sensor.translation();
  const Eigen::Matrix2d planar = global_from_sensor.linear().topLeftCorner<2, 2>();
  const double inv_res = 1.0 / window_.resolution;
  const double gx = (o.x() - window_.origin.x()) * inv_res;
  const double gy = (o.y() - window_.origin.y()) * inv_res;
  const int nx = window_.size_x, ny = window_.size_y;
  ++generation_;
  touched_.clear();
  auto collect = [&](int mx, int my, uint8_t verdict) {
    const std::size_t i = static_cast<std::size_t>(my) * nx + mx;
    if (stamp_[i] != generation_) {
      stamp_[i] = generation_;
      verdict_[i] = verdict;
      touched_.push_back(i);
    } else if (verdict) {
      verdict_[i] = 1;
    }
  };
  for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
    const double r = scan.ranges[b];
    if (std::isnan(r) || r == -std::numeric_limits<double>::infinity()) continue;
    const bool no_return = r == std::numeric_limits<double>::infinity();
    if (!no_return && (r < scan.range_min || r > scan.range_max)) continue;
    const Eigen::Vector2d d = planar * directions_[b] * inv_res;
    const double clear_length = std::min(r, config_.raytrace_max_range);
    trace_segment(gx, gy, gx + clear_length * d.x(), gy + clear_length * d.y(), nx, ny,
                  clear_length < r, [&](int mx, int my) { collect(mx, my, 0); });
    if (!no_return && r <= config_.obstacle_max_range) {
      const double ex = gx + r * d.x(), ey = gy + r * d.y();
      if (ex >= 0.0 && ey >= 0.0 && ex < nx && ey < ny) {
        collect(static_cast<int>(ex), static_cast<int>(ey), 1);
      }
    }
  }
  for (const std::size_t i : touched_) {
    float& l = log_odds_[i];
    l = std::clamp(l + (verdict_[i] ? hit_ : miss_), min_, max_);
    const uint8_t now = static_cast<uint8_t>(l >= threshold_ ? ObstacleLayer::Column::Occupied
                                                             : ObstacleLayer::Column::Free);
    if (state_[i] != now) {
      state_[i] = now;
      changed.push_back(i);
    }
  }
}

}  // namespace veer::costmap::bench
