// AMCL: a KLD-sampling particle filter (Fox 2003) with the differential-drive odometry motion
// model, the likelihood-field laser model, low-variance resampling and augmented MCL's random
// particles for a kidnapped robot (Thrun et al., Probabilistic Robotics, 8.3). Defaults as
// Nav2's nav2_amcl, but for the recovery alphas (there 0, i.e. off).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "veer_localization/likelihood_field.hpp"
#include "veer_localization/motion_model.hpp"
#include "veer_localization/occupancy_map.hpp"

namespace veer::localization {

struct AmclConfig {
  int min_particles{500};          ///< KLD lower bound on the particle count.
  int max_particles{2000};         ///< ... and upper bound.
  double pf_err{0.05};             ///< KLD error bound epsilon.
  double pf_z{0.99};               ///< KLD quantile term, used as the z value as Nav2 does.
  double update_min_d{0.25};       ///< Filter update after this much travel (m) ...
  double update_min_a{0.2};        ///< ... or this much turn (rad).
  int resample_interval{1};        ///< Filter updates between resamplings.
  double recovery_alpha_slow{0.001};  ///< Slow average of the measurement likelihood.
  double recovery_alpha_fast{0.1};    ///< Fast average; random particles when fast < slow.
  /// Restart both averages at zero after an injection, as nav2_amcl does (one burst of
  /// random particles a drop); false keeps them going (Probabilistic Robotics, table 8.3):
  /// random particles keep coming while the fast average stays below the slow one.
  bool recovery_reset_averages{true};
  /// Lost-robot detection and sensor resetting (Lenser and Veloso 2000): a beam fits the map
  /// when, at its end point, the laser model's hit part outweighs its random part (the end
  /// within sigma_hit sqrt(2 ln(z_hit range_max / z_rand)) of an obstacle, and closer than
  /// laser_likelihood_max_dist). The filter judges itself lost when its estimate fits fewer
  /// than lost_fit of the used beams, and found again when it fits at least found_fit (a
  /// hysteresis: a wrong pose in a symmetric place may fit 0.8 of the beams, the right one
  /// all of them). While lost it updates on every scan, moving or not, so that a robot
  /// standing still relocalizes, and replaces a share 1 - best / found_fit of the resampled
  /// particles by random ones (or augmented MCL's share, if larger), with best the share the
  /// best particle fits: few while some particle already fits. lost_fit 0 turns it off
  /// (nav2_amcl: updates only after travel).
  double lost_fit{0.8};
  double found_fit{0.95};
  /// Roughening while lost: Gaussian jitter (m, rad) of every particle at each update, so
  /// that a standing robot's cloud still explores around its best hypotheses.
  double lost_jitter_xy{0.05};
  double lost_jitter_yaw{0.05};
  /// While lost the random particles are not drawn uniformly but are the best of this many
  /// uniform poses in free space, scored on the scan with a quarter of max_beams (a proposal
  /// from the measurement, as in Mixture-MCL, Thrun et al. 2001); 0: uniform.
  int lost_candidates{20000};
  DiffDriveNoise noise{};          ///< alpha1..alpha4.
  int max_beams{60};               ///< Beams used a scan, evenly spaced.
  /// "likelihood_field": nav2_amcl's, weight 1 + sum of p^3 over the beams (flat: tolerant of
  /// map errors, slow to correct). "likelihood_field_product": the textbook likelihood, the
  /// product of p over the beams (Probabilistic Robotics, table 6.3), for sparse scans far apart.
  std::string laser_model{"likelihood_field"};
  double z_hit{0.5};
  double z_rand{0.5};
  double sigma_hit{0.2};           ///< m
  double laser_likelihood_max_dist{2.0};  ///< Cap of the distance field (m).
  double laser_min_range{-1.0};    ///< Shorter beams ignored; < 0: the scan's own minimum.
  double laser_max_range{100.0};   ///< Longer beams ignored; < 0: the scan's own maximum.
  int min_valid_beams{10};         ///< A scan with fewer usable beams does not update the filter.
  double max_odom_jump_m{2.0};     ///< An odometry step longer than this between updates ...
  double max_odom_jump_rad{1.5};   ///< ... or turning more is a jump: not applied, reported.
  uint32_t seed{1};

