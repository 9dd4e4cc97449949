#include "veer_dwa/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

namespace veer::dwa {
namespace {

void require(bool ok, const char* field, const char* reason) {
  if (!ok) throw std::invalid_argument(std::string("TrackerConfig.") + field + ": " + reason);
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }

// The cluster of points [from, to): their centroid and the radius about it that holds them.
Cluster cluster_of(const std::vector<Eigen::Vector2d>& points, size_t from, size_t to) {
  Cluster c;
  c.first = from;
  c.points = static_cast<int>(to - from);
  for (size_t i = from; i < to; ++i) c.centroid += points[i];
  c.centroid /= c.points;
  for (size_t i = from; i < to; ++i) c.radius = std::max(c.radius, (points[i] - c.centroid).norm());
  return c;
}


// The covariance a white acceleration of `sigma` (m/s^2) adds to [x, y, vx, vy] over dt.
Eigen::Matrix4d white_acceleration(double sigma, double dt) {
  const double q = sigma * sigma;
  const double dt2 = dt * dt, dt3 = dt2 * dt / 2.0, dt4 = dt2 * dt2 / 4.0;
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
  Q(0, 0) = Q(1, 1) = dt4 * q;
  Q(0, 2) = Q(2, 0) = Q(1, 3) = Q(3, 1) = dt3 * q;
  Q(2, 2) = Q(3, 3) = dt2 * q;
  return Q;
}

// The track's position, velocity and covariance: the mixture of its models.
void combine(Track& tr) {
  Eigen::Vector4d x = Eigen::Vector4d::Zero();
  for (const Track::Model& m : tr.models) x += m.probability * m.state;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  for (const Track::Model& m : tr.models) {
    const Eigen::Vector4d d = m.state - x;
    P += m.probability * (m.covariance + d * d.transpose());
  }
  tr.position = x.head<2>();
  tr.velocity = x.tail<2>();
  tr.covariance = P;
}

// The IMM's prediction over dt: the models mixed by the chance of a switch, each predicted
// at constant velocity with its own white acceleration.
void imm_predict(Track& tr, const TrackerConfig& config, double dt) {
  const double noise[2] = {config.process_noise, config.maneuver_noise};
  const double p_switch = config.maneuver_noise > 0.0 ? 1.0 - std::exp(-config.maneuver_rate * dt) : 0.0;
  std::array<Track::Model, 2> mixed = tr.models;
  for (int j = 0; j < 2; ++j) {
    // The chance of model j after the switch, and of each model i before it given j after.
    double w[2];
    double c = 0.0;
    for (int i = 0; i < 2; ++i) {
      w[i] = (i == j ? 1.0 - p_switch : p_switch) * tr.models[i].probability;
      c += w[i];
    }
    mixed[j].probability = c;
    if (c <= 1e-300) continue;  // a model with no chance keeps its state
    mixed[j].state = (w[0] * tr.models[0].state + w[1] * tr.models[1].state) / c;
    mixed[j].covariance.setZero();
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector4d d = tr.models[i].state - mixed[j].state;
      mixed[j].covariance += w[i] / c * (tr.models[i].covariance + d * d.transpose());
    }
  }
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F(0, 2) = F(1, 3) = dt;
  for (int j = 0; j < 2; ++j) {
    mixed[j].state = F * mixed[j].state;
    mixed[j].covariance = F * mixed[j].covariance * F.transpose() + white_acceleration(noise[j], dt);
  }
  tr.models = mixed;
  combine(tr);
}

// The IMM's update with a centroid `z` of variance `r` per axis: each model's Kalman update,
// and the models' chances weighed by how well each predicted z.
void imm_update(Track& tr, const Eigen::Vector2d& z, double r) {
  Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
  H(0, 0) = H(1, 1) = 1.0;
  double log_likelihood[2];
  for (int j = 0; j < 2; ++j) {
    Track::Model& m = tr.models[j];
    const Eigen::Matrix2d S = H * m.covariance * H.transpose() + r * Eigen::Matrix2d::Identity();
    const Eigen::Matrix2d S_inv = S.inverse();
    const Eigen::Vector2d nu = z - H * m.state;
    const Eigen::Matrix<double, 4, 2> K = m.covariance * H.transpose() * S_inv;
    m.state += K * nu;
    m.covariance = (Eigen::Matrix4d::Identity() - K * H) * m.covariance;
    log_likelihood[j] = -0.5 * nu.dot(S_inv * nu) - 0.5 * std::log(S.determinant());
  }
  if (tr.models[1].probability > 0.0) {
    const double top = std::max(log_likelihood[0], log_likelihood[1]);
    double total = 0.0;
    for (int j = 0; j < 2; ++j) {
      tr.models[j].probability *= std::exp(log_likelihood[j] - top);
      total += tr.models[j].probability;
    }
    for (Track::Model& m : tr.models) m.probability /= total;
  }
  combine(tr);
}

}  // namespace

