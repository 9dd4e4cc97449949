#include "veer_costmap/obstacle_layer.hpp"

#include <algorithm>
#include <functional>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "veer_costmap/grid_ray.hpp"

namespace veer::costmap {
namespace {

constexpr uint8_t kMiss = 0;
constexpr uint8_t kHit = 1;
// Octree keys are 16 bits with the origin at 2^15; keep the window well inside.
constexpr int kKeyCentre = 1 << 15;
constexpr int kKeyMargin = 1024;

}  // namespace

/// One z key's cells within the window: the cached octree leaves and, when the slice is within
/// the height band, their projected state.
struct ObstacleLayer::Slice {
  uint16_t z_key{0};
  bool projected{false};
  std::vector<octomap::OcTreeNode*> leaves;  // nullptr: not in the octree.
  std::vector<uint8_t> state;                // Column of each cell.
};

ObstacleLayer::ObstacleLayer(const ObstacleLayerConfig& config, const core::GridGeometry& window)
    : config_(config),
      window_(window),
      tree_(make_tree()) {
  const std::size_t n = window.cell_count();
  columns_.assign(n, static_cast<uint8_t>(Column::Unknown));
  stamp_.assign(n, 0);
  verdict_.assign(n, kMiss);
  inner_stamp_.assign(n, 0);
  reset_anchor();
}

ObstacleLayer::~ObstacleLayer() = default;

std::unique_ptr<octomap::OcTree> ObstacleLayer::make_tree() const {
  auto tree = std::make_unique<octomap::OcTree>(window_.resolution);
  tree->setProbHit(config_.hit_probability);
  tree->setProbMiss(config_.miss_probability);
  tree->setClampingThresMin(config_.clamping_min);
  tree->setClampingThresMax(config_.clamping_max);
  tree->setOccupancyThres(config_.occupancy_threshold);
  return tree;
}

void ObstacleLayer::reset_anchor() {
  key_x0_ = kKeyCentre;
  key_y0_ = kKeyCentre;
}

ObstacleLayer::Slice& ObstacleLayer::slice_for(uint16_t z_key) {
  for (auto& s : slices_) {
    if (s->z_key == z_key) return *s;
  }
  auto s = std::make_unique<Slice>();
  s->z_key = z_key;
  const double zc = tree_->keyToCoord(z_key);
  const double half = 0.5 * window_.resolution;
  s->projected = zc + half >= config_.min_obstacle_height && zc - half <= config_.max_obstacle_height;
  s->leaves.assign(window_.cell_count(), nullptr);
  s->state.assign(window_.cell_count(), static_cast<uint8_t>(Column::Unknown));
  slices_.push_back(std::move(s));
  return *slices_.back();
}

octomap::OcTreeKey ObstacleLayer::key_of(std::size_t index, uint16_t z_key) const {
  const int mx = static_cast<int>(index % window_.size_x);
  const int my = static_cast<int>(index / window_.size_x);
  return octomap::OcTreeKey(static_cast<octomap::key_type>(key_x0_ + mx),
                            static_cast<octomap::key_type>(key_y0_ + my), z_key);
}

const std::vector<Eigen::Vector2d>& ObstacleLayer::beam_directions(const LaserScan& scan) {
  if (directions_.size() != scan.ranges.size() || directions_min_ != scan.angle_min ||
      directions_increment_ != scan.angle_increment) {
    directions_.resize(scan.ranges.size());
    for (std::size_t i = 0; i < directions_.size(); ++i) {
      const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
      directions_[i] = {std::cos(a), std::sin(a)};
    }
    directions_min_ = scan.angle_min;
    directions_increment_ = scan.angle_increment;
  }
  return directions_;
}

ScanInsertStats ObstacleLayer::insert_scan(const LaserScan& scan,
                                           const Eigen::Isometry3d& global_from_sensor,
                                           std::vector<std::size_t>& changed) {
  const std::string why = check_scan(scan);
  if (!why.empty()) throw std::invalid_argument(why);
  const Eigen::Vector3d o = global_from_sensor.translation();
  if (!o.allFinite() || !global_from_sensor.linear().allFinite()) {
    throw std::invalid_argument("the sensor pose is not finite");
  }
  octomap::key_type z_key;
  // coordToKeyChecked converts to int before its range check, which is undefined for a height
  // beyond int's range: what no 16-bit key can hold (2^15 cells either side) is out first.
  if (!(std::abs(o.z()) < tree_->getResolution() * 32768.0) ||
      !tree_->coordToKeyChecked(o.z(), z_key)) {
    std::ostringstream s;
    s << "the sensor height " << o.z() << " m is out of the octree's range";
    throw std::invalid_argument(s.str());
  }
  ScanInsertStats stats;
  Slice& slice = slice_for(z_key);
  const std::vector<Eigen::Vector2d>& dirs = beam_directions(scan);
  const Eigen::Matrix2d planar = global_from_sensor.linear().topLeftCorner<2, 2>();
  const double inv_res = 1.0 / window_.resolution;
  const double gx = (o.x() - window_.origin.x()) * inv_res;
  const double gy = (o.y() - window_.origin.y()) * inv_res;
  const int nx = window_.size_x, ny = window_.size_y;

  if (++generation_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    generation_ = 1;
  }
  touched_.clear();
  auto collect = [&](int mx, int my, uint8_t verdict) {
    const std::size_t i = static_cast<std::size_t>(my) * nx + mx;
    if (stamp_[i] != generation_) {
      stamp_[i] = generation_;
      verdict_[i] = verdict;
      touched_.push_back(i);
    } else if (verdict == kHit) {
      verdict_[i] = kHit;
    }
  };
  const double raytrace = config_.raytrace_max_range;
  for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
    const double r = scan.ranges[b];
    if (std::isnan(r) || r == -std::numeric_limits<double>::infinity()) continue;
    const bool no_return = r == std::numeric_limits<double>::infinity();
    if (!no_return && (r < scan.range_min || r > scan.range_max)) continue;
    ++stats.beams_used;
    const Eigen::Vector2d d = planar * dirs[b] * inv_res;
    const double clear_length = std::min(r, raytrace);
    // A ray that reaches its end point leaves the end point's cell alone; one cut short by
    // the raytrace range clears through its last cell.
    trace_segment(gx, gy, gx + clear_length * d.x(), gy + clear_length * d.y(), nx, ny,
                  /*include_end=*/clear_length < r,
                  [&](int mx, int my) { collect(mx, my, kMiss); });
    if (!no_return && r <= config_.obstacle_max_range) {
      const double ex = gx + r * d.x(), ey = gy + r * d.y();
      if (ex >= 0.0 && ey >= 0.0 && ex < nx && ey < ny) {
        collect(static_cast<int>(ex), static_cast<int>(ey), kHit);
      }
    }
  }

