#include "veer_localization/amcl_replay.hpp"

#include <cmath>
#include <stdexcept>

namespace veer::localization {

RangeScan carmen_range_scan(const CarmenScan& s, double max_range) {
  RangeScan scan;
  scan.ranges = s.ranges;
  scan.angle_min = -M_PI / 2;
  scan.angle_increment = s.ranges.size() > 1 ? M_PI / static_cast<double>(s.ranges.size() - 1) : 0.0;
  scan.range_min = 0.0;
  scan.range_max = max_range;
  return scan;
}

AmclReplayResult replay_amcl(const CarmenLog& log, const OccupancyMap& map,
                             const AmclConfig& config, const AmclReplayOptions& options) {
  const std::size_t n = options.max_scans > 0 ? std::min(options.max_scans, log.scans.size())
                                              : log.scans.size();
  if (n < 2) throw std::runtime_error("the log has fewer than 2 scans");
  if (!log.scans.front().has_odometry) throw std::runtime_error("the log has no odometry");
  Amcl amcl(config, map);
  if (options.global) {
    amcl.global_localization();
  } else {
    amcl.initialize(log.scans.front().reference,
                    Eigen::Vector3d(0.1 * 0.1, 0.1 * 0.1, 0.05 * 0.05).asDiagonal());
  }
  AmclReplayResult r;
  for (std::size_t i = 0; i < n; ++i) {
    const CarmenScan& s = log.scans[i];
    const AmclStep step = amcl.update(s.odometry, carmen_range_scan(s, options.max_range));
    if (!step.warning.empty()) {
      ++r.warnings;
      if (options.on_warning) options.on_warning(s.line, step.warning);
    }
    if (step.updated) ++r.updates;
    if (step.updated && step.lost) ++r.lost_updates;
    r.fit.push_back(step.fit);
    const Pose2D e = amcl.map_from_odom() * s.odometry;
    r.estimate.push_back(e);
    r.reference.push_back(s.reference);
    r.odometry.push_back(s.odometry);
    r.timestamps.push_back(s.timestamp);
    const double e2 = std::pow(e.x - s.reference.x, 2) + std::pow(e.y - s.reference.y, 2);
    if (e2 >= options.localized_within_m * options.localized_within_m) {
      r.localized_from_scan = -1;
    } else if (r.localized_from_scan < 0) {
      r.localized_from_scan = static_cast<long>(i);
    }
  }
  r.scans = n;
  if (r.localized_from_scan >= 0) {
    double tail = 0.0;
    for (std::size_t i = static_cast<std::size_t>(r.localized_from_scan); i < n; ++i) {
      tail += std::pow(r.estimate[i].x - r.reference[i].x, 2) +
              std::pow(r.estimate[i].y - r.reference[i].y, 2);
    }
    r.localized_rmse_m = std::sqrt(tail / static_cast<double>(n - r.localized_from_scan));
  }
  r.unaligned_rmse_m = unaligned_rmse(r.estimate, r.reference);
  r.error = trajectory_error(r.estimate, r.reference);
  return r;
}

}  // namespace veer::localization