void TrackerConfig::validate() const {
  require(positive(cluster_gap), "cluster_gap", "must be positive");
  require(min_cluster_points >= 1, "min_cluster_points", "must be at least 1");
  require(positive(max_cluster_radius), "max_cluster_radius", "must be positive");
  require(positive(gate), "gate", "must be positive");
  require(positive(process_noise), "process_noise", "must be positive");
  require(std::isfinite(maneuver_noise) && maneuver_noise >= 0.0, "maneuver_noise",
          "must not be negative");
  require(std::isfinite(maneuver_rate) && maneuver_rate >= 0.0, "maneuver_rate", "must not be negative");
  require(positive(measurement_noise), "measurement_noise", "must be positive");
  require(positive(lifetime), "lifetime", "must be positive");
  require(std::isfinite(blind_lifetime) && blind_lifetime >= lifetime, "blind_lifetime",
          "must be finite and at least lifetime");
  require(std::isfinite(min_radius) && min_radius >= 0.0, "min_radius", "must not be negative");
  require(confirm_hits >= 1, "confirm_hits", "must be at least 1");
  require(std::isfinite(moving_speed) && moving_speed >= 0.0, "moving_speed", "must not be negative");
}

std::vector<Cluster> cluster_points(const std::vector<Eigen::Vector2d>& points, double gap,
                                    int min_points, double max_radius) {
  std::vector<Cluster> out;
  size_t begin = 0;
  auto close = [&](size_t end) {  // points [begin, end)
    if (static_cast<int>(end - begin) < min_points) return;
    const Cluster c = cluster_of(points, begin, end);
    if (c.radius <= max_radius) out.push_back(c);
  };
  for (size_t i = 1; i <= points.size(); ++i) {
    if (i == points.size() || (points[i] - points[i - 1]).norm() > gap) {
      close(i);
      begin = i;
    }
  }
  return out;
}

