// The Dynamic Window Approach (Fox, Burgard and Thrun 1997) exactly as the paper ("Obstacle
// Avoidance for Autonomous Mobile Robots Based on Mapping Method") writes it, and fast:
//
//   window (eq. 2)       V_d = {(v, w) : |v - v0| <= a_v dt, |w - w0| <= a_w dt}
//   admissible (eq. 1)   V_a = {(v, w) : v <= sqrt(2 dist(v, w) a_v), |w| <= sqrt(2 dist(v, w) a_w)}
//                        (with dist less the distance covered in reaction_time, see below)
//   search space (eq. 3) V_r = V_s ∩ V_d ∩ V_a
//   objective (eq. 4)    G = alpha heading + beta dist + gamma velocity, each term normalized
//                        over the cycle's admissible candidates, maximized over V_r.
//
// Each candidate (v, w) is rolled forward as a circular arc over sim_time at sim_dt steps; at
// every step the footprint (covered by a few discs, see FootprintDiscs) is checked against a
// DistanceField of the local costmap, and optionally against the predicted positions of
// moving obstacles at that step's time (prediction_time ahead at most).
//
// Definitions (where the paper leaves them open, ours, after Fox et al.):
// - dist(v, w) is the distance travelled along the curvature before the footprint first
//   touches an obstacle (the centre's arc length plus the circumscribed radius times the
//   turned angle, so that turning in place counts), capped at dist_cap. The curve is followed
//   for sim_time and then on, up to three times as long, until dist_cap is covered, so that
//   dist looks as far ahead as Fox's "distance to the closest obstacle on the curvature".
//   The same dist enters eq. 1 (braking at dec_v for v, acc_w for w) and eq. 4. In eq. 1
//   the braking may start reaction_time late (0 by default, the paper's eq. 1): the chosen
//   command holds until the next cycle, so the room to stop in is dist less what is covered
//   meanwhile. Braking assumed to start at once lets the controller pick an arc on the very
//   edge of admissibility and find nothing admissible a cycle later, at speed (paper case 3
//   at a 1.5 m look-ahead ran into the post that way; the paper's robot uses 0.3 s).
// - heading is 1 - |angle| / pi, with `angle` between the robot's heading at the end of
//   sim_time (or the last pose before a collision) and the direction from there to the
//   target (the look-ahead point on the global plan, or the goal).
// - velocity is v.
// - normalization divides each term by its largest value over the admissible candidates (a
//   term that is zero for all of them contributes zero).
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "veer_core/footprint.hpp"
#include "veer_core/pose2d.hpp"
#include "veer_dwa/distance_field.hpp"
#include "veer_dwa/prediction.hpp"