  // One log-odds update a leaf, inner nodes left for later (OctoMap's lazy evaluation).
  const float hit = tree_->getProbHitLog(), miss = tree_->getProbMissLog();
  slice_changed_.clear();
  for (const std::size_t i : touched_) {
    octomap::OcTreeNode*& leaf = slice.leaves[i];
    const float update = verdict_[i] == kHit ? hit : miss;
    if (leaf != nullptr) {
      tree_->updateNodeLogOdds(leaf, update);
    } else {
      leaf = tree_->updateNode(key_of(i, z_key), update, /*lazy_eval=*/true);
    }
    if (slice.projected) {
      const uint8_t now = static_cast<uint8_t>(tree_->isNodeOccupied(leaf) ? Column::Occupied
                                                                           : Column::Free);
      if (slice.state[i] != now) {
        slice.state[i] = now;
        slice_changed_.push_back(i);
      }
    }
  }
  update_inner_nodes(z_key);
  const std::size_t before = changed.size();
  for (const std::size_t i : slice_changed_) {
    const uint8_t old = columns_[i];
    recompute_column(i);
    if (columns_[i] != old) changed.push_back(i);
  }
  stats.cells_updated = static_cast<int>(touched_.size());
  stats.columns_changed = static_cast<int>(changed.size() - before);
  return stats;
}

void ObstacleLayer::update_inner_nodes(uint16_t z_key) {
  // Level by level from the leaves' parents up: each inner node above a touched leaf once.
  level_keys_.clear();
  for (const std::size_t i : touched_) level_keys_.push_back(key_of(i, z_key));
  const int nx = window_.size_x;
  const unsigned depth = tree_->getTreeDepth();
  for (unsigned level = 1; level < depth && !level_keys_.empty(); ++level) {
    if (++inner_generation_ == 0) {
      std::fill(inner_stamp_.begin(), inner_stamp_.end(), 0);
      inner_generation_ = 1;
    }
    next_keys_.clear();
    for (const octomap::OcTreeKey& k : level_keys_) {
      const int rx = (k[0] >> level) - (key_x0_ >> level);
      const int ry = (k[1] >> level) - (key_y0_ >> level);
      const std::size_t slot = static_cast<std::size_t>(ry) * nx + rx;
      if (inner_stamp_[slot] == inner_generation_) continue;
      inner_stamp_[slot] = inner_generation_;
      next_keys_.push_back(k);
      octomap::OcTreeNode* node = tree_->search(k, depth - level);
      if (node != nullptr && tree_->nodeHasChildren(node)) node->updateOccupancyChildren();
    }
    level_keys_.swap(next_keys_);
  }
  octomap::OcTreeNode* root = tree_->getRoot();
  if (root != nullptr && tree_->nodeHasChildren(root)) root->updateOccupancyChildren();
}