Cluster behind_the_visible_side(const Cluster& cluster, const std::vector<Eigen::Vector2d>& points,
                                const Eigen::Vector2d& sensor) {
  const Eigen::Vector2d ray = cluster.centroid - sensor;
  const double range = ray.norm();
  if (!(range > 1e-6) || cluster.points < 2) return cluster;
  const Eigen::Vector2d along = ray / range, across(-along.y(), along.x());
  const size_t end = std::min(points.size(), cluster.first + static_cast<size_t>(cluster.points));
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (size_t i = cluster.first; i < end; ++i) {
    const double s = (points[i] - cluster.centroid).dot(across);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  const double half_width = 0.5 * (hi - lo);
  Cluster out = cluster;
  out.centroid = cluster.centroid + along * (2.0 / M_PI) * half_width;
  out.radius = half_width;
  for (size_t i = cluster.first; i < end; ++i) {
    out.radius = std::max(out.radius, (points[i] - out.centroid).norm());
  }
  return out;
}

Tracker::Tracker(TrackerConfig config) : config_((config.validate(), config)) {}

void Tracker::update(double t, const std::vector<Eigen::Vector2d>& points,
                     const std::function<bool(const Eigen::Vector2d&)>& is_static,
                     const std::optional<Eigen::Vector2d>& sensor, double blind_range) {
  const double dt = started_ ? std::max(0.0, t - last_t_) : 0.0;
  started_ = true;
  last_t_ = t;
  // Predict every track to t.
  for (Track& tr : tracks_) imm_predict(tr, config_, dt);

  // The clusters the static map does not explain.
  std::vector<Cluster> clusters =
      cluster_points(points, config_.cluster_gap, config_.min_cluster_points,
                     config_.max_cluster_radius);
  if (is_static) {
    // A cluster is static when most of its points' neighbourhood is on the map; checking the
    // centroid and its radius' worth of ring is enough for the compact clusters kept here.
    clusters.erase(std::remove_if(clusters.begin(), clusters.end(),
                                  [&](const Cluster& c) {
                                    int on_map = 0;
                                    const int samples = 8;
                                    for (int k = 0; k < samples; ++k) {
                                      const double a = 2.0 * M_PI * k / samples;
                                      const Eigen::Vector2d p =
                                          c.centroid + c.radius * Eigen::Vector2d(std::cos(a), std::sin(a));
                                      on_map += is_static(p);
                                    }
                                    return on_map * 2 > samples || is_static(c.centroid);
                                  }),
                   clusters.end());
  }

  if (config_.split_merged) clusters = split_merged(clusters, points);

  if (sensor) {
    for (Cluster& c : clusters) c = behind_the_visible_side(c, points, *sensor);
  }

  // Greedy nearest-neighbour association within the gate, closest pairs first.
  struct Pair {
    double d;
    size_t track, cluster;
  };
  std::vector<Pair> pairs;
  for (size_t i = 0; i < tracks_.size(); ++i) {
    for (size_t j = 0; j < clusters.size(); ++j) {
      const double d = (tracks_[i].position - clusters[j].centroid).norm();
      if (d <= config_.gate) pairs.push_back({d, i, j});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.d < b.d || (a.d == b.d && (a.track < b.track || (a.track == b.track && a.cluster < b.cluster)));
  });
  std::vector<bool> track_used(tracks_.size(), false), cluster_used(clusters.size(), false);
  const double r = config_.measurement_noise * config_.measurement_noise;
  for (const Pair& p : pairs) {
    if (track_used[p.track] || cluster_used[p.cluster]) continue;
    track_used[p.track] = cluster_used[p.cluster] = true;
    Track& tr = tracks_[p.track];
    const Cluster& c = clusters[p.cluster];
    imm_update(tr, c.centroid, r);
    // A mover seen whole shows its size; seen edge on or half hidden it looks smaller: the
    // radius grows at once and shrinks slowly.
    tr.radius = std::max({c.radius, 0.95 * tr.radius + 0.05 * c.radius, config_.min_radius});
    ++tr.hits;
    tr.last_seen = t;
    tr.confirmed = tr.confirmed || tr.hits >= config_.confirm_hits;
  }
  // New tracks for the clusters nobody claimed, at rest with a wide velocity prior.
  for (size_t j = 0; j < clusters.size(); ++j) {
    if (cluster_used[j]) continue;
    Track tr;
    tr.id = next_id_++;
    tr.position = clusters[j].centroid;
    tr.radius = std::max(clusters[j].radius, config_.min_radius);
    tr.hits = 1;
    tr.last_seen = t;
    tr.confirmed = config_.confirm_hits <= 1;
    Track::Model m;
    m.state << tr.position, 0.0, 0.0;
    m.covariance = Eigen::Matrix4d::Identity();
    m.covariance(0, 0) = m.covariance(1, 1) = r;
    m.covariance(2, 2) = m.covariance(3, 3) = 1.0;
    const bool two = config_.maneuver_noise > 0.0;
    m.probability = two ? 0.5 : 1.0;
    tr.models[0] = m;
    m.probability = two ? 0.5 : 0.0;
    tr.models[1] = m;
    combine(tr);
    tracks_.push_back(tr);
  }
  // Forget tracks unseen for too long; longer when the track is where the laser cannot see.
  const auto blind = [&](const Track& tr) {
    return sensor && blind_range > 0.0 && (tr.position - *sensor).norm() <= blind_range + tr.radius;
  };
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const Track& tr) {
                                 const double unseen = t - tr.last_seen;
                                 return unseen > (blind(tr) ? config_.blind_lifetime : config_.lifetime);
                               }),
                tracks_.end());
}