namespace veer::dwa {

struct DwaConfig {
  /// The local planner: the space-time planner (spacetime.hpp), or the paper's DWA (this
  /// file) for the paper's experiments.
  enum class Planner : uint8_t { kSpaceTime, kDwa };
  Planner planner{Planner::kSpaceTime};
  // Velocity and acceleration limits of the robot (V_s and the window).
  double max_v{0.6};      ///< m/s
  double min_v{0.0};      ///< m/s, <= 0 to allow reversing
  double max_w{1.0};      ///< rad/s
  double acc_v{0.3};      ///< m/s^2, speeding up
  double dec_v{0.3};      ///< m/s^2, braking (also used by eq. 1)
  double acc_w{1.0};      ///< rad/s^2
  double control_period{0.05};  ///< s, the window's dt (20 Hz)
  /// s: how late braking starts in eq. 1 (a command holds until the next cycle); 0 (the
  /// default) is the paper's eq. 1 exactly.
  double reaction_time{0.0};
  // Sampling and rollout.
  int v_samples{21};
  int w_samples{41};
  double sim_time{2.0};   ///< s
  double sim_dt{0.05};    ///< s
  // The objective (Table 1, case 1 by default).
  double alpha{0.85};
  double beta{0.15};
  double gamma{0.1};
  double dist_cap{3.0};       ///< m, how far along the curvature dist looks; the term saturates
  // The space-time planner's further terms and limits.
  double delta{0.5};          ///< weight of progress towards the plan's point ahead
  double epsilon{0.2};        ///< weight of the time to the goal
  double clearance_cap{0.5};  ///< m, the clearance term saturates here
  int first_v_samples{5};     ///< first commands: samples of v in the window
  int first_w_samples{9};     ///< and of w
  int second_v_samples{5};    ///< targets after the commit time: samples of v in [min(min_v, 0), max_v]
  int second_w_samples{9};    ///< and of w in [-max_w, max_w]
  /// m: the uncertainty that moving_growth adds to a mover's disc stops growing here.
  double moving_growth_cap{0.15};
  /// m: the room the space-time planner keeps from every mover when it can (added to the
  /// grown discs, not the nominal ones): a laser does not see what is nearer than its
  /// range_min, and a mover that near is tracked badly.
  double moving_buffer{0.3};
  double max_mover_speed{5.0};   ///< m/s: a faster mover is bad input, dropped
  double max_mover_radius{3.0};  ///< m: a larger one too
  double prediction_time{5.0};  ///< s, how far ahead moving obstacles are predicted
  /// s: an arc that meets a moving obstacle's predicted position sooner than this is
  /// inadmissible (braking does not help against something that comes at the robot); when
  /// that leaves nothing, the robot evades: the arc that meets the mover latest.
  double moving_safety_time{1.5};
  double moving_margin{0.05};  ///< m, added to every mover's radius in the checks
  /// m/s: and this times the prediction's time ahead (its velocity's uncertainty).
  double moving_growth{0.05};
  /// m, added to every disc of the footprint's cover, in every check: the distance field
  /// measures between cell centres, so an obstacle's edge and the robot's own point each lie
  /// up to half a cell's diagonal from what it measures (a robot turning on the spot beside a
  /// post touched it with 2 to 4 cm to spare by the field).
  double disc_padding{0.0};
  /// With prediction: an arc is admissible only if the robot, having driven it for
  /// reaction_time (at least a control period), can go on in a way that keeps clear of every
  /// predicted mover and static obstacle for prediction_time: holding the arc, braking along
  /// its curve to a standstill (and standing), or speeding up to max_v (min_v backwards)
  /// with its w held (an inevitable-collision-state check over those three continuations).
  /// When none is admissible the evasion is the arc whose continuations all collide latest;
  /// with moving_growth, first latest with the movers' predicted discs without the growth,
  /// then latest with the grown ones. Off (the
  /// default): the older rule (moving_safety_time, arcs clear of movers preferred); on, paper
  /// case 3 collides (docs/dwa.md).
  bool moving_continuations{false};
  /// With prediction: a mover whose straight-line prediction runs into a static obstacle
  /// (the controller's distance field: walls, posts) turns back there the way it came,
  /// rather than passing through it (MovingObstacle::turn_back, turn_back_at_obstacles).
  /// Read by the controller component, which sets each mover's turn_back with
  /// turn_back_at_obstacles (only the static map's obstacles turning it) before compute();
  /// Dwa itself predicts every mover by its own turn_back, and a library user who wants the
  /// turns calls turn_back_at_obstacles the same way.
  bool moving_turn_back{true};
  /// m: how far short of the obstacle a mover turns back.
  double moving_turn_back_clearance{0.3};
  // Moving obstacles: their predicted positions enter dist in space-time.
  bool predict_moving_obstacles{true};

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// A planar pose in the costmap's frame.
using Pose2 = veer::core::Pose2D;

/// Sets each mover's turn_back: the first time within `horizon`, in steps of `dt`, at which
/// its disc would touch a static obstacle of `field` on its straight line (no mover is
/// predicted through a wall or a post). A mover already that near one (sliding along a
/// wall) turns only where its line comes half as near again; off the field's grid nothing is
/// known and nothing turns it.
/// With `clearance`, a mover turns back as its disc comes that near the obstacle. With
/// `is_static` (whether a point lies on the static map), only an obstacle of the static map
/// turns it back: not the cells of another mover, or of anything the map does not hold.
void turn_back_at_obstacles(std::vector<MovingObstacle>& moving, const DistanceField& field,
                            double horizon, double dt, double clearance = 0.0,
                            const std::function<bool(const Eigen::Vector2d&)>& is_static = {});

/// The costmap with the lethal cells that the moving obstacles explain set free, in `buffer`
/// (which the returned view points into): the cells within `margin` of the capsule each mover
/// swept over the last `lag` seconds (its current disc, and the trail a costmap fed by older
/// scans still holds). With prediction on, the controller checks the movers at their
/// predicted positions instead of their current cells. Unknown cells stay unknown, and so do
/// the cells for whose centre `keep` (when given) is true: those the static map holds, which
/// a mover passing beside a post must not open.
core::CostmapView without_moving_obstacles(
    const core::CostmapView& view, const std::vector<MovingObstacle>& moving, double lag,
    double margin, std::vector<uint8_t>& buffer,
    const std::function<bool(const Eigen::Vector2d&)>& keep = {});

/// The discs that cover a footprint: their centres in base_link and radii. A disc footprint
/// is one disc; a polygon is covered by discs along its longer axis of its bounding box, each
/// covering a slice of the box, so the cover contains the polygon.
struct FootprintDiscs {
  std::vector<Eigen::Vector2d> centres;
  std::vector<double> radii;
  double circumscribed_radius{0.0};  ///< Of the footprint itself.
  double reach{0.0};                 ///< max over discs of |centre| + radius
  static FootprintDiscs cover(const core::Footprint& footprint, int max_discs = 4);
};

/// One evaluated candidate.
struct Candidate {
  double v{0.0}, w{0.0};
  bool admissible{false};
  bool collides{false};          ///< Some pose of the horizon is in collision.
  double collision_distance{0.0};  ///< dist(v, w) of eq. 1 (+inf when free)
  double dist{0.0};               ///< the dist term of eq. 1 and 4, capped
  double heading{0.0};            ///< in [0, 1]
  /// When the first collision of the arc is with a moving obstacle's prediction: its time.
  double mover_collision_time{std::numeric_limits<double>::infinity()};
  /// Admissible, but set aside (and counted inadmissible) because other admissible arcs meet
  /// no mover within prediction_time.
  bool deferred{false};
  /// With moving_continuations: the latest first collision (with a predicted mover or a
  /// static obstacle) over the arc's continuations (+inf: one keeps clear for
  /// prediction_time), and which one that is.
  double escape_time{std::numeric_limits<double>::infinity()};
  enum class Continuation : uint8_t { kHold, kBrake, kSpeedUp };
  Continuation continuation{Continuation::kHold};
  /// With moving_continuations: how long the held arc keeps clear of static obstacles
  /// (+inf: over the horizon).
  double static_free_time{std::numeric_limits<double>::infinity()};
  double score{0.0};              ///< G, normalized; 0 when inadmissible
  Pose2 end;                      ///< the last pose before any collision
};

/// The window (eq. 2) intersected with the limits: [v_lo, v_hi] x [w_lo, w_hi].
struct Window {
  double v_lo, v_hi, w_lo, w_hi;
};
/// The window from (v0, w0) a control period ahead.
Window dynamic_window(const DwaConfig& config, double v0, double w0);

/// `n` values from lo to hi, both included (one value when they meet), and 0 among them when
/// `add_zero` and the range holds it: the samples of a window's side.
std::vector<double> window_samples(double lo, double hi, int n, bool add_zero);

/// How an evasion's stop_reason begins (words for people; DwaResult::evading says it).
inline constexpr const char* kEvadingReason = "evading a moving obstacle";

struct DwaResult {
  bool found{false};   ///< An admissible candidate exists.
  double v{0.0}, w{0.0};  ///< The command: the best candidate, or braking when none.
  int candidates{0};
  int admissible{0};
  Candidate best{};
  /// Why it brakes or evades, when it does; an evasion's begins with kEvadingReason.
  std::string stop_reason;
  bool evading{false};      ///< Nothing admissible; the command gets out of a mover's way.
  /// The space-time planner's selector level (0: clear of the grown discs, higher: less room
  /// kept; -1: none admissible) and the chosen sequence's profile; -1 and "" from the DWA.
  int level{-1};
  const char* profile{""};
  /// The chosen trajectory, one pose a sim_dt (empty: the arc of (v, w), Dwa::rollout).
  std::vector<Pose2> path;
};

class Dwa {
 public:
  /// Throws std::invalid_argument on a bad config.
  Dwa(DwaConfig config, const core::Footprint& footprint);

