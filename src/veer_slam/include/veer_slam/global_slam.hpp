// Global SLAM: the pose graph over local SLAM's nodes (inserted scans) and submaps, and loop
// closure. Each new node is searched against the finished submaps near it, and each newly
// finished submap against the earlier nodes near it, by the branch-and-bound correlative
// matcher in a window that grows with the distance travelled since the two were last tied
// (a stand-in for the uncertainty between them); a match whose score clears `min_score` is
// refined by Gauss-Newton and becomes a loop-closure constraint. The graph is optimised every
// `optimize_every_n_nodes` nodes. Not thread-safe: the live component runs it in a thread of
// its own and feeds it from the scan callback through a queue.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "veer_localization/occupancy_map.hpp"
#include "veer_slam/correlative_matcher.hpp"
#include "veer_slam/pose_graph.hpp"
#include "veer_slam/submap.hpp"

namespace veer::slam {

struct GlobalSlamConfig {
  PoseGraphConfig graph{};
  bool loop_closure{true};            ///< False: no closure search (local SLAM's constraints only).
  int optimize_every_n_nodes{10};     ///< Solve after this many new nodes (0: only when asked).
  int branch_and_bound_depth{7};      ///< Precomputed levels: candidate sets up to 2^(d-1) cells.
  int max_cached_matchers{64};        ///< Submaps whose search grids are kept (rebuilt when needed) ...
  double max_cached_matcher_mb{0.0};  ///< ... while their grids take at most this (MiB; the
                                      ///< one in use is always kept); 0: no such bound.
  double min_score{0.60};             ///< A closure needs this mean probability of its points.
  double blur_sigma{0.05};            ///< Blur of the search's base grid (m), 0: none.
  double window_linear_min{1.0};      ///< Search half-window (m) right after a tie ...
  double window_linear_per_metre{0.05};  ///< ... growing this much a metre travelled ...
  double window_linear_max{5.0};      ///< ... up to this (m).
  double window_angular_min{0.15};    ///< Likewise for the heading (rad) ...
  double window_angular_per_metre{0.004};  ///< ... (rad a metre) ...
  double window_angular_max{0.5};     ///< ... (rad).
  double angular_step_range{10.0};    ///< The search's heading step moves a point this far by a cell (m).
  double max_search_distance{2.0};    ///< Only submaps whose known box is this close to the node (m).
  int search_every_n_nodes{1};        ///< Only nodes 0, n, 2n, ... are searched for closures.
  int submap_gap{0};                  ///< A node is not searched against the submaps it is in
                                      ///< nor the `submap_gap` submaps just before it.
  int refine_iterations{30};          ///< Gauss-Newton steps a level in refining a closure.
  double max_refine_shift{0.1};       ///< Refinement moving the match further is not trusted (m).
  double outlier_translation{0.0};     ///< After a solve, a closure still this far off (m) ...
  double outlier_rotation{0.0};        ///< ... or turned this much (rad) is dropped, and the
                                       ///< graph solved again; 0: no closure is dropped.
  double intra_translation_weight{20.0};  ///< 1/sigma of node-in-submap constraints (1/m) ...
  double intra_rotation_weight{50.0};     ///< ... (1/rad).
  double odometry_translation_weight{20.0};  ///< Of consecutive nodes' local motion (1/m) ...
  double odometry_rotation_weight{50.0};     ///< ... (1/rad).
  double loop_translation_weight{20.0};   ///< Of loop closures (1/m) ...
  double loop_rotation_weight{50.0};      ///< ... (1/rad).

  /// An empty string, or what is wrong.
  std::string validate() const;
};

/// Counters for reports and benchmarks.
struct GlobalSlamStats {
  std::size_t searches{0};        ///< Branch-and-bound searches run.
  std::size_t evaluations{0};     ///< Their candidate scores in all.
  std::size_t loop_closures{0};   ///< Accepted closures.
  std::size_t outliers{0};        ///< Closures dropped after a solve.
  std::size_t optimizations{0};
  double search_seconds{0.0};     ///< CPU time in searches (steady clock), for reports only.
  double optimize_seconds{0.0};
  std::size_t matcher_builds{0};  ///< Search grids built (a cache miss).
  std::size_t peak_matcher_bytes{0};  ///< Most bytes the cached search grids held at once.
};

/// What global SLAM holds, in bytes.
struct GlobalSlamMemory {
  std::size_t finished_submaps{0};  ///< The finished submaps' grids.
  std::size_t matchers{0};          ///< The cached search grids.
  std::size_t cached_matchers{0};   ///< How many submaps have them.
  std::size_t node_points{0};       ///< The nodes' scan end points.
};

class GlobalSlam {
 public:
  explicit GlobalSlam(const GlobalSlamConfig& config);
  GlobalSlam(const GlobalSlam&) = delete;
  GlobalSlam& operator=(const GlobalSlam&) = delete;

