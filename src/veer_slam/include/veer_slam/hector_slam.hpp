// Hector-style SLAM (Kohlbrecher et al. 2011): a multi-resolution log-odds map and scan-to-map
// Gauss-Newton matching from the coarsest level to the finest, with odometry as the initial
// guess when it is given; the map is updated only after the pose moved or turned past
// thresholds. No loop closure: drift that matching does not remove stays.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "veer_localization/occupancy_map.hpp"
#include "veer_slam/log_odds_grid.hpp"
#include "veer_slam/scan_matcher.hpp"

namespace veer::slam {

/// A planar laser scan: `ranges[i]` at angle `angle_min + i * angle_increment` (laser frame).
struct LaserScan2D {
  std::vector<float> ranges;
  double angle_min{0.0};
  double angle_increment{0.0};
  double range_min{0.0};
  double range_max{0.0};
};

struct HectorSlamConfig {
  double resolution{0.05};        ///< Finest cell (m).
  int levels{4};                  ///< Map levels, each twice as coarse as the one before.
  double map_size{100.0};         ///< Edge of the square map (m), centred on the initial pose.
  double laser_min_range{0.1};    ///< Shorter beams are ignored (m).
  double laser_max_range{30.0};   ///< Longer beams (and max-range readings) are ignored (m).
  int min_valid_beams{30};        ///< A scan with fewer usable beams is not matched or mapped.
  double map_update_distance{0.25};  ///< Update the map after this much travel (m) ...
  double map_update_angle{0.25};     ///< ... or this much turn (rad) since the last update.
  int iterations_per_level{30};   ///< Gauss-Newton steps a level at most.
  double max_odom_step_m{2.0};    ///< An odometry step between scans longer than this is a jump:
  double max_odom_step_rad{1.5};  ///< ... it is ignored (the last pose is the initial guess).
  double max_correction_m{0.6};   ///< A match further than this from the odometry guess ...
  double max_correction_rad{0.6}; ///< ... or turned more than this is rejected (with odometry).
  double odometry_translation_weight{1.0};  ///< Pull of the odometry guess (1/m), 0: none.
  double odometry_rotation_weight{0.2};     ///< Likewise for the heading (1/rad).
  GridUpdateConfig update{};

  /// An empty string, or what is wrong.
  std::string validate() const;
};

/// What happened to one scan.
struct SlamStep {
  Pose2D pose;               ///< The laser pose in the map frame after this scan.
  bool matched{false};       ///< Scan matching ran and was accepted.
  bool map_updated{false};
  bool odometry_used{false};
  std::string warning;       ///< Empty, or why the scan was not used as usual.
};

/// The scan's returns as points in the laser frame: finite ranges in [max(min_range,
/// scan.range_min), min(max_range, scan.range_max)) (a reading at the maximum is "no return").
std::vector<Eigen::Vector2d> scan_points_in_range(const LaserScan2D& scan, double min_range,
                                                  double max_range);

/// The pose that odometry predicts from `pose` for the step from `last_odometry` to
/// `odometry`; nullopt, with `warning` saying why, when that step is not finite or exceeds
/// max_step_m or max_step_rad (an odometry jump).
std::optional<Pose2D> odometry_guess(const Pose2D& pose, const Pose2D& last_odometry,
                                     const Pose2D& odometry, double max_step_m,
                                     double max_step_rad, std::string& warning);

class HectorSlam {
 public:
  explicit HectorSlam(const HectorSlamConfig& config);
  HectorSlam(const HectorSlam&) = delete;
  HectorSlam& operator=(const HectorSlam&) = delete;

  /// Processes one scan. `odometry` is the laser's pose in the odometry frame at the scan
  /// (any fixed frame; only its changes are used), or nullopt.
  SlamStep process(const LaserScan2D& scan, const std::optional<Pose2D>& odometry);

  /// Updates the map with `scan` at the given laser `pose` without matching (mapping with
  /// known poses: to check a log's reference poses and the scan conventions).
  void integrate_at(const LaserScan2D& scan, const Pose2D& pose);

  /// The laser pose in the map frame (the first scan's pose is `initial_pose`, default 0).
  const Pose2D& pose() const { return pose_; }
  /// Sets the pose of the next scan; before the first map update it also centres the map on it.
  void set_initial_pose(const Pose2D& pose);
  std::size_t scans() const { return scans_; }
  std::size_t map_updates() const { return map_updates_; }

  const std::vector<LogOddsGrid>& levels() const { return levels_; }
  /// The finest level as an occupancy map (0..100, -1 unknown), cropped to the known cells
  /// plus `margin` cells.
  veer::localization::OccupancyMap occupancy_map(int margin = 5) const;
  const HectorSlamConfig& config() const { return config_; }

  /// The end points of the usable beams of `scan` in the laser frame.
  std::vector<Eigen::Vector2d> scan_points(const LaserScan2D& scan) const;

 private:
  void make_levels(const Eigen::Vector2d& centre);

  HectorSlamConfig config_;
  std::vector<LogOddsGrid> levels_;
  Pose2D pose_{};
  Pose2D last_update_pose_{};
  std::optional<Pose2D> last_odometry_;
  std::size_t scans_{0}, map_updates_{0};
};

}  // namespace veer::slam