std::vector<Cluster> Tracker::split_merged(const std::vector<Cluster>& clusters,
                                           const std::vector<Eigen::Vector2d>& points) const {
  std::vector<Cluster> out;
  out.reserve(clusters.size());
  for (const Cluster& c : clusters) {
    // The two confirmed tracks nearest the cluster whose predicted discs it touches.
    int a = -1, b = -1;
    double da = std::numeric_limits<double>::infinity(), db = da;
    for (size_t i = 0; i < tracks_.size(); ++i) {
      const Track& tr = tracks_[i];
      if (!tr.confirmed) continue;
      const double d = (tr.position - c.centroid).norm();
      if (d > config_.gate || d > c.radius + tr.radius) continue;
      if (d < da) {
        b = a;
        db = da;
        a = static_cast<int>(i);
        da = d;
      } else if (d < db) {
        b = static_cast<int>(i);
        db = d;
      }
    }
    const size_t end = std::min(points.size(), c.first + static_cast<size_t>(c.points));
    const Eigen::Vector2d pa = a >= 0 ? tracks_[a].position : Eigen::Vector2d::Zero();
    const Eigen::Vector2d pb = b >= 0 ? tracks_[b].position : Eigen::Vector2d::Zero();
    // Two tracks, apart by more than either's radius, and a cluster wider than either: two
    // movers the clustering has run together.
    const bool merged = b >= 0 && (pa - pb).norm() > std::max(tracks_[a].radius, tracks_[b].radius) &&
                        c.radius > 1.2 * std::max(tracks_[a].radius, tracks_[b].radius);
    if (!merged) {
      out.push_back(c);
      continue;
    }
    // Cut the run of points (in scan order) where it best parts into the points nearer the
    // one track and those nearer the other: the cut with the fewest points on the wrong side,
    // the one track's side first or the other's.
    std::vector<bool> nearer_a(end - c.first);
    for (size_t i = c.first; i < end; ++i) {
      nearer_a[i - c.first] = (points[i] - pa).norm() <= (points[i] - pb).norm();
    }
    int best_wrong = std::numeric_limits<int>::max();
    size_t cut = c.first;
    for (const bool a_first : {true, false}) {
      // wrong(k) = points before k nearer the second track + points from k nearer the first.
      int wrong = static_cast<int>(std::count(nearer_a.begin(), nearer_a.end(), a_first));
      for (size_t k = c.first; k <= end; ++k) {
        if (k > c.first) wrong += nearer_a[k - 1 - c.first] == a_first ? -1 : 1;
        if (wrong < best_wrong) {
          best_wrong = wrong;
          cut = k;
        }
      }
    }
    const int min_points = config_.min_cluster_points;
    if (static_cast<int>(cut - c.first) < min_points || static_cast<int>(end - cut) < min_points) {
      out.push_back(c);
      continue;
    }
    out.push_back(cluster_of(points, c.first, cut));
    out.push_back(cluster_of(points, cut, end));
  }
  return out;
}

std::vector<Track> Tracker::moving(double t) const {
  std::vector<Track> out;
  for (const Track& tr : tracks_) {
    if (!tr.confirmed || tr.velocity.norm() < config_.moving_speed) continue;
    Track p = tr;
    p.position += tr.velocity * std::max(0.0, t - last_t_);
    out.push_back(p);
  }
  return out;
}

}  // namespace veer::dwa
