// The space-time local planner: the default local controller (DwaConfig::planner kSpaceTime).
//
// Where the paper's DWA (dwa.hpp) scores one constant (v, w) arc against a snapshot of the
// obstacles, this planner scores short control *sequences* rolled out in time, each checked
// at every step against the static obstacles and against every mover where the prediction
// (prediction.hpp) puts it at that step's time:
//
//   sampler    every first command (v1, w1) of the dynamic window (eq. 2, first_v_samples x
//              first_w_samples), each followed, after the commit time (a control period, or
//              reaction_time), by: holding it; braking to a stop and standing; going to each
//              target (v2, w2) of a grid over the robot's whole velocity range
//              (second_v_samples x second_w_samples: speeding up, slowing, turning, backing
//              away); swerving back the other way; and stopping, waiting 0.5 to 3 s, then
//              going straight on at top speed.
//   rollout    each sequence integrated at sim_dt over prediction_time with the acceleration
//              limits (the robot reaches each target as fast as it may, no faster), the
//              footprint's discs against the distance field, the robot against each mover's
//              disc at that step (grown by the prediction's uncertainty, and nominal). The
//              rotation is a polynomial of the step's turn, not libm: the same bytes on every
//              x86-64 machine.
//   critics    small functions of one Rollout: heading (the paper's, at sim_time), clearance
//              (the least room to static obstacles and movers over the horizon), velocity (the
//              first command's v), progress (towards the plan's point prediction_time ahead at
//              top speed) and time to goal.
//   selector   the admissible sequences are those that keep clear of everything over the
//              horizon, a standstill included (a robot may wait before a lane, never in it
//              when a mover comes through), and whose first command can still brake to a stop
//              before any mover: no inevitable collision state, given the movers' predicted
//              paths (Fraichard and Asama's braking ICS). G = alpha heading + beta clearance +
//              gamma velocity + delta progress + epsilon time, each term divided by its largest
//              value over the admissible ones (eq. 4's normalisation). When none is admissible
//              against the grown discs, the same against the nominal ones; when none is then,
//              the robot evades: the sequence whose first contact comes latest (contact while
//              standing counts as later than contact while moving), ties to clearance.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "veer_core/footprint.hpp"
#include "veer_dwa/distance_field.hpp"
#include "veer_dwa/dwa.hpp"
#include "veer_dwa/prediction.hpp"

namespace veer::dwa {

/// What a sequence does after its first command.
enum class Profile : uint8_t {
  kHold,        ///< keeps (v1, w1)
  kBrake,       ///< brakes to a standstill and stands
  kTarget,      ///< goes to (v2, w2), one of a grid over the robot's whole velocity range
  kSwerveBack,  ///< keeps (v1, w1), then from go_time turns the other way (v1, -w1)
  kWaitGo,      ///< brakes, stands until go_time, then goes straight at top speed
};
const char* profile_name(Profile p);

/// A control sequence: (v1, w1) until commit, then (v2, w2) until go_time, then (v3, w3);
/// each target reached at the acceleration limits.
struct ControlSequence {
  double v1{0.0}, w1{0.0};
  double v2{0.0}, w2{0.0};
  double v3{0.0}, w3{0.0};
  double go_time{std::numeric_limits<double>::infinity()};
  Profile profile{Profile::kHold};
  uint32_t first{0};  ///< index of its first command: the sequences that share (v1, w1)
};

/// The sampler: every first command of `window` with every profile; `v_cap` caps the speed
/// the profiles go to (top speed, or less near the goal).
std::vector<ControlSequence> sample_sequences(const DwaConfig& config, const Dwa::Window& window,
                                              double v_cap);

/// Where the critics look: the look-ahead point (heading), the point to make progress to, and
/// the goal when it is near enough to reach within the horizon.
struct PlanTargets {
  Eigen::Vector2d target{0.0, 0.0};
  Eigen::Vector2d progress_point{0.0, 0.0};
  std::optional<Eigen::Vector2d> goal;
  double goal_tolerance{0.2};
};

/// One rolled-out sequence: the one data struct the critics read.
struct Rollout {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double contact_time{kInf};          ///< first contact, static or a grown mover
  double nominal_contact_time{kInf};  ///< first contact, static or a mover's nominal disc
  double static_contact_time{kInf};   ///< first contact with a static obstacle
  double brake_contact_time{kInf};    ///< its first command braked: first contact while moving
  bool moving_at_contact{false};      ///< the robot faster than 0.1 m/s at contact_time
  bool moving_at_nominal_contact{false};  ///< and at nominal_contact_time
  double static_clearance{kInf};      ///< least room to a static obstacle, capped
  double mover_clearance{kInf};       ///< least room to a mover's nominal disc, capped
  double goal_time{kInf};             ///< when within goal_tolerance of the goal
  Pose2 heading_pose{};               ///< at sim_time (or the last before contact)
  Pose2 end{};                        ///< at the horizon (or the last before contact)
  double heading{0.0}, clearance{0.0}, velocity{0.0}, progress{0.0}, time{0.0};  ///< raw terms
  double score{0.0};
  bool admissible{false};
};

/// The critics: each the raw value of one term of G from a Rollout.
double heading_critic(const Rollout& r, const PlanTargets& targets);
double clearance_critic(const Rollout& r, double cap);
double progress_critic(const Rollout& r, const Pose2& start, const PlanTargets& targets);
double time_critic(const Rollout& r, const PlanTargets& targets, double horizon, double max_v);

class SpaceTimePlanner {
 public:
  /// Throws std::invalid_argument on a bad config.
  SpaceTimePlanner(DwaConfig config, const core::Footprint& footprint);

  const DwaConfig& config() const { return config_; }
  const FootprintDiscs& discs() const { return discs_; }
  /// The steps of the horizon (prediction_time / sim_dt): what the prediction must cover.
  int steps() const { return steps_; }
  /// The cap the distance field needs.
  double field_max_distance(double resolution) const;

  /// One control cycle. `prediction` must cover steps() steps of sim_dt (predict()).
  /// `all` receives every sequence and its rollout, when given.
  DwaResult compute(const Pose2& pose, double v0, double w0, const PlanTargets& targets,
                    const DistanceField& field, const Prediction& prediction,
                    std::optional<double> max_v_now = std::nullopt,
                    std::vector<std::pair<ControlSequence, Rollout>>* all = nullptr) const;

  /// The poses of a sequence from (pose, v0, w0), one a sim_dt, over the horizon.
  std::vector<Pose2> trajectory(const Pose2& pose, double v0, double w0,
                                const ControlSequence& seq) const;

  /// Rolls one sequence out and checks it (the rollout of compute()).
  Rollout roll(const Pose2& pose, double v0, double w0, const ControlSequence& seq,
               const PlanTargets& targets, const DistanceField& field,
               const Prediction& prediction) const;

 private:
  void roll_all(const Pose2& pose, double v0, double w0, const std::vector<ControlSequence>& seqs,
                const PlanTargets& targets, const DistanceField& field, const Prediction& prediction,
                std::vector<Rollout>& out) const;

  DwaConfig config_;
  FootprintDiscs discs_;
  int steps_{0};
};

}  // namespace veer::dwa
