// Moving obstacles from the laser: the scan's points that the static map does not explain,
// cut into clusters, each cluster followed by an interacting multiple model (IMM) filter of two
// constant-velocity Kalman filters, a steady one and a manoeuvring one (Bar-Shalom, Li and
// Kirubarajan, "Estimation with Applications to Tracking and Navigation", 11.6). What the
// planners predict the movers from.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace veer::dwa {

struct TrackerConfig {
  double cluster_gap{0.15};        ///< m: neighbouring beams' points farther apart start a new cluster
  int min_cluster_points{3};       ///< fewer points are noise
  double max_cluster_radius{0.6};  ///< m: larger clusters are walls or structure, not movers
  double gate{0.6};                ///< m: the farthest a cluster may lie from a track's prediction
  double process_noise{0.5};       ///< m/s^2: the white acceleration of the steady model
  /// m/s^2: the white acceleration of the manoeuvring model, which follows a mover that
  /// starts, stops or turns within a few scans; 0 leaves the steady model alone (a plain
  /// Kalman filter).
  double maneuver_noise{4.0};
  /// 1/s: how often a mover is taken to switch between steady motion and a manoeuvre (the
  /// IMM's Markov switching rate; per scan 1 - exp(-rate dt)).
  double maneuver_rate{0.3};
  double measurement_noise{0.05};  ///< m: the centroid's standard deviation
  double lifetime{1.0};            ///< s: a track unseen this long is dropped
  /// s: but one predicted inside the laser's blind zone (nearer the laser than the scan's
  /// range_min, plus its radius), where it cannot be seen, is kept this long.
  double blind_lifetime{3.0};
  /// m: no mover is tracked as smaller than this (a laser sees part of a mover's side, and a
  /// mover seen edge on or half hidden looks thin).
  double min_radius{0.1};
  int confirm_hits{3};             ///< updates before a track counts
  double moving_speed{0.08};       ///< m/s: slower confirmed tracks are treated as standing
  /// A cluster that touches the predicted discs of two confirmed tracks, apart and both
  /// narrower than it, is two movers run together: it is cut in two where its points part
  /// between them (Tracker::split_merged).
  bool split_merged{true};

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// A cluster of scan points: its centroid and the radius of the disc about it that holds them.
struct Cluster {
  Eigen::Vector2d centroid{0.0, 0.0};
  double radius{0.0};
  int points{0};
  size_t first{0};  ///< index of its first point in the input
};

/// A laser sees only the near side of an object: the centroid of a disc's visible half lies
/// 2r/pi in front of its centre. The cluster's centre moved that far away from `sensor`, with
/// r half the cluster's width across the line of sight, and its radius grown to hold the
/// points from there (and at least r). `points` are those the cluster was cut from.
Cluster behind_the_visible_side(const Cluster& cluster, const std::vector<Eigen::Vector2d>& points,
                                const Eigen::Vector2d& sensor);

/// Cuts points (in scan order, NaN-free) into clusters at gaps wider than `gap`, keeps those
/// of at least `min_points` and radius at most `max_radius`.
std::vector<Cluster> cluster_points(const std::vector<Eigen::Vector2d>& points, double gap,
                                    int min_points, double max_radius);

struct Track {
  uint32_t id{0};
  Eigen::Vector2d position{0.0, 0.0};
  Eigen::Vector2d velocity{0.0, 0.0};
  double radius{0.0};
  int hits{0};
  double last_seen{0.0};
  bool confirmed{false};
  /// The covariance of [x, y, vx, vy].
  Eigen::Matrix4d covariance{Eigen::Matrix4d::Identity()};
  /// The IMM's models (0 steady, 1 manoeuvring): each one's state [x, y, vx, vy], its
  /// covariance and its probability. position, velocity and covariance are their mixture.
  struct Model {
    Eigen::Vector4d state{Eigen::Vector4d::Zero()};
    Eigen::Matrix4d covariance{Eigen::Matrix4d::Identity()};
    double probability{0.5};
  };
  std::array<Model, 2> models{};
};

class Tracker {
 public:
  /// Throws std::invalid_argument on a bad config.
  explicit Tracker(TrackerConfig config);

  /// One scan's points at time `t` (seconds, increasing), all in one fixed frame (odom).
  /// `is_static`, when given, says whether a point lies on the static map; clusters whose
  /// points mostly do are not tracked.
  /// `sensor`, when given, is where the laser was (in the same frame): each cluster's centre
  /// is then placed behind its visible side (behind_the_visible_side).
  /// `blind_range` is the laser's range_min: a track predicted within it of `sensor` (plus
  /// its radius) is out of sight, and kept up to blind_lifetime.
  void update(double t, const std::vector<Eigen::Vector2d>& points,
              const std::function<bool(const Eigen::Vector2d&)>& is_static = {},
              const std::optional<Eigen::Vector2d>& sensor = std::nullopt, double blind_range = 0.0);

  /// Every live track.
  const std::vector<Track>& tracks() const { return tracks_; }
  /// The confirmed tracks moving faster than moving_speed, predicted to time `t`.
  std::vector<Track> moving(double t) const;

  void reset() { tracks_.clear(); }

  /// The clusters with each that two confirmed tracks' predictions share cut in two: where,
  /// in scan order, its points part best into those nearer the one track and those nearer
  /// the other (when each part keeps min_cluster_points). The tracks are as predicted to the
  /// scan's time.
  std::vector<Cluster> split_merged(const std::vector<Cluster>& clusters,
                                    const std::vector<Eigen::Vector2d>& points) const;
  const TrackerConfig& config() const { return config_; }

 private:
  TrackerConfig config_;
  std::vector<Track> tracks_;
  uint32_t next_id_{1};
  double last_t_{0.0};
  bool started_{false};
};

}  // namespace veer::dwa
