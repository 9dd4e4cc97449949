// Feeds a CARMEN log through Amcl scan by scan (lockstep, no clock) on a given map and
// compares the trajectory with the log's corrected poses.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "veer_localization/amcl.hpp"
#include "veer_localization/carmen_log.hpp"
#include "veer_localization/trajectory_error.hpp"

namespace veer::localization {

/// A CARMEN FLASER scan as a RangeScan: n beams from -90 to +90 degrees inclusive; beams at or
/// past `max_range` are "no return" (the logs' SICK reads 81.8 or 50 m then).
RangeScan carmen_range_scan(const CarmenScan& scan, double max_range = 30.0);

struct AmclReplayOptions {
  bool global{false};        ///< Start with global localization, not at the first pose.
  std::size_t max_scans{0};  ///< 0: all.
  double max_range{30.0};
  double localized_within_m{0.5};  ///< Bound of AmclReplayResult::localized_from_scan.
  std::function<void(std::size_t line, const std::string& warning)> on_warning;
};

struct AmclReplayResult {
  std::vector<Pose2D> estimate, reference, odometry;  ///< One a scan, map frame.
  std::vector<double> timestamps;
  TrajectoryError error;
  double unaligned_rmse_m{0.0};  ///< Against the reference without alignment (same frame).
  std::size_t scans{0}, updates{0}, warnings{0};
  std::size_t lost_updates{0};  ///< Updates after which the filter judged itself lost.
  std::vector<double> fit;      ///< AmclStep::fit of each scan (-1: no update).
  /// The first scan from which every estimate is within options.localized_within_m of the
  /// reference (unaligned), or -1: when a global start found the robot for good.
  long localized_from_scan{-1};
  double localized_rmse_m{0.0};  ///< Unaligned RMS error from localized_from_scan on (0: never).
};

/// Runs a fresh Amcl of `config` on `map` over `log`: initialised at the first scan's
/// reference pose (0.1 m, 0.05 rad standard deviations) unless `options.global`. The estimate
/// at each scan is map_from_odom * odometry. Throws std::runtime_error without odometry.
AmclReplayResult replay_amcl(const CarmenLog& log, const OccupancyMap& map,
                             const AmclConfig& config, const AmclReplayOptions& options = {});

}  // namespace veer::localization
