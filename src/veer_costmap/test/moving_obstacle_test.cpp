// A box driving across the laser's field of view in a room, scanned by the simulator's NAV245
// model: the costmap marks it while it passes and keeps no trail once it has gone.
#include <cmath>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "veer_costmap/layered_costmap.hpp"
#include "veer_sim/laser.hpp"
#include "veer_sim/obstacle_index.hpp"

namespace veer::costmap {
namespace {

using sim::make_box;

LaserScan to_scan(const sim::Scan& s, const sim::LaserConfig& c) {
  LaserScan out;
  out.angle_min = s.angle_min;
  out.angle_increment = s.angle_increment;
  out.angle_max = s.angle_min + s.angle_increment * (s.ranges.size() - 1.0);
  out.range_min = c.range_min;
  out.range_max = c.range_max;
  out.ranges = s.ranges;
  return out;
}

class MovingBox : public ::testing::Test {
 protected:
  MovingBox() : room_(walls()), index_(walls()), laser_(nav245()) {
    CostmapConfig c;
    c.static_layer.enabled = false;
    c.width = c.height = 8.0;
    c.origin_x = c.origin_y = -4.0;
    c.obstacle.obstacle_max_range = 4.5;
    c.obstacle.raytrace_max_range = 5.0;
    costmap_ = std::make_unique<LayeredCostmap>(c);
  }
  static std::vector<sim::Shape> walls() {
    // Inner faces at +-2.96 m, off the cell boundaries.
    return {make_box(-3.06, -3.06, 3.06, -2.96), make_box(-3.06, 2.96, 3.06, 3.06),
            make_box(-3.06, -3.06, -2.96, 3.06), make_box(2.96, -3.06, 3.06, 3.06)};
  }
  static sim::LaserConfig nav245() {
    sim::LaserConfig c = sim::LaserConfig::sick_nav245();
    c.noise_stddev = 0.0;
    return c;
  }
  // Scans with the box (0.4 m square, near face at x = 1.31) centred at y, or without it.
  void scan(std::optional<double> box_y) {
    std::vector<sim::Shape> moving;
    if (box_y) moving.push_back(make_box(1.31, *box_y - 0.2, 1.71, *box_y + 0.2));
    index_.set_moving_shapes(moving);
    const sim::Scan s = laser_.scan(index_, sim::Pose2D{0.0, 0.0, 0.0}, rng_);
    Eigen::Isometry3d sensor = Eigen::Isometry3d::Identity();
    sensor.translation().z() = 0.2;
    costmap_->insert_scan(to_scan(s, laser_.config()), sensor);
    costmap_->update();
  }
  // Lethal cells farther than `margin` from every wall.
  std::vector<Eigen::Vector2d> lethal_off_the_walls(double margin) const {
    std::vector<Eigen::Vector2d> out;
    const core::CostmapView v = costmap_->view();
    for (int my = 0; my < v.size_y(); ++my) {
      for (int mx = 0; mx < v.size_x(); ++mx) {
        if (v.cost(mx, my) != core::kLethalObstacle) continue;
        const Eigen::Vector2d p = v.map_to_world(mx, my);
        if (room_.clearance(p) > margin) out.push_back(p);
      }
    }
    return out;
  }
  uint8_t cost_at(double x, double y) const { return costmap_->view().cost_at(x, y); }

  sim::ObstacleIndex room_;   // The walls only.
  sim::ObstacleIndex index_;  // The walls and the box.
  sim::LaserModel laser_;
  std::mt19937_64 rng_{1};
  std::unique_ptr<LayeredCostmap> costmap_;
};

TEST_F(MovingBox, LeavesNoTrailOnceItHasPassed) {
  // 1.25 m/s at 25 Hz: 0.05 m a scan, from y = -2.2 to y = 2.2.
  int seen = 0;
  for (int k = 0; k <= 88; ++k) {
    const double y = -2.2 + 0.05 * k;
    scan(y);
    // The near face is marked where the box is now.
    if (cost_at(1.32, y) == core::kLethalObstacle) ++seen;
    if (k == 44) {
      ASSERT_EQ(cost_at(1.32, 0.0), core::kLethalObstacle);
      ASSERT_EQ(cost_at(1.32, -1.5), core::kFreeSpace) << "already cleared behind the box";
    }
  }
  EXPECT_GT(seen, 80);
  // The box drives on out of sight; a few scans later nothing of it is left.
  for (int k = 0; k < 15; ++k) scan(std::nullopt);
  const auto trail = lethal_off_the_walls(0.08);
  EXPECT_TRUE(trail.empty()) << trail.size() << " lethal cells off the walls, the first at "
                             << trail.front().transpose();
  // The walls are all there.
  EXPECT_EQ(cost_at(2.97, 0.01), core::kLethalObstacle);
  EXPECT_EQ(cost_at(0.01, -2.97), core::kLethalObstacle);
  EXPECT_EQ(cost_at(-2.97, 1.0), core::kLethalObstacle);
}

}  // namespace
}  // namespace veer::costmap
