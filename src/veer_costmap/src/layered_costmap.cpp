#include "veer_costmap/layered_costmap.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace veer::costmap {
namespace {

core::GridGeometry initial_geometry(const CostmapConfig& c) {
  c.validate();
  core::GridGeometry g;
  g.resolution = c.resolution;
  g.size_x = std::max(1, static_cast<int>(std::lround(c.width / c.resolution)));
  g.size_y = std::max(1, static_cast<int>(std::lround(c.height / c.resolution)));
  g.origin = c.rolling_window ? Eigen::Vector2d(-0.5 * g.size_x_metres(), -0.5 * g.size_y_metres())
                              : Eigen::Vector2d(c.origin_x, c.origin_y);
  return g;
}

core::InflationLaw law_of(const CostmapConfig& c) {
  core::InflationLaw law;
  law.inscribed_radius = c.footprint.inscribed_radius();
  law.inflation_radius = c.inflation.enabled ? c.inflation.inflation_radius : 0.0;
  law.cost_scaling_factor = c.inflation.cost_scaling_factor;
  return law;
}

}  // namespace

LayeredCostmap::LayeredCostmap(CostmapConfig config)
    : config_(std::move(config)),
      geometry_(initial_geometry(config_)),
      static_(config_.static_layer),
      inflation_(law_of(config_), config_.resolution) {
  anchor_ = geometry_.origin;
  resize(geometry_);
}

std::optional<core::InflationLaw> LayeredCostmap::inflation_law() const {
  if (!config_.inflation.enabled) return std::nullopt;
  return inflation_.law();
}

void LayeredCostmap::resize(const core::GridGeometry& geometry) {
  geometry_ = geometry;
  obstacle_ = std::make_unique<ObstacleLayer>(config_.obstacle, geometry_);
  inflation_ = InflationLayer(law_of(config_), geometry_.resolution);
  fill_static();
  base_.assign(geometry_.cell_count(), core::kFreeSpace);
  master_.assign(geometry_.cell_count(), core::kFreeSpace);
  changed_columns_.clear();
  all_dirty_ = true;
}

void LayeredCostmap::fill_static() {
  if (config_.static_layer.enabled) {
    static_.fill(geometry_, static_costs_);
  } else {
    static_costs_.assign(geometry_.cell_count(), core::kFreeSpace);
  }
}

void LayeredCostmap::set_static_map(OccupancyMap map) {
  if (!config_.static_layer.enabled) return;
  static_.set_map(std::move(map));
  if (!config_.rolling_window && static_.map_geometry() != geometry_) {
    resize(static_.map_geometry());
    return;
  }
  std::vector<uint8_t> fresh;
  static_.fill(geometry_, fresh);
  for (int my = 0; my < geometry_.size_y; ++my) {
    for (int mx = 0; mx < geometry_.size_x; ++mx) {
      const std::size_t i = geometry_.index(mx, my);
      if (fresh[i] != static_costs_[i]) dirty_.include(mx, my);
    }
  }
  static_costs_.swap(fresh);
}

bool LayeredCostmap::update_origin(double x, double y) {
  if (!config_.rolling_window) return false;
  const double res = geometry_.resolution;
  const int ox = static_cast<int>(std::lround((x - anchor_.x()) / res - 0.5 * geometry_.size_x));
  const int oy = static_cast<int>(std::lround((y - anchor_.y()) / res - 0.5 * geometry_.size_y));
  if (ox == origin_cells_x_ && oy == origin_cells_y_) return false;
  obstacle_->move_origin(ox - origin_cells_x_, oy - origin_cells_y_);
  origin_cells_x_ = ox;
  origin_cells_y_ = oy;
  geometry_.origin = obstacle_->geometry().origin;
  fill_static();
  changed_columns_.clear();  // Indices of the old window; everything is recomputed.
  all_dirty_ = true;
  return true;
}

ScanInsertStats LayeredCostmap::insert_scan(const LaserScan& scan,
                                            const Eigen::Isometry3d& global_from_sensor) {
  if (!config_.obstacle.enabled) return {};
  return obstacle_->insert_scan(scan, global_from_sensor, changed_columns_);
}

void LayeredCostmap::clear_obstacles() {
  obstacle_->clear();
  changed_columns_.clear();
  all_dirty_ = true;
}

void LayeredCostmap::clear_obstacles_except_within(const Eigen::Vector2d& centre, double radius) {
  obstacle_->clear_except_within(centre, radius);
  changed_columns_.clear();
  all_dirty_ = true;
}

uint8_t LayeredCostmap::base_cost(std::size_t index) const {
  const uint8_t s = static_costs_[index];
  switch (obstacle_->column(index)) {
    case ObstacleLayer::Column::Occupied:
      return core::kLethalObstacle;
    case ObstacleLayer::Column::Free:
      // Seen free: uncovers unknown static space, never lowers a static obstacle.
      return s == core::kNoInformation ? core::kFreeSpace : s;
    case ObstacleLayer::Column::Unknown:
      break;
  }
  return s;
}

void LayeredCostmap::inflate(const CellBox& changed) {
  // Without inflation the law's radius is 0: lethal cells only, a copy of the base.
  inflation_.update(geometry_, base_, changed, master_);
}

bool LayeredCostmap::update() {
  if (all_dirty_) {
    for (std::size_t i = 0; i < base_.size(); ++i) base_[i] = base_cost(i);
    inflate(CellBox::all(geometry_));
    all_dirty_ = false;
    changed_columns_.clear();
    dirty_ = {};
    ++version_;
    return true;
  }
  CellBox changed = dirty_;
  for (int my = dirty_.y0; my < dirty_.y1; ++my) {
    for (int mx = dirty_.x0; mx < dirty_.x1; ++mx) {
      const std::size_t i = geometry_.index(mx, my);
      base_[i] = base_cost(i);
    }
  }
  for (const std::size_t i : changed_columns_) {
    const uint8_t b = base_cost(i);
    if (b == base_[i]) continue;
    base_[i] = b;
    changed.include(static_cast<int>(i % geometry_.size_x), static_cast<int>(i / geometry_.size_x));
  }
  changed_columns_.clear();
  dirty_ = {};
  if (changed.empty()) return false;
  inflate(changed);
  ++version_;
  return true;
}

core::CostmapView LayeredCostmap::view() const {
  return core::CostmapView(geometry_, config_.global_frame, master_.data(), inflation_law());
}

std::shared_ptr<const CostmapSnapshot> LayeredCostmap::snapshot() const {
  return std::make_shared<const CostmapSnapshot>(geometry_, config_.global_frame, master_,
                                                 inflation_law(), version_);
}

}  // namespace veer::costmap
