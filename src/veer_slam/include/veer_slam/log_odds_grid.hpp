// One level of the SLAM map: a fixed-size log-odds occupancy grid with bilinear interpolation
// of occupancy probability and its gradient (what the scan matcher follows), and the scan
// update (free along each beam, occupied at its end). A grid that no longer changes (a
// finished submap's) can be packed: one byte a cell instead of five.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace veer::slam {

/// Log-odds increments of one scan update and their clamp.
struct GridUpdateConfig {
  float free_log_odds{-0.405f};     ///< log(0.4/0.6): a cell a beam passes through.
  float occupied_log_odds{2.197f};  ///< log(0.9/0.1) as Hector: the cell a beam ends in.
  float min_log_odds{-4.0f};        ///< Clamp, so that the map can change again.
  float max_log_odds{4.0f};
};

class LogOddsGrid {
 public:
  /// A `width` x `height` grid of `resolution` metre cells whose corner (0, 0) is at `origin`
  /// (map frame), every cell unknown (log-odds 0).
  LogOddsGrid(double resolution, int width, int height, const Eigen::Vector2d& origin);

  /// A grid with the given cells (log-odds) and touched flags, row y = 0 first (a loaded map);
  /// throws std::invalid_argument when the sizes do not match.
  LogOddsGrid(double resolution, int width, int height, const Eigen::Vector2d& origin,
              std::vector<float> cells, std::vector<uint8_t> touched);

  double resolution() const { return resolution_; }
  /// Every cell's log-odds and touched flag, row y = 0 first (copies).
  std::vector<float> cells() const;
  std::vector<uint8_t> touched() const;
  int width() const { return width_; }
  int height() const { return height_; }
  const Eigen::Vector2d& origin() const { return origin_; }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }

  float log_odds(int x, int y) const {
    if (packed_.empty()) return cells_[index(x, y)];
    const int8_t q = packed_[index(x, y)];
    return q == kUnknown ? 0.0f : static_cast<float>(q) * packed_step_;
  }
  /// Occupancy probability of cell (`x`, `y`); 0.5 when unknown.
  double probability(int x, int y) const;
  /// True once a scan has updated the cell.
  bool known(int x, int y) const {
    return packed_.empty() ? touched_[index(x, y)] != 0 : packed_[index(x, y)] != kUnknown;
  }

  /// The cell holding map point `p` (may be outside the grid).
  Eigen::Vector2i cell_of(const Eigen::Vector2d& p) const;

  /// Bilinear interpolation of occupancy probability at map point `p` between the four
  /// nearest cell centres; `gradient` (if not null) gets d/dx, d/dy in 1/m. Outside the grid:
  /// 0 and a zero gradient.
  double interpolate(const Eigen::Vector2d& p, Eigen::Vector2d* gradient = nullptr) const;

  /// Integrates one scan: the laser at map point `sensor`, beam ends `hits` (map frame). Each
  /// cell changes at most once a scan; a cell a beam ends in is not also cleared by another.
  void update(const Eigen::Vector2d& sensor, const std::vector<Eigen::Vector2d>& hits,
              const GridUpdateConfig& config);

  /// Cells a scan has touched: [min, max] corners, or min > max when none.
  Eigen::Vector2i known_min() const { return known_min_; }
  Eigen::Vector2i known_max() const { return known_max_; }

  /// A copy of the cells [`lo`, `hi`] (corners inclusive, clipped to the grid; at least one
  /// cell), at the same resolution and in the same frame.
  LogOddsGrid cropped(Eigen::Vector2i lo, Eigen::Vector2i hi) const;

  /// Stores the cells in one byte each from now on: the log-odds in 255 steps of the largest
  /// |log-odds| / 127 (with the clamp at 4, steps of 0.031: occupancy probabilities within
  /// 0.008), unknown apart. A packed grid is read, not updated (update() throws).
  void pack();
  bool packed() const { return !packed_.empty(); }

  /// Bytes held by the cells.
  std::size_t memory_bytes() const {
    return cells_.capacity() * sizeof(float) + touched_.capacity() + stamp_.capacity() * 4 +
           packed_.capacity();
  }

 private:
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }
  double cell_probability(int x, int y) const;

  double resolution_;
  int width_, height_;
  Eigen::Vector2d origin_;
  std::vector<float> cells_;
  std::vector<uint8_t> touched_;
  std::vector<uint32_t> stamp_;  // last update in which a cell changed
  static constexpr int8_t kUnknown = -128;
  std::vector<int8_t> packed_;   // when packed (cells_, touched_ then empty)
  float packed_step_{0.0f};
  uint32_t update_{0};
  Eigen::Vector2i known_min_{1, 1}, known_max_{0, 0};
};

}  // namespace veer::slam