  /// Empty, or what is wrong.
  std::string validate() const;
};

struct Particle {
  Pose2D pose;
  double weight{0.0};
};

/// A scan in the robot base frame: `ranges[i]` at `angle_min + i * angle_increment` in the
/// laser frame, the laser at `base_from_laser`.
struct RangeScan {
  std::vector<float> ranges;
  double angle_min{0.0};
  double angle_increment{0.0};
  double range_min{0.0};
  double range_max{0.0};
  Pose2D base_from_laser{};
};

/// The estimate: the weighted mean of the heaviest particle cluster and its covariance
/// (x, y, theta).
struct PoseEstimate {
  Pose2D pose;
  Eigen::Matrix3d covariance{Eigen::Matrix3d::Zero()};
  double cluster_weight{0.0};  ///< Share of the total weight in that cluster.
};

/// What an update did.
struct AmclStep {
  bool updated{false};      ///< Motion and measurement applied.
  bool resampled{false};
  int random_particles{0};  ///< Injected by augmented MCL or sensor resetting this update.
  double fit{-1.0};         ///< Share of the used beams the estimate fits (-1: not computed).
  double best_fit{-1.0};    ///< ... and the best particle.
  bool lost{false};         ///< The filter judges itself lost (fit < lost_fit) after it.
  std::string warning;      ///< Empty, or why the scan or odometry was not used.
};

class Amcl {
 public:
  Amcl(const AmclConfig& config, const OccupancyMap& map);
  Amcl(const Amcl&) = delete;
  Amcl& operator=(const Amcl&) = delete;

  /// Replaces the map (the particles are kept).
  void set_map(const OccupancyMap& map);
  /// Particles from a Gaussian at `mean` with `covariance` (x, y, theta).
  void initialize(const Pose2D& mean, const Eigen::Matrix3d& covariance);
  /// Particles spread uniformly over the map's free cells, max_particles of them.
  void global_localization();

  /// Base pose `odom` (odometry frame) and a scan taken there. The filter updates when the
  /// odometry moved past update_min_d / update_min_a since its last update, on the first
  /// scan after (re)initialisation, or when `force`.
  AmclStep update(const Pose2D& odom, const RangeScan& scan, bool force = false);

  PoseEstimate estimate() const;
  /// The transform that puts the odometry onto the map: estimate * (odometry at the last
  /// filter update)^-1. Between updates the robot's pose is map_from_odom() * odom.
  Pose2D map_from_odom() const;
  const std::vector<Particle>& particles() const { return particles_; }
  const AmclConfig& config() const { return config_; }
  const LikelihoodField& field() const { return *field_; }
  /// The likelihood-field measurement of `scan` at base pose `pose`: 1 + sum over the used
  /// beams of p^3, as AMCL's likelihood_field model.
  double measurement_likelihood(const Pose2D& pose, const RangeScan& scan) const;
  /// The product model's log-likelihood: sum of log p over the used beams; `beams` gets
  /// their count.
  double measurement_log_likelihood(const Pose2D& pose, const RangeScan& scan, int& beams) const;
  /// Share of the used beams of `scan` whose end points fit the map from base pose `pose`
  /// (see AmclConfig::lost_fit); 0 when no beam is used.
  double fit(const Pose2D& pose, const RangeScan& scan) const;
  /// The filter judged itself lost at its last update (or was spread by global_localization).
  bool lost() const { return lost_; }
  /// The KLD-sampling bound for `k` occupied histogram bins, clamped to [min, max] particles.
  int kld_limit(int k) const;
  double w_slow() const { return w_slow_; }
  double w_fast() const { return w_fast_; }

 private:
  void resample(AmclStep& step, double reset_share, const RangeScan& scan);
  Pose2D random_free_pose();
  /// `count` poses for sensor resetting: the best of lost_candidates uniform free poses on
  /// `scan` (or uniform ones when lost_candidates is 0).
  std::vector<Pose2D> reset_poses(std::size_t count, const RangeScan& scan);

  AmclConfig config_;
  std::unique_ptr<LikelihoodField> field_;
  std::vector<std::pair<int, int>> free_cells_;
  std::vector<Particle> particles_;
  std::mt19937 rng_;
  std::optional<Pose2D> last_update_odom_;
  bool force_next_{true};
  bool lost_{false};
  int updates_since_resample_{0};
  double w_slow_{0.0}, w_fast_{0.0};
};

}  // namespace veer::localization