  /// A submap that local SLAM started (ids arrive in order 0, 1, ...).
  void add_submap(std::shared_ptr<const Submap> submap);
  /// A node: the scan at `local_pose` with end points `points` (laser frame), inserted into
  /// `submaps`; returns its index. Searches it against the finished submaps; may optimise.
  int add_node(const Pose2D& local_pose, std::vector<Eigen::Vector2d> points,
               const std::vector<int>& submaps);
  /// Submap `id` is finished (its grids no longer change): it becomes searchable and the
  /// earlier nodes are searched against it.
  void finish_submap(int id);
  /// Solves the graph now.
  void optimize();
  /// Starts a new session on this graph (a loaded one): every submap and node so far is
  /// frozen (their grids are finished, their poses held in later solves), and the nodes and
  /// submaps that follow come from a new local SLAM whose frame lies at `global_from_local`
  /// in the graph's frame. The new session's first node is tied to the old ones by loop
  /// closures only, searched in the largest window (its travel since any old node is
  /// unknown); its submaps continue the ids (num_submaps()).
  void resume(const Pose2D& global_from_local);
  std::size_t num_submaps() const { return submaps_.size(); }

  /// The global pose of the local frame, from the newest node (identity before any).
  Pose2D global_from_local() const;
  /// The global pose of local pose `local` seen from node `node`.
  Pose2D global_pose(int node, const Pose2D& local) const;
  const PoseGraph& graph() const { return graph_; }
  std::size_t num_nodes() const { return nodes_.size(); }
  const Pose2D& node_local_pose(int i) const { return nodes_.at(i).local_pose; }
  /// Node `i`'s scan end points (laser frame).
  const std::vector<Eigen::Vector2d>& node_points(int i) const { return nodes_.at(i).points; }
  /// Every submap with its global pose, in id order.
  std::vector<std::pair<std::shared_ptr<const Submap>, Pose2D>> submaps() const;
  /// Global poses of every submap (`submap_pose(i)` as a vector).
  std::vector<Pose2D> submap_poses() const;
  const GlobalSlamStats& stats() const { return stats_; }

  /// Writes the graph (submaps with their grids, nodes with their scans, constraints) to
  /// `path`: a line `veer_pose_graph 1`, then binary data in the host's byte order. An active
  /// submap is written cropped to its known cells. Throws std::runtime_error naming `path`.
  void save(const std::string& path) const;
  /// Reads a graph that save() wrote; every submap comes back finished (searchable). Throws
  /// std::runtime_error naming `path` and the reason: not a pose graph, another version,
  /// truncated, or inconsistent.
  static std::unique_ptr<GlobalSlam> load(const std::string& path, const GlobalSlamConfig& config);
  static constexpr int kFileVersion = 1;
  const GlobalSlamConfig& config() const { return config_; }
  GlobalSlamMemory memory() const;

 private:
  struct Node {
    Pose2D local_pose;
    std::vector<Eigen::Vector2d> points;
    std::vector<int> submaps;
    double travel{0.0};  // distance along the local trajectory from the first node (m)
  };
  struct SubmapEntry {
    std::shared_ptr<const Submap> submap;
    bool searchable{false};                       // finished, and loop closure on
    std::shared_ptr<const CorrelativeMatcher> matcher;  // when in the cache
    double first_travel{-1.0}, last_travel{-1.0};  // travel of the nodes inserted into it
    std::vector<double> tie_travel;                // travel of nodes tied to it by closures
  };
  void search(int node, int submap);
  // The submap's matcher, built if it is not among the `max_cached_matchers` most recently
  // used ones (the least recently used is dropped).
  const CorrelativeMatcher& matcher(int submap);
  double travel_since_tie(const Node& node, const SubmapEntry& submap) const;

  GlobalSlamConfig config_;
  PoseGraph graph_;
  std::vector<Node> nodes_;
  std::vector<SubmapEntry> submaps_;
  int nodes_since_optimization_{0};
  std::size_t session_first_node_{0};  // the first node of the current session
  Pose2D session_global_from_local_{};  // until that node exists
  std::vector<int> matcher_cache_;  // submaps with a matcher, least recently used first
  std::size_t matcher_bytes_{0};    // their grids' bytes
  GlobalSlamStats stats_;
};

/// The union of `submaps` at their global poses as an occupancy map (0..100, -1 unknown) at
/// `resolution`: per cell the sum of the submaps' log-odds, with `margin` unknown cells round
/// the known ones.
veer::localization::OccupancyMap assemble_map(
    const std::vector<std::pair<std::shared_ptr<const Submap>, Pose2D>>& submaps,
    double resolution, int margin = 5);

}  // namespace veer::slam
