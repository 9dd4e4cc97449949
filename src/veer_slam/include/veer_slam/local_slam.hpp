// Local SLAM into submaps: each scan is matched Hector-style (Gauss-Newton on the
// multi-resolution map, coarsest level first, odometry as the initial guess and a soft
// prior) against the older of the two active submaps, and a scan that moved past the
// motion filter is inserted into both. A submap takes `scans_per_submap` scans before the
// next one starts and 2 x scans_per_submap in all, so consecutive submaps overlap by half
// (as Cartographer's local SLAM); then it is finished and handed on for loop closure.
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "veer_slam/hector_slam.hpp"
#include "veer_slam/submap.hpp"

namespace veer::slam {

struct LocalSlamConfig {
  SubmapConfig submap{};
  int scans_per_submap{20};         ///< Scans before the next submap starts (half a submap).
  double laser_min_range{0.1};      ///< Shorter beams are ignored (m).
  double laser_max_range{30.0};     ///< Longer beams (and max-range readings) are ignored (m).
  int min_valid_beams{30};          ///< A scan with fewer usable beams is not matched or inserted.
  double insert_distance{0.25};     ///< Insert a scan after this much travel (m) ...
  double insert_angle{0.25};        ///< ... or this much turn (rad) since the last insertion.
  int iterations_per_level{30};     ///< Gauss-Newton steps a level at most.
  double max_odom_step_m{2.0};      ///< An odometry step between scans past this is a jump ...
  double max_odom_step_rad{1.5};    ///< ... and is ignored (the last pose is the guess).
  double max_correction_m{0.6};     ///< A match further than this from the odometry guess ...
  double max_correction_rad{0.6};   ///< ... or turned more is rejected (odometry kept).
  double odometry_translation_weight{1.0};  ///< Pull of the odometry guess (1/m), 0: none.
  double odometry_rotation_weight{0.2};     ///< Likewise for the heading (1/rad).

  /// An empty string, or what is wrong.
  std::string validate() const;
};

/// What happened to one scan.
struct LocalStep {
  Pose2D pose;               ///< The laser pose in the local SLAM frame.
  bool matched{false};       ///< Scan matching ran and was accepted.
  bool odometry_used{false};
  bool inserted{false};      ///< The scan went into the active submaps (a pose-graph node).
  std::string warning;       ///< Empty, or why the scan was not used as usual.
  std::vector<Eigen::Vector2d> points;  ///< When inserted: its end points, laser frame.
  std::vector<int> submaps;             ///< When inserted: the submaps it went into.
  std::shared_ptr<const Submap> new_submap;       ///< A submap started by this scan.
  std::shared_ptr<const Submap> finished_submap;  ///< A submap this scan completed.
};

class LocalSlam {
 public:
  explicit LocalSlam(const LocalSlamConfig& config);
  LocalSlam(const LocalSlam&) = delete;
  LocalSlam& operator=(const LocalSlam&) = delete;

  /// Processes one scan. `odometry` is the laser's pose in the odometry frame at the scan
  /// (any fixed frame; only its changes are used), or nullopt.
  LocalStep process(const LaserScan2D& scan, const std::optional<Pose2D>& odometry);

  /// Sets the pose of the next scan (the local frame's origin is where the caller says).
  void set_initial_pose(const Pose2D& pose) { pose_ = pose; }
  /// The id of the next submap (0 at the start; a session resumed on a loaded graph
  /// continues its ids).
  void set_next_submap_id(int id) { next_submap_id_ = id; }
  const Pose2D& pose() const { return pose_; }
  /// The submaps being built (one or two), oldest first.
  const std::deque<std::shared_ptr<Submap>>& active_submaps() const { return active_; }
  std::size_t scans() const { return scans_; }
  std::size_t insertions() const { return insertions_; }
  const LocalSlamConfig& config() const { return config_; }

  /// The end points of the usable beams of `scan` in the laser frame.
  std::vector<Eigen::Vector2d> scan_points(const LaserScan2D& scan) const;

 private:
  void insert(const Pose2D& pose, LocalStep& step);

  LocalSlamConfig config_;
  std::deque<std::shared_ptr<Submap>> active_;
  int next_submap_id_{0};
  Pose2D pose_{};
  std::optional<Pose2D> last_insert_pose_;
  std::optional<Pose2D> last_odometry_;
  std::size_t scans_{0}, insertions_{0};
};

}  // namespace veer::slam
