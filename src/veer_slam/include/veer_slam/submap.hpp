// A submap: a multi-resolution log-odds map built from a fixed number of range scans, in the
// local SLAM frame, anchored at `local_pose` (the pose of its first scan). While active it
// is a fixed-size grid centred on that pose; once finished it keeps its two finest levels,
// cropped to the cells its scans touched and packed to a byte a cell, and never changes again.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "veer_localization/pose2d.hpp"
#include "veer_slam/log_odds_grid.hpp"

namespace veer::slam {

using veer::localization::Pose2D;

struct SubmapConfig {
  double resolution{0.05};  ///< Finest cell (m).
  int levels{4};            ///< Levels, each twice as coarse as the one before.
  double size{80.0};        ///< Edge of an active submap's square grid (m).
  GridUpdateConfig update{};
  bool pack_finished{true};  ///< A finished submap's levels are packed (a byte a cell).

  /// An empty string, or what is wrong.
  std::string validate() const;
};

class Submap {
 public:
  /// An empty submap with index `id` anchored at `local_pose`.
  Submap(int id, const Pose2D& local_pose, const SubmapConfig& config);
  /// A finished submap from its `levels` (finest first; a loaded pose graph).
  Submap(int id, const Pose2D& local_pose, std::vector<LogOddsGrid> levels, int num_scans);
  Submap(const Submap&) = delete;
  Submap& operator=(const Submap&) = delete;

  int id() const { return id_; }
  const Pose2D& local_pose() const { return local_pose_; }
  int num_scans() const { return num_scans_; }
  bool finished() const { return finished_; }

  /// Integrates one scan into every level: the laser at `sensor`, beam ends `hits`, both in
  /// the local SLAM frame. Precondition: not finished.
  void insert(const Eigen::Vector2d& sensor, const std::vector<Eigen::Vector2d>& hits);

  /// Keeps the two finest levels, crops them to their known cells, packs them (unless
  /// `pack_finished` is off) and freezes the submap.
  void finish();

  const std::vector<LogOddsGrid>& levels() const { return levels_; }
  const LogOddsGrid& finest() const { return levels_.front(); }
  std::size_t memory_bytes() const;

 private:
  int id_;
  Pose2D local_pose_;
  GridUpdateConfig update_;
  bool pack_finished_{true};
  std::vector<LogOddsGrid> levels_;
  int num_scans_{0};
  bool finished_{false};
};

}  // namespace veer::slam
