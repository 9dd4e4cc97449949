// Feeds a CARMEN log through HectorSlam scan by scan (lockstep, no clock) and compares the
// trajectory with the log's corrected poses.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "veer_localization/carmen_log.hpp"
#include "veer_localization/trajectory_error.hpp"
#include "veer_slam/graph_slam.hpp"
#include "veer_slam/hector_slam.hpp"

namespace veer::slam {

/// A CARMEN FLASER scan as a LaserScan2D: n beams from -90 to +90 degrees inclusive.
LaserScan2D carmen_scan(const veer::localization::CarmenScan& scan, double max_range = 81.9);

struct SlamReplayOptions {
  bool use_odometry{true};
  std::size_t first_scan{0};  ///< Start at this scan of the log (replay_graph_slam).
  std::size_t max_scans{0};   ///< 0: all (from first_scan on).
  /// Map with the log's reference poses (relative to the first), no matching: a check of the
  /// log and of the scan conventions, not SLAM.
  bool reference_poses{false};
  /// Called with each step's warning and the log line of its scan.
  std::function<void(std::size_t line, const std::string& warning)> on_warning;
  /// Checks of each record (replay_graph_slam): a step in time longer than this, or back in
  /// time, is reported (the scan is used) (s).
  double max_time_gap{60.0};
};

struct SlamReplayResult {
  std::vector<Pose2D> estimate;   ///< Laser poses, one a scan, in the SLAM map frame.
  std::vector<Pose2D> reference;  ///< The log's corrected poses of the same scans.
  std::vector<Pose2D> odometry;
  std::vector<double> timestamps;
  veer::localization::TrajectoryError error;
  std::size_t scans{0}, matched{0}, map_updates{0}, warnings{0};
  std::size_t skipped{0};  ///< Records not used at all (replay_graph_slam).
  std::size_t nodes{0}, submaps{0}, loop_closures{0}, optimizations{0};
};

/// Runs `slam` (fresh) over `log`'s scans, starting at the first scan's reference pose.
SlamReplayResult replay_slam(const veer::localization::CarmenLog& log, HectorSlam& slam,
                             const SlamReplayOptions& options = {});

/// Runs `slam` (fresh, or resumed on a loaded graph in the log's frame) over `log`'s scans
/// from `options.first_scan`, starting at that scan's reference pose, and optimises once
/// more at the end; the estimate is the optimised trajectory. Each record is
/// checked first: one whose beam count differs from the first scan's is skipped; NaN,
/// infinite or negative ranges are reported and those beams ignored; a gap in time is
/// reported. Every report goes to `options.on_warning` with the record's line.
SlamReplayResult replay_graph_slam(const veer::localization::CarmenLog& log, GraphSlam& slam,
                                   const SlamReplayOptions& options = {});

}  // namespace veer::slam