  const DwaConfig& config() const { return config_; }
  const FootprintDiscs& discs() const { return discs_; }

  using Window = veer::dwa::Window;
  Window window(double v0, double w0) const { return dynamic_window(config_, v0, w0); }

  /// One control cycle: the robot at `pose` moving at (v0, w0), heading for `target`, with the
  /// costmap's distance field and (when predict_moving_obstacles) the moving obstacles.
  /// `max_v_now` caps v this cycle (e.g. to stop at the goal). When `all` is given it
  /// receives every candidate.
  DwaResult compute(const Pose2& pose, double v0, double w0, const Eigen::Vector2d& target,
                    const DistanceField& field, const std::vector<MovingObstacle>& moving = {},
                    std::optional<double> max_v_now = std::nullopt,
                    std::vector<Candidate>* all = nullptr) const;

  /// The same search done the straightforward way: no distance field, every disc of every
  /// step measured by searching the costmap's cells (distance_brute_force), no shortcuts. It
  /// gives the same result as compute(); the benchmark's baseline.
  DwaResult compute_reference(const Pose2& pose, double v0, double w0,
                              const Eigen::Vector2d& target, const core::CostmapView& view,
                              const std::vector<MovingObstacle>& moving = {},
                              std::optional<double> max_v_now = std::nullopt,
                              std::vector<Candidate>* all = nullptr) const;

