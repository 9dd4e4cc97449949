// SLAM with loop closure, synchronous: local SLAM into submaps, each node and finished submap
// handed at once to global SLAM (loop-closure search, pose-graph optimisation), so a replay
// repeats exactly. The live component splits the two across threads instead.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "veer_localization/occupancy_map.hpp"
#include "veer_slam/global_slam.hpp"
#include "veer_slam/local_slam.hpp"

namespace veer::slam {

struct GraphSlamConfig {
  LocalSlamConfig local{};
  GlobalSlamConfig global{};

  /// An empty string, or what is wrong.
  std::string validate() const;
};

class GraphSlam {
 public:
  explicit GraphSlam(const GraphSlamConfig& config);
  /// Resumes mapping on `loaded` (GlobalSlam::load): its submaps and nodes are frozen, local
  /// SLAM starts a new session whose frame is the graph's (set_initial_pose puts the first
  /// scan in it), and new nodes close loops against the loaded submaps.
  GraphSlam(const GraphSlamConfig& config, std::unique_ptr<GlobalSlam> loaded);
  GraphSlam(const GraphSlam&) = delete;
  GraphSlam& operator=(const GraphSlam&) = delete;

  /// Processes one scan (see LocalSlam::process); the step's pose is in the local frame.
  LocalStep process(const LaserScan2D& scan, const std::optional<Pose2D>& odometry);
  /// Sets the pose of the next scan; the map frame is the local frame of the first scan.
  void set_initial_pose(const Pose2D& pose) { local_.set_initial_pose(pose); }
  /// A last optimisation (call at the end of a log).
  void finish() { global_->optimize(); }

  /// The optimised global pose of every scan processed so far, in order.
  std::vector<Pose2D> trajectory() const;
  /// The newest scan's global pose.
  Pose2D pose() const;
  /// The union of the submaps at their optimised poses.
  veer::localization::OccupancyMap occupancy_map(int margin = 5) const;

  const LocalSlam& local() const { return local_; }
  const GlobalSlam& global() const { return *global_; }
  const GraphSlamConfig& config() const { return config_; }

 private:
  struct ScanRecord {
    Pose2D local_pose;
    int node{-1};  // the newest node at or before the scan
  };
  GraphSlamConfig config_;
  LocalSlam local_;
  std::unique_ptr<GlobalSlam> global_;
  std::vector<ScanRecord> scans_;
};

}  // namespace veer::slam
