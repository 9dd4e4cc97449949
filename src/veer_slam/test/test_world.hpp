// A synthetic world for the tests: an 8 m x 6 m room with an L-shaped wall and a pillar
// (so no pose is ambiguous), and an exact 2D laser over it.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <vector>

#include "veer_slam/graph_slam.hpp"
#include "veer_slam/hector_slam.hpp"

namespace veer::slam::test {

struct Segment {
  Eigen::Vector2d a, b;
};

struct Room {
  double half_x{4.0}, half_y{3.0};
  std::vector<Segment> walls;

  Room() {
    const double x = half_x, y = half_y;
    walls = {{{-x, -y}, {x, -y}}, {{x, -y}, {x, y}}, {{x, y}, {-x, y}}, {{-x, y}, {-x, -y}},
             {{1.5, 1.0}, {2.5, 1.0}}, {{2.5, 1.0}, {2.5, 2.2}},           // an L
             {{-2.0, -1.5}, {-1.6, -1.5}}, {{-1.6, -1.5}, {-1.6, -1.1}},  // a pillar
             {{-1.6, -1.1}, {-2.0, -1.1}}, {{-2.0, -1.1}, {-2.0, -1.5}},
             {{-3.0, 1.5}, {-1.0, 2.5}}};                                 // a slanted wall
  }

  /// The range along the ray from `o` in direction `angle`, or +inf.
  double cast(const Eigen::Vector2d& o, double angle) const {
    const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
    double best = std::numeric_limits<double>::infinity();
    for (const auto& w : walls) {
      const Eigen::Vector2d e = w.b - w.a;
      const double den = d.x() * (-e.y()) - d.y() * (-e.x());
      if (std::abs(den) < 1e-12) continue;
      const Eigen::Vector2d r = w.a - o;
      const double t = (r.x() * (-e.y()) - r.y() * (-e.x())) / den;
      const double u = (d.x() * r.y() - d.y() * r.x()) / den;
      if (t > 1e-9 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
    }
    return best;
  }

  /// A 361-beam, 360-degree scan from laser pose `p`.
  LaserScan2D scan(const Pose2D& p, int beams = 361) const {
    LaserScan2D s;
    s.angle_min = -M_PI;
    s.angle_increment = 2 * M_PI / beams;
    s.range_min = 0.05;
    s.range_max = 20.0;
    for (int i = 0; i < beams; ++i) {
      s.ranges.push_back(static_cast<float>(cast({p.x, p.y}, p.theta + s.angle_min + i * s.angle_increment)));
    }
    return s;
  }
};

/// Laser pose of step `i` of a walk round the room's middle on an ellipse, 24 steps a lap.
inline Pose2D room_walk(int i) {
  const double phi = 2.0 * M_PI * i / 24.0;
  return {1.5 * std::cos(phi) - 0.5, 1.2 * std::sin(phi), phi + M_PI / 2};
}

/// Graph SLAM with small submaps (4 scans before the next), every scan a node, so that
/// submaps finish within a lap of the walk and a second lap closes loops against the first.
inline GraphSlamConfig small_submap_config() {
  GraphSlamConfig c;
  c.local.scans_per_submap = 4;
  c.local.submap.size = 20.0;
  c.local.insert_distance = 0.0;
  c.global.optimize_every_n_nodes = 5;
  c.global.search_every_n_nodes = 1;
  return c;
}

/// Steps [first, last) of the room walk into `slam`, odometry the truth; the first step's
/// pose, moved by `start_error`, is the initial pose. Ends with a last optimisation.
inline void walk_room(GraphSlam& slam, int first, int last, const Pose2D& start_error = {}) {
  const Room room;
  slam.set_initial_pose(room_walk(first) * start_error);
  for (int i = first; i < last; ++i) slam.process(room.scan(room_walk(i)), room_walk(i));
  slam.finish();
}

}  // namespace veer::slam::test