  /// The poses of the arc (v, w) from `pose`, one per sim_dt, for /local_plan.
  std::vector<Pose2> rollout(const Pose2& pose, double v, double w) const;

  /// The cap of the DistanceField that compute() wants for a costmap of this resolution: far
  /// enough that a step whose centre cell is beyond it needs no disc checked for the rest of
  /// its horizon.
  double field_max_distance(double resolution) const;

 private:
  template <class Distance>
  DwaResult search(const Pose2& pose, double v0, double w0, const Eigen::Vector2d& target,
                   const Distance& distance, bool shortcut, const std::vector<MovingObstacle>& moving,
                   std::optional<double> max_v_now, std::vector<Candidate>* all) const;

  /// With moving_continuations: the candidate's escape_time and continuation, from the
  /// robot at `pose`; the held arc is free of static obstacles until t_static (+inf: over
  /// prediction_time).
  template <class Distance>
  void escape(Candidate& cand, const Pose2& pose, const Distance& distance,
              const std::vector<MovingObstacle>& moving, double t_static, double growth) const;

  /// The first time, within prediction_time, at which the held arc of `cand` meets a mover
  /// whose disc grows `growth` m/s (+inf: never).
  double first_mover_contact(const Candidate& cand, const Pose2& pose,
                             const std::vector<MovingObstacle>& moving, double growth) const;

  DwaConfig config_;
  FootprintDiscs discs_;
  int steps_{0};
};

}  // namespace veer::dwa
