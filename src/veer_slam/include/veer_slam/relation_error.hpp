// The relation-based metric of Kümmerle et al. 2009 ("On measuring the accuracy of SLAM
// algorithms"): over relations (pairs of scans with the reference motion between them), the
// translational and rotational error of the estimated motion, E = (ref_i^-1 ref_j)^-1
// (est_i^-1 est_j), as mean and standard deviation of |t(E)| and |theta(E)|.
#pragma once

#include <string>
#include <vector>

#include "veer_localization/pose2d.hpp"

namespace veer::slam {

using veer::localization::Pose2D;

/// A relation between the scans at `i` and `j` (indices into the trajectory): the motion
/// from `i` to `j` in `i`'s frame.
struct Relation {
  std::size_t i{0}, j{0};
  Pose2D motion;
};

struct RelationError {
  std::size_t relations{0};
  std::size_t unmatched{0};  ///< Relations whose timestamps match no scan (from a file).
  double translation_mean_m{0.0}, translation_std_m{0.0};
  double rotation_mean_rad{0.0}, rotation_std_rad{0.0};
};

/// Reads a relations file of the SLAM benchmark: one relation a line, `t1 t2 x y z roll pitch
/// yaw` (the motion from the scan at time t1 to the one at t2; z, roll and pitch ignored),
/// '#' comments. Each relation is tied to the scans whose timestamps are within `tolerance`
/// seconds of t1 and t2; `unmatched` counts those that have none. Throws std::runtime_error
/// naming `path`, the line and the reason for a line that does not parse.
std::vector<Relation> read_relations(const std::string& path, const std::vector<double>& timestamps,
                                     double tolerance, std::size_t* unmatched);

/// Relations taken from the reference poses themselves: every scan with the next one.
std::vector<Relation> relations_from_reference(const std::vector<Pose2D>& reference);

/// The metric over `relations` for trajectory `estimate`.
RelationError relation_error(const std::vector<Pose2D>& estimate, const std::vector<Relation>& relations);

}  // namespace veer::slam
