// Moving obstacles and their predicted futures: what the local planners check their
// candidates against, step by step in time.
//
// A MovingObstacle is what a source knows of a mover now (the laser tracker's constant-velocity
// estimate, or a source that knows its future path: the simulator's ground truth for the
// oracle runs). A MotionModel turns it into a centre and an uncertainty at each time ahead;
// predict() tabulates every mover over the planner's horizon once a cycle, so that the
// planner's time-indexed check is a lookup. Constant velocity (with the turn back at walls
// that turn_back_at_obstacles sets) is the model here; a learned or social model is another
// MotionModel.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace veer::dwa {

/// A moving obstacle in the costmap's frame: a disc moving at constant velocity from
/// `position` at the cycle's time, until `turn_back` seconds ahead (when it meets a static
/// obstacle), then back the way it came at the same speed. When its source knows its future
/// (`path` not empty), path[k] is its centre (k + 1) * path_dt seconds ahead, and past the
/// path's end it goes on at `velocity` from the last point.
struct MovingObstacle {
  Eigen::Vector2d position{0.0, 0.0};
  Eigen::Vector2d velocity{0.0, 0.0};
  double radius{0.0};
  double turn_back{std::numeric_limits<double>::infinity()};
  std::vector<Eigen::Vector2d> path{};
  double path_dt{0.0};

  /// Its centre `t` seconds ahead (t >= 0).
  Eigen::Vector2d at(double t) const;
  /// Whether the source knows its future (a path), rather than a velocity to extrapolate.
  bool known_future() const { return !path.empty() && path_dt > 0.0; }
};

/// Bounds on what a mover may be; anything outside them is bad input.
struct MoverLimits {
  double max_speed{5.0};   ///< m/s: faster is no person, cart or robot indoors
  double max_radius{3.0};  ///< m: larger is a wall the tracker took for a mover
};

/// Drops the movers with a non-finite value, a negative or too large radius, a speed over
/// the limit or a bad path, and returns how many it dropped; `why` (when given) gets the
/// first reason, naming the mover by its index.
int drop_bad_movers(std::vector<MovingObstacle>& moving, const MoverLimits& limits,
                    std::string* why = nullptr);

/// How a mover moves on: its centre, and how far the truth may lie from it, t seconds ahead.
class MotionModel {
 public:
  virtual ~MotionModel() = default;
  virtual Eigen::Vector2d centre(const MovingObstacle& m, double t) const = 0;
  virtual double uncertainty(const MovingObstacle& m, double t) const = 0;
};

/// Constant velocity (turning back where MovingObstacle::turn_back says, following the path
/// when the source knows one), with an uncertainty that grows `growth` m/s up to `growth_cap`
/// (none for a known future).
class ConstantVelocityModel final : public MotionModel {
 public:
  ConstantVelocityModel(double growth, double growth_cap);
  Eigen::Vector2d centre(const MovingObstacle& m, double t) const override { return m.at(t); }
  double uncertainty(const MovingObstacle& m, double t) const override;

 private:
  double growth_, growth_cap_;
};

/// Every mover tabulated at t_k = k dt, k = 0..steps: its centre, its nominal radius (grown by
/// `margin`) and its grown radius (the nominal one, `buffer` and the model's uncertainty at
/// t_k: the room a planner keeps from it when it can).
struct Prediction {
  double dt{0.05};
  int steps{0};
  struct Track {
    std::vector<double> x, y;          ///< centre at step k
    std::vector<double> radius;        ///< grown radius at step k
    std::vector<double> nominal;       ///< radius + margin at step k (no uncertainty)
  };
  std::vector<Track> movers;
  bool empty() const { return movers.empty(); }
};

/// The walls of an occupancy grid (row-major, `occupied` per cell): the connected occupied
/// regions (8-neighbours) whose bounding box is at least `min_extent` metres across either
/// way, as lethal cells; every other cell free. Movers turn back at walls; a post, which a
/// mover goes round (on a side the prediction cannot know), turns none back.
std::vector<uint8_t> walls_of(const std::vector<bool>& occupied, int size_x, int size_y,
                              double resolution, double min_extent);

/// Tabulates `moving` over `steps` steps of `dt` with `model`.
Prediction predict(const std::vector<MovingObstacle>& moving, const MotionModel& model, double dt,
                   int steps, double margin, double buffer = 0.0);

}  // namespace veer::dwa
