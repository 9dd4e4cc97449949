#include "veer_slam/slam_replay.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <sstream>
#include <stdexcept>

namespace veer::slam {

LaserScan2D carmen_scan(const veer::localization::CarmenScan& scan, double max_range) {
  LaserScan2D s;
  s.ranges = scan.ranges;
  s.angle_min = -M_PI / 2.0;
  s.angle_increment = scan.ranges.size() > 1 ? M_PI / static_cast<double>(scan.ranges.size() - 1)
                                             : 0.0;
  s.range_min = 0.0;
  s.range_max = max_range;
  return s;
}

SlamReplayResult replay_slam(const veer::localization::CarmenLog& log, HectorSlam& slam,
                             const SlamReplayOptions& options) {
  SlamReplayResult r;
  const std::size_t n = options.max_scans > 0 ? std::min(options.max_scans, log.scans.size())
                                              : log.scans.size();
  if (n < 2) throw std::invalid_argument("the log has fewer than 2 scans");
  // Start at the first reference pose: the map is then in the log's frame (up to drift), and
  // veer_localization_replay can localize against it with the log's poses.
  slam.set_initial_pose(log.scans.front().reference);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& s = log.scans[i];
    std::optional<Pose2D> odom;
    if (options.use_odometry && s.has_odometry) odom = s.odometry;
    SlamStep step;
    if (options.reference_poses) {
      step.pose = s.reference;
      slam.integrate_at(carmen_scan(s), step.pose);
      step.matched = true;
    } else {
      step = slam.process(carmen_scan(s), odom);
    }
    if (!step.warning.empty()) {
      ++r.warnings;
      if (options.on_warning) options.on_warning(s.line, step.warning);
    }
    if (step.matched) ++r.matched;
    r.estimate.push_back(step.pose);
    r.reference.push_back(s.reference);
    r.odometry.push_back(s.odometry);
    r.timestamps.push_back(s.timestamp);
  }
  r.scans = n;
  r.map_updates = slam.map_updates();
  r.error = veer::localization::trajectory_error(r.estimate, r.reference);
  return r;
}

SlamReplayResult replay_graph_slam(const veer::localization::CarmenLog& log, GraphSlam& slam,
                                   const SlamReplayOptions& options) {
  SlamReplayResult r;
  const std::size_t first = options.first_scan;
  if (first >= log.scans.size()) {
    throw std::invalid_argument("the first scan " + std::to_string(first) + " is past the log's " +
                                std::to_string(log.scans.size()) + " scans");
  }
  const std::size_t left = log.scans.size() - first;
  const std::size_t n = first + (options.max_scans > 0 ? std::min(options.max_scans, left) : left);
  if (n - first < 2) throw std::invalid_argument("the log has fewer than 2 scans from scan " + std::to_string(first));
  auto warn = [&](std::size_t line, const std::string& w) {
    ++r.warnings;
    if (options.on_warning) options.on_warning(line, w);
  };
  slam.set_initial_pose(log.scans[first].reference);
  const std::size_t beams = log.scans.front().ranges.size();
  std::optional<double> last_time;
  for (std::size_t i = first; i < n; ++i) {
    const auto& s = log.scans[i];
    if (s.ranges.size() != beams) {
      std::ostringstream m;
      m << "scan has " << s.ranges.size() << " beams, the first scan " << beams
        << ": record skipped";
      warn(s.line, m.str());
      ++r.skipped;
      continue;
    }
    std::size_t bad = 0;
    for (float v : s.ranges) bad += !std::isfinite(v) || v < 0.0f;
    if (bad > 0) {
      warn(s.line, std::to_string(bad) + " NaN, infinite or negative ranges: those beams ignored");
    }
    if (last_time && (s.timestamp < *last_time || s.timestamp - *last_time > options.max_time_gap)) {
      std::ostringstream m;
      m << "time steps from " << *last_time << " to " << s.timestamp << " s (limit "
        << options.max_time_gap << " s forward): scan used, odometry trusted as usual";
      warn(s.line, m.str());
    }
    last_time = s.timestamp;
    std::optional<Pose2D> odom;
    if (options.use_odometry && s.has_odometry) odom = s.odometry;
    const LocalStep step = slam.process(carmen_scan(s), odom);
    if (!step.warning.empty()) warn(s.line, step.warning);
    if (step.matched) ++r.matched;
    r.reference.push_back(s.reference);
    r.odometry.push_back(s.odometry);
    r.timestamps.push_back(s.timestamp);
  }
  slam.finish();
  r.estimate = slam.trajectory();
  r.scans = r.estimate.size();
  r.map_updates = slam.local().insertions();
  r.nodes = slam.global().num_nodes();
  r.submaps = slam.global().graph().num_submaps();
  r.loop_closures = slam.global().stats().loop_closures;
  r.optimizations = slam.global().stats().optimizations;
  if (r.scans < 2) throw std::invalid_argument("fewer than 2 usable scans");
  r.error = veer::localization::trajectory_error(r.estimate, r.reference);
  return r;
}

}  // namespace veer::slam