void ObstacleLayer::recompute_column(std::size_t index) {
  uint8_t best = static_cast<uint8_t>(Column::Unknown);
  for (const auto& s : slices_) {
    if (s->projected) best = std::max(best, s->state[index]);
  }
  columns_[index] = best;
}

void ObstacleLayer::move_origin(int dx, int dy) {
  if (dx == 0 && dy == 0) return;
  const int nx = window_.size_x, ny = window_.size_y;
  window_.origin += Eigen::Vector2d(dx, dy) * window_.resolution;
  const bool keys_in_reach =
      key_x0_ + dx > kKeyMargin && key_y0_ + dy > kKeyMargin &&
      key_x0_ + dx + nx < 2 * kKeyCentre - kKeyMargin &&
      key_y0_ + dy + ny < 2 * kKeyCentre - kKeyMargin;
  if (std::abs(dx) >= nx || std::abs(dy) >= ny || !keys_in_reach) {
    // Nothing stays in view (or the octree would run out of keys): start afresh.
    clear();
    return;
  }
  // Shift the 2D arrays: new cell (mx, my) is old cell (mx + dx, my + dy). The octree leaves of
  // the cells that leave stay in the tree, unreferenced, until compact() drops them (OctoMap's
  // deleteNode cannot remove a last child without tripping its own assertion).
  auto shift = [&](auto& cells, auto empty) {
    auto old = cells;
    std::fill(cells.begin(), cells.end(), empty);
    for (int my = std::max(0, -dy); my < std::min(ny, ny - dy); ++my) {
      for (int mx = std::max(0, -dx); mx < std::min(nx, nx - dx); ++mx) {
        cells[window_.index(mx, my)] = old[window_.index(mx + dx, my + dy)];
      }
    }
  };
  for (auto& s : slices_) {
    shift(s->leaves, static_cast<octomap::OcTreeNode*>(nullptr));
    shift(s->state, static_cast<uint8_t>(Column::Unknown));
  }
  shift(columns_, static_cast<uint8_t>(Column::Unknown));
  key_x0_ += dx;
  key_y0_ += dy;
  // A cell that enters may find a leaf it left behind earlier: it starts unknown again.
  for (auto& s : slices_) {
    for (int my = 0; my < ny; ++my) {
      const bool row_stayed = my + dy >= 0 && my + dy < ny;
      for (int mx = 0; mx < nx; ++mx) {
        if (row_stayed && mx + dx >= 0 && mx + dx < nx) continue;
        const std::size_t i = window_.index(mx, my);
        octomap::OcTreeNode* stale = tree_->search(key_of(i, s->z_key));
        if (stale != nullptr) {
          stale->setLogOdds(0.0f);
          s->leaves[i] = stale;
        }
      }
    }
  }
  const std::size_t referenced = slices_.size() * window_.cell_count();
  if (tree_->size() > 4 * referenced + 1024) compact();
}

void ObstacleLayer::compact() {
  rebuild([](std::size_t) { return true; });
}

void ObstacleLayer::rebuild(const std::function<bool(std::size_t)>& keep) {
  // A fresh tree holding the kept window leaves only, with their log-odds; the window's keys
  // stay. A cell not kept is unknown.
  std::unique_ptr<octomap::OcTree> fresh = make_tree();
  for (auto& s : slices_) {
    for (std::size_t i = 0; i < s->leaves.size(); ++i) {
      if (s->leaves[i] == nullptr) continue;
      if (keep(i)) {
        s->leaves[i] = fresh->setNodeValue(key_of(i, s->z_key), s->leaves[i]->getLogOdds(),
                                           /*lazy_eval=*/true);
      } else {
        s->leaves[i] = nullptr;
        s->state[i] = static_cast<uint8_t>(Column::Unknown);
      }
    }
  }
  fresh->updateInnerOccupancy();
  tree_ = std::move(fresh);
}

void ObstacleLayer::clear_except_within(const Eigen::Vector2d& centre, double radius) {
  if (!centre.allFinite()) {
    throw std::invalid_argument("the centre of the region to keep is not finite");
  }
  if (!std::isfinite(radius) || radius < 0.0) {
    std::ostringstream s;
    s << "the radius of the region to keep must be finite and not negative, not " << radius;
    throw std::invalid_argument(s.str());
  }
  const double r2 = radius * radius;
  const int nx = window_.size_x;
  rebuild([&](std::size_t i) {
    const Eigen::Vector2d c =
        window_.map_to_world(static_cast<int>(i % nx), static_cast<int>(i / nx));
    return (c - centre).squaredNorm() <= r2;
  });
  for (std::size_t i = 0; i < columns_.size(); ++i) recompute_column(i);
}

void ObstacleLayer::clear() {
  tree_->clear();
  slices_.clear();
  std::fill(columns_.begin(), columns_.end(), static_cast<uint8_t>(Column::Unknown));
  reset_anchor();
}

}  // namespace veer::costmap
