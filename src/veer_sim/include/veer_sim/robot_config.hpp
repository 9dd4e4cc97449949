// The robot's shape and motion limits, and the two named robots the simulator knows.
#pragma once

#include <variant>

#include "veer_sim/shapes.hpp"
#include "veer_sim/world.hpp"

namespace veer::sim {

/// A robot's footprint and limits. The footprint is given in base_link (x forward, y left,
/// origin on the wheel axle), either as a polygon or as a circle; footprint_at() always
/// returns a polygon in the world frame, a circle becoming a regular 16-gon whose corners
/// lie on the circle.
struct RobotConfig {
  std::variant<Polygon, Circle> footprint{Polygon{}};
  double max_v{0.0};          // Top forward speed, m/s.
  double min_v{0.0};          // Top reverse speed as a non-positive value, m/s.
  double max_w{0.0};          // Top turn rate either way, rad/s.
  double max_acc_v{0.0};      // Largest rise in |v|, m/s^2.
  double max_dec_v{0.0};      // Largest fall in |v| (braking), m/s^2.
  double max_acc_w{0.0};      // Largest change in w either way, rad/s^2.
  double cmd_timeout_s{0.5};  // Without a new command for longer than this, the base brakes.

  /// The footprint placed at `pose` in the world frame.
  Polygon footprint_at(const Pose2D& pose) const;

  /// Throws std::invalid_argument naming the first bad field: a non-finite value, a
  /// non-positive limit or timeout, min_v > 0, a polygon with fewer than 3 points or a
  /// circle without a positive radius.
  void validate() const;

  /// The robot of the paper: two driven wheels, a body of about 0.5 m x 0.4 m centred on
  /// the axle, top speed 0.6 m/s reached about 2 s after start (0.3 m/s^2), turning at up
  /// to 1.0 rad/s with 1.0 rad/s^2. Braking at 0.3 m/s^2 and reverse at up to 0.2 m/s are
  /// our assumptions; the paper does not state them.
  static RobotConfig paper();

  /// The BARN benchmark's robot (a Clearpath Jackal): 0.508 m x 0.430 m, top speed 2.0 m/s.
  /// The other limits are our own sensible picks for planning: 2.0 m/s^2 to speed up,
  /// 3.0 m/s^2 to brake, reverse up to 0.5 m/s, 2.0 rad/s turning at 3.0 rad/s^2.
  static RobotConfig barn();
};

}  // namespace veer::sim
