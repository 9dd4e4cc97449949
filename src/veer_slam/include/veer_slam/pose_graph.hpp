// The pose graph (sparse pose adjustment as in Cartographer's global SLAM): global poses of
// the scan nodes and the submaps, tied by constraints that each say where a node lies in a
// submap's frame (the scan was inserted there, or a loop closure matched it there) or where
// one node lies from the one before (local SLAM's motion). Optimised with Ceres (sparse
// Cholesky), the first submap held fixed; loop closures go through a robust loss so that a
// wrong one cannot drag the graph.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "veer_localization/pose2d.hpp"

namespace veer::slam {

using veer::localization::Pose2D;

/// The loss on loop closures. kHuberThenCauchy solves with Huber's (convex: closures far off
/// after drift still pull the graph in), then again from there with Cauchy's, under which a
/// closure that stayed far off (a wrong one) has almost no pull left.
enum class RobustLoss { kNone, kHuber, kCauchy, kHuberThenCauchy };

/// "none", "huber", "cauchy" or "huber_cauchy"; throws std::invalid_argument otherwise.
RobustLoss parse_robust_loss(const std::string& name);
const char* to_string(RobustLoss loss);

struct PoseGraphConfig {
  RobustLoss loop_closure_loss{RobustLoss::kHuberThenCauchy};
  double loop_closure_loss_scale{3.0};  ///< Where the loss leaves the quadratic (weighted units).
  int max_iterations{50};               ///< Ceres iterations a solve at most.
};

/// A constraint: the pose of `to` seen from `from`, `relative`, with weights 1/sigma.
struct PoseConstraint {
  enum class Kind { kIntraSubmap, kLoopClosure, kOdometry };
  Kind kind{Kind::kIntraSubmap};
  int from{0};  ///< A submap (kIntraSubmap, kLoopClosure) or a node (kOdometry).
  int to{0};    ///< A node.
  Pose2D relative;
  double translation_weight{1.0};  ///< 1/m
  double rotation_weight{1.0};     ///< 1/rad
  double score{0.0};               ///< The match's score (loop closures).
  bool active{true};               ///< False: left out of the optimisation (an outlier).
};

/// Of the last solve (the Cauchy one of kHuberThenCauchy); `iterations` counts both.
struct PoseGraphSummary {
  int iterations{0};
  double initial_cost{0.0}, final_cost{0.0};
  bool converged{false};
};

class PoseGraph {
 public:
  explicit PoseGraph(const PoseGraphConfig& config = {});

  /// Adds a node or a submap with its initial global pose; returns its index (0, 1, ...).
  int add_node(const Pose2D& global_pose);
  int add_submap(const Pose2D& global_pose);
  /// Precondition: the indices exist.
  void add_constraint(const PoseConstraint& constraint);

  /// Optimises every pose but the first submap's and the frozen ones. Deterministic (one
  /// thread).
  PoseGraphSummary optimize();
  /// Holds the first `submaps` submaps and `nodes` nodes where they are in later solves (a
  /// loaded graph that a new session maps on); constraints between two frozen poses are
  /// left out.
  void freeze(std::size_t submaps, std::size_t nodes);
  std::size_t frozen_submaps() const { return frozen_submaps_; }
  std::size_t frozen_nodes() const { return frozen_nodes_; }
  /// Active loop closures from a frozen submap to a node that is not frozen (a resumed
  /// session's ties to the loaded graph).
  std::size_t loop_closures_to_frozen() const;

  std::size_t num_nodes() const { return nodes_.size(); }
  std::size_t num_submaps() const { return submaps_.size(); }
  const Pose2D& node_pose(int i) const { return nodes_.at(i); }
  const Pose2D& submap_pose(int i) const { return submaps_.at(i); }
  void set_node_pose(int i, const Pose2D& p) { nodes_.at(i) = p; }
  void set_submap_pose(int i, const Pose2D& p) { submaps_.at(i) = p; }
  const std::vector<PoseConstraint>& constraints() const { return constraints_; }
  /// The unweighted error of constraint `c` at the current poses: the measured relative pose
  /// to the one the poses imply.
  Pose2D error(const PoseConstraint& c) const;
  /// Leaves out of later optimisations every active loop closure whose error exceeds
  /// `max_translation` (m) or `max_rotation` (rad); returns how many.
  std::size_t deactivate_loop_closures(double max_translation, double max_rotation);
  const PoseGraphConfig& config() const { return config_; }

 private:
  PoseGraphSummary solve(RobustLoss loss);

  PoseGraphConfig config_;
  std::vector<Pose2D> nodes_, submaps_;
  std::vector<PoseConstraint> constraints_;
  std::size_t frozen_submaps_{0}, frozen_nodes_{0};
};

}  // namespace veer::slam
