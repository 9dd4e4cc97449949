// Correlative scan matching of a scan against a finished submap (Olson 2009, "Real-time
// correlative scan matching"): the pose in a search window around an initial estimate that
// maximises the mean occupancy probability of the scan's end points. The branch-and-bound
// search (as Cartographer's fast correlative scan matcher) scores candidate sets of offsets on
// precomputed grids whose cell at depth d holds the maximum of the finest grid over the
// 2^d x 2^d cells from it, an upper bound of every offset in the set, and only opens sets
// whose bound beats the best score found; the brute-force search scores every offset.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

#include "veer_localization/pose2d.hpp"
#include "veer_slam/log_odds_grid.hpp"

namespace veer::slam {

using veer::localization::Pose2D;

/// The finest grid's occupancy probability (unknown cells 0), blurred as Olson's rasterised
/// cost table (each cell the maximum over its neighbours within 2 `blur_sigma` of p x
/// exp(-d^2 / 2 blur_sigma^2), so that an end point a cell off a wall still scores), as
/// 0..255, and its max-pooled copies at depths 1 .. depth-1. Only the even depths are stored;
/// an odd depth's bound is the maximum of four of the depth below (the same values, in about
/// half the bytes).
class PrecomputationGrids {
 public:
  /// From `grid` (the submap's finest level), `depth` levels (at least 1); `blur_sigma` in
  /// metres, 0: no blur.
  PrecomputationGrids(const LogOddsGrid& grid, int depth, double blur_sigma = 0.0);

  int depth() const { return depth_; }
  double resolution() const { return resolution_; }
  const Eigen::Vector2d& origin() const { return origin_; }
  int width() const { return width_; }
  int height() const { return height_; }
  /// The bound at `depth` for cell (`x`, `y`) of the finest grid: the maximum over cells
  /// [x, x + 2^depth) x [y, y + 2^depth); 0 off the grid.
  uint8_t value(int depth, int x, int y) const {
    if (depth % 2 == 1) {
      const int h = 1 << (depth - 1);
      return std::max(std::max(value(depth - 1, x, y), value(depth - 1, x + h, y)),
                      std::max(value(depth - 1, x, y + h), value(depth - 1, x + h, y + h)));
    }
    const Level& l = levels_[depth / 2];
    const int ix = x + l.pad, iy = y + l.pad;
    if (ix < 0 || iy < 0 || ix >= l.width || iy >= l.height) return 0;
    return l.cells[static_cast<std::size_t>(iy) * l.width + ix];
  }
  std::size_t memory_bytes() const;

  /// The sum of the bounds at `depth` over `cells` shifted by (`dx`, `dy`); `lo`, `hi` are the
  /// cells' bounding box (for a lookup without bounds checks where the box fits).
  long sum(int depth, const std::vector<Eigen::Vector2i>& cells, const Eigen::Vector2i& lo,
           const Eigen::Vector2i& hi, int dx, int dy) const;

 private:
  struct Level {
    int pad{0}, width{0}, height{0};  // the level covers finest cells [-pad, width - pad)
    std::vector<uint8_t> cells;
  };
  double resolution_;
  Eigen::Vector2d origin_;
  int width_, height_;
  int depth_;
  std::vector<Level> levels_;  // depths 0, 2, 4, ...
};

struct CorrelativeSearchWindow {
  double linear{1.0};   ///< Half edge of the square of translations searched (m).
  double angular{0.3};  ///< Half range of headings searched (rad).
  /// The heading step moves an end point this far (m) from the laser by one cell (Olson);
  /// 0: the scan's farthest end point (the finest step).
  double step_range{0.0};
};

struct CorrelativeMatch {
  Pose2D pose;                 ///< The best laser pose, in the grid's frame.
  double score{0.0};           ///< Its mean probability over the end points, 0..1.
  std::size_t evaluations{0};  ///< Candidate scores computed (sets and single offsets).
};

class CorrelativeMatcher {
 public:
  /// Over `grid` (a finished submap's finest level), with `depth` precomputed levels and the
  /// base level blurred by `blur_sigma` (m).
  CorrelativeMatcher(const LogOddsGrid& grid, int depth, double blur_sigma = 0.0);

  /// The branch-and-bound search of `window` around `initial` for `points` (end points in the
  /// laser frame): the best pose with a score of at least `min_score`, or nullopt.
  /// `evaluations`, if not null, gets the number of candidate scores computed.
  std::optional<CorrelativeMatch> match(const std::vector<Eigen::Vector2d>& points,
                                        const Pose2D& initial,
                                        const CorrelativeSearchWindow& window, double min_score,
                                        std::size_t* evaluations = nullptr) const;

  /// The exhaustive search of the same candidates (the reference the branch-and-bound search
  /// must agree with), at the finest level only.
  std::optional<CorrelativeMatch> match_brute_force(
      const std::vector<Eigen::Vector2d>& points, const Pose2D& initial,
      const CorrelativeSearchWindow& window, double min_score,
      std::size_t* evaluations = nullptr) const;

  const PrecomputationGrids& grids() const { return grids_; }

 private:
  struct DiscreteScan {
    double angle;                          // heading of the laser
    std::vector<Eigen::Vector2i> cells;    // end points' cells at offset (0, 0)
    Eigen::Vector2i lo, hi;                // their bounding box
  };
  struct Candidate {
    int scan, x, y;  // rotated scan, offset in cells
    double score;
  };
  std::vector<DiscreteScan> discretize(const std::vector<Eigen::Vector2d>& points,
                                       const Pose2D& initial,
                                       const CorrelativeSearchWindow& window) const;
  double score(const DiscreteScan& scan, int depth, int x, int y) const;
  void search(const std::vector<DiscreteScan>& scans, int wx, int depth,
              std::vector<Candidate>& candidates, double& best_score, Candidate& best,
              std::size_t& evaluations) const;
  CorrelativeMatch to_match(const std::vector<DiscreteScan>& scans, const Pose2D& initial,
                            const Candidate& c) const;

  PrecomputationGrids grids_;
};

}  // namespace veer::slam
