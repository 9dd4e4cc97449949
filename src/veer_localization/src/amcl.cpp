#include "veer_localization/amcl.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace veer::localization {

namespace {

using BinKey = std::tuple<int, int, int>;

// The KLD histogram bin of a pose: 0.5 m x 0.5 m x 10 degrees, as AMCL's kd-tree.
BinKey bin_of(const Pose2D& p) {
  return {static_cast<int>(std::floor(p.x / 0.5)), static_cast<int>(std::floor(p.y / 0.5)),
          static_cast<int>(std::floor(normalize_angle(p.theta) / (10.0 * M_PI / 180.0)))};
}

// The usable range of the beams: the configured limits within the scan's own.
double min_range_of(const AmclConfig& c, const RangeScan& scan) {
  return c.laser_min_range >= 0.0 ? c.laser_min_range : scan.range_min;
}
double max_range_of(const AmclConfig& c, const RangeScan& scan) {
  return c.laser_max_range >= 0.0 ? std::min(c.laser_max_range, scan.range_max) : scan.range_max;
}

// Calls f(d) for max_beams evenly spaced usable beams of `scan` from base pose `pose`, with d
// the distance of the beam's end point to the nearest obstacle.
template <class F>
void for_each_end_point(const AmclConfig& c, const LikelihoodField& field, const Pose2D& pose,
                        const RangeScan& scan, F&& f) {
  const double lo = min_range_of(c, scan), hi = max_range_of(c, scan);
  const Pose2D laser = pose * scan.base_from_laser;
  const std::size_t n = scan.ranges.size();
  const std::size_t step = std::max<std::size_t>(1, n / static_cast<std::size_t>(c.max_beams));
  for (std::size_t i = 0; i < n; i += step) {
    const double r = scan.ranges[i];
    if (!std::isfinite(r) || r >= hi || r < lo) continue;
    const double a = laser.theta + scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    f(field.distance(laser.x + r * std::cos(a), laser.y + r * std::sin(a)));
  }
}

}  // namespace

std::string AmclConfig::validate() const {
  if (min_particles < 1 || max_particles < min_particles) {
    return "need 1 <= min_particles <= max_particles";
  }
  if (!(pf_err > 0.0 && pf_err < 1.0)) return "pf_err must be in (0, 1)";
  if (!(update_min_d >= 0.0 && update_min_a >= 0.0)) return "update thresholds must be >= 0";
  if (resample_interval < 1) return "resample_interval must be >= 1";
  if (!(recovery_alpha_slow >= 0.0 && recovery_alpha_fast >= 0.0 && recovery_alpha_slow <= 1.0 &&
        recovery_alpha_fast <= 1.0)) {
    return "recovery alphas must be in [0, 1]";
  }
  if (!(lost_fit >= 0.0 && lost_fit <= 1.0)) return "lost_fit must be in [0, 1]";
  if (!(found_fit >= lost_fit && found_fit <= 1.0)) return "need lost_fit <= found_fit <= 1";
  if (!(lost_jitter_xy >= 0.0 && lost_jitter_yaw >= 0.0)) return "lost jitter must be >= 0";
  if (lost_candidates < 0) return "lost_candidates must be >= 0";
  if (max_beams < 2) return "max_beams must be >= 2";
  if (!(sigma_hit > 0.0)) return "sigma_hit must be positive";
  if (!(z_hit >= 0.0 && z_rand >= 0.0 && z_hit + z_rand > 0.0)) {
    return "z_hit and z_rand must be >= 0, not both 0";
  }
  if (!(laser_likelihood_max_dist > 0.0)) return "laser_likelihood_max_dist must be positive";
  if (laser_model != "likelihood_field" && laser_model != "likelihood_field_product") {
    return "laser_model must be likelihood_field or likelihood_field_product, not '" +
           laser_model + "'";
  }
  return "";
}

Amcl::Amcl(const AmclConfig& config, const OccupancyMap& map) : config_(config), rng_(config.seed) {
  if (const std::string bad = config_.validate(); !bad.empty()) {
    throw std::invalid_argument("AmclConfig: " + bad);
  }
  set_map(map);
}

void Amcl::set_map(const OccupancyMap& map) {
  if (map.empty() || map.data.size() != static_cast<std::size_t>(map.width) * map.height) {
    throw std::invalid_argument("Amcl: the map is empty or its data does not match its size");
  }
  // Everything is checked before anything changes: a rejected map leaves the filter on the
  // last good one (random_free_pose needs a free cell).
  std::vector<std::pair<int, int>> free;
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      const int v = map.at(x, y);
      if (v >= 0 && v <= 25) free.emplace_back(x, y);
    }
  }
  if (free.empty()) throw std::invalid_argument("Amcl: the map has no free cell");
  field_ = std::make_unique<LikelihoodField>(map, config_.laser_likelihood_max_dist);
  free_cells_ = std::move(free);
}

void Amcl::initialize(const Pose2D& mean, const Eigen::Matrix3d& covariance) {
  Eigen::LLT<Eigen::Matrix3d> llt(covariance);
  const Eigen::Matrix3d l = llt.info() == Eigen::Success
                                ? Eigen::Matrix3d(llt.matrixL())
                                : Eigen::Matrix3d(covariance.diagonal().cwiseMax(0.0).cwiseSqrt().asDiagonal());
  std::normal_distribution<double> n01(0.0, 1.0);
  particles_.assign(static_cast<std::size_t>(config_.max_particles), {});
  for (auto& p : particles_) {
    const Eigen::Vector3d d = l * Eigen::Vector3d(n01(rng_), n01(rng_), n01(rng_));
    p.pose = {mean.x + d.x(), mean.y + d.y(), normalize_angle(mean.theta + d.z())};
    p.weight = 1.0 / config_.max_particles;
  }
  force_next_ = true;
  lost_ = false;
  w_slow_ = w_fast_ = 0.0;
}

Pose2D Amcl::random_free_pose() {
  std::uniform_int_distribution<std::size_t> cell(0, free_cells_.size() - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto [mx, my] = free_cells_[cell(rng_)];
  double x, y;
  field_->map().cell_to_world(mx, my, x, y);
  const double r = field_->map().resolution;
  return {x + (unit(rng_) - 0.5) * r, y + (unit(rng_) - 0.5) * r,
          normalize_angle((unit(rng_) * 2.0 - 1.0) * M_PI)};
}

void Amcl::global_localization() {
  particles_.assign(static_cast<std::size_t>(config_.max_particles), {});
  for (auto& p : particles_) {
    p.pose = random_free_pose();
    p.weight = 1.0 / config_.max_particles;
  }
  force_next_ = true;
  lost_ = config_.lost_fit > 0.0;  // nothing known: update on every scan until found
  w_slow_ = w_fast_ = 0.0;
}

double Amcl::measurement_likelihood(const Pose2D& pose, const RangeScan& scan) const {
  const double hi = max_range_of(config_, scan);
  double p = 1.0;
  for_each_end_point(config_, *field_, pose, scan, [&](double d) {
    const double pz = LikelihoodField::beam_likelihood(d, config_.z_hit, config_.z_rand,
                                                       config_.sigma_hit, hi);
    p += pz * pz * pz;
  });
  return p;
}

double Amcl::measurement_log_likelihood(const Pose2D& pose, const RangeScan& scan,
                                        int& beams) const {
  const double hi = max_range_of(config_, scan);
  double sum = 0.0;
  beams = 0;
  for_each_end_point(config_, *field_, pose, scan, [&](double d) {
    sum += std::log(LikelihoodField::beam_likelihood(d, config_.z_hit, config_.z_rand,
                                                     config_.sigma_hit, hi));
    ++beams;
  });
  return sum;
}

double Amcl::fit(const Pose2D& pose, const RangeScan& scan) const {
  // The hit part z_hit exp(-d^2 / 2 sigma^2) outweighs the random part z_rand / range_max.
  const double hi = max_range_of(config_, scan);
  double limit = field_->max_distance();
  if (config_.z_hit <= 0.0) {
    limit = 0.0;
  } else if (config_.z_rand > 0.0) {
    const double ratio = config_.z_hit * hi / config_.z_rand;
    limit = ratio > 1.0 ? std::min(limit, config_.sigma_hit * std::sqrt(2.0 * std::log(ratio)))
                        : 0.0;
  }
  int used = 0, fitting = 0;
  for_each_end_point(config_, *field_, pose, scan, [&](double d) {
    ++used;
    if (d < limit) ++fitting;
  });
  return used > 0 ? static_cast<double>(fitting) / used : 0.0;
}

int Amcl::kld_limit(int k) const {
  if (k <= 1) return config_.min_particles;
  const double a = 2.0 / (9.0 * (k - 1));
  const double b = 1.0 - a + std::sqrt(a) * config_.pf_z;
  const double n = std::ceil((k - 1) / (2.0 * config_.pf_err) * b * b * b);
  return static_cast<int>(std::clamp(n, static_cast<double>(config_.min_particles),
                                     static_cast<double>(config_.max_particles)));
}

AmclStep Amcl::update(const Pose2D& odom, const RangeScan& scan, bool force) {
  AmclStep step;
  if (particles_.empty()) {
    step.warning = "no initial pose yet: set one or ask for global localization";
    return step;
  }
  std::size_t usable = 0;
  for (float r : scan.ranges) {
    if (std::isfinite(r) && r >= scan.range_min && r < scan.range_max) ++usable;
  }
  if (static_cast<int>(usable) < config_.min_valid_beams) {
    std::ostringstream m;
    m << "scan has " << usable << " usable beams, fewer than min_valid_beams "
      << config_.min_valid_beams << ": filter not updated";
    step.warning = m.str();
    return step;
  }
  if (!last_update_odom_) last_update_odom_ = odom;
  const Pose2D delta = last_update_odom_->between(odom);
  if (!std::isfinite(delta.x) || !std::isfinite(delta.y) || !std::isfinite(delta.theta) ||
      delta.norm() > config_.max_odom_jump_m || std::abs(delta.theta) > config_.max_odom_jump_rad) {
    std::ostringstream m;
    m << "odometry jump of " << delta.norm() << " m, " << delta.theta
      << " rad since the last update (limits " << config_.max_odom_jump_m << " m, "
      << config_.max_odom_jump_rad << " rad): motion not applied";
    step.warning = m.str();
    last_update_odom_ = odom;  // start again from here; the particles stay put
    return step;
  }
  const bool moved = delta.norm() >= config_.update_min_d ||
                     std::abs(delta.theta) >= config_.update_min_a;
  if (!moved && !force && !force_next_ && !lost_) return step;
  force_next_ = false;

  // Motion; while lost, roughening as well.
  if (delta.norm() > 0.0 || delta.theta != 0.0) {
    for (auto& p : particles_) {
      p.pose = sample_motion(p.pose, *last_update_odom_, odom, config_.noise, rng_);
    }
  }
  last_update_odom_ = odom;
  if (lost_ && (config_.lost_jitter_xy > 0.0 || config_.lost_jitter_yaw > 0.0)) {
    std::normal_distribution<double> n01(0.0, 1.0);
    for (auto& p : particles_) {
      p.pose.x += config_.lost_jitter_xy * n01(rng_);
      p.pose.y += config_.lost_jitter_xy * n01(rng_);
      p.pose.theta = normalize_angle(p.pose.theta + config_.lost_jitter_yaw * n01(rng_));
    }
  }

  // Measurement. The product model works in logs (its likelihoods underflow); its average
  // for augmented MCL is the per-beam geometric mean, so that the rates see one scale.
  double total = 0.0;
  double w_avg_product = -1.0;
  if (config_.laser_model == "likelihood_field_product") {
    std::vector<double> log_l(particles_.size());
    int beams = 0;
    double best = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      log_l[i] = measurement_log_likelihood(particles_[i].pose, scan, beams);
      best = std::max(best, log_l[i]);
    }
    double geometric = 0.0;
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      particles_[i].weight *= std::exp(log_l[i] - best);
      total += particles_[i].weight;
      geometric += beams > 0 ? std::exp(log_l[i] / beams) : 0.0;
    }
    w_avg_product = geometric / static_cast<double>(particles_.size());
  } else {
    for (auto& p : particles_) {
      p.weight *= measurement_likelihood(p.pose, scan);
      total += p.weight;
    }
  }
  if (!(total > 0.0) || !std::isfinite(total)) {
    for (auto& p : particles_) p.weight = 1.0 / static_cast<double>(particles_.size());
    step.warning = "the measurement gave every particle zero weight: weights reset";
  } else {
    const double w_avg =
        w_avg_product >= 0.0 ? w_avg_product : total / static_cast<double>(particles_.size());
    if (w_slow_ == 0.0) w_slow_ = w_avg;
    else w_slow_ += config_.recovery_alpha_slow * (w_avg - w_slow_);
    if (w_fast_ == 0.0) w_fast_ = w_avg;
    else w_fast_ += config_.recovery_alpha_fast * (w_avg - w_fast_);
    for (auto& p : particles_) p.weight /= total;
  }
  step.updated = true;
  // Lost? The estimate's fit of the scan; the best particle's sets how many random particles.
  double reset_share = 0.0;
  if (config_.lost_fit > 0.0) {
    const auto best = std::max_element(
        particles_.begin(), particles_.end(),
        [](const Particle& a, const Particle& b) { return a.weight < b.weight; });
    step.best_fit = fit(best->pose, scan);
    step.fit = fit(estimate().pose, scan);
    lost_ = step.fit < (lost_ ? config_.found_fit : config_.lost_fit);
    if (lost_) reset_share = std::max(0.0, 1.0 - step.best_fit / config_.found_fit);
  }
  step.lost = lost_;
  if (lost_ || ++updates_since_resample_ >= config_.resample_interval) {
    updates_since_resample_ = 0;
    resample(step, reset_share, scan);
  }
  return step;
}

std::vector<Pose2D> Amcl::reset_poses(std::size_t count, const RangeScan& scan) {
  std::vector<Pose2D> poses;
  if (count == 0) return poses;
  const std::size_t pool = static_cast<std::size_t>(std::max(config_.lost_candidates, 0));
  if (pool <= count) {
    for (std::size_t i = 0; i < count; ++i) poses.push_back(random_free_pose());
    return poses;
  }
  // The scan's end points in the base frame, a quarter of max_beams of them.
  const double lo = min_range_of(config_, scan), hi = max_range_of(config_, scan);
  const std::size_t n = scan.ranges.size();
  const std::size_t beams = static_cast<std::size_t>(std::max(config_.max_beams / 4, 8));
  const std::size_t stride = std::max<std::size_t>(1, n / beams);
  std::vector<std::pair<double, double>> ends;
  for (std::size_t i = 0; i < n; i += stride) {
    const double r = scan.ranges[i];
    if (!std::isfinite(r) || r >= hi || r < lo) continue;
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const Pose2D end = scan.base_from_laser * Pose2D{r * std::cos(a), r * std::sin(a), 0.0};
    ends.emplace_back(end.x, end.y);
  }
  // Score each candidate by the product model's log-likelihood on those beams.
  std::vector<std::pair<double, Pose2D>> scored(pool);
  for (auto& [score, pose] : scored) {
    pose = random_free_pose();
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    score = 0.0;
    for (const auto& [ex, ey] : ends) {
      const double d = field_->distance(pose.x + c * ex - s * ey, pose.y + s * ex + c * ey);
      score += std::log(LikelihoodField::beam_likelihood(d, config_.z_hit, config_.z_rand,
                                                         config_.sigma_hit, hi));
    }
  }
  std::nth_element(scored.begin(), scored.begin() + static_cast<std::ptrdiff_t>(count),
                   scored.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t i = 0; i < count; ++i) poses.push_back(scored[i].second);
  return poses;
}

void Amcl::resample(AmclStep& step, double reset_share, const RangeScan& scan) {
  const std::size_t n = particles_.size();
  // Augmented MCL: the share of random particles.
  double w_diff = 0.0;
  if (w_slow_ > 0.0 && config_.recovery_alpha_slow > 0.0 && config_.recovery_alpha_fast > 0.0) {
    w_diff = std::max(0.0, 1.0 - w_fast_ / w_slow_);
  }
  const bool averages_injected = w_diff > 0.0;
  w_diff = std::max(w_diff, reset_share);
  // Low-variance (systematic) resampling of max_particles, shuffled so that every prefix is
  // itself a fair sample; KLD-sampling then keeps the shortest prefix whose size reaches the
  // bound for the bins it occupies.
  const int m = config_.max_particles;
  std::vector<Pose2D> drawn;
  drawn.reserve(static_cast<std::size_t>(m));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double r = unit(rng_) / m;
  double c = particles_[0].weight;
  std::size_t i = 0;
  for (int k = 0; k < m; ++k) {
    const double u = r + static_cast<double>(k) / m;
    while (u > c && i + 1 < n) c += particles_[++i].weight;
    drawn.push_back(particles_[i].pose);
  }
  std::shuffle(drawn.begin(), drawn.end(), rng_);
  // Random particles, each with probability w_diff: while lost they come from the
  // measurement (reset_poses, as many as expected), else uniformly from free space.
  std::vector<Pose2D> fresh;
  std::size_t used_fresh = 0;
  if (lost_ && w_diff > 0.0) {
    fresh = reset_poses(static_cast<std::size_t>(std::ceil(w_diff * m)), scan);
  }
  std::vector<Particle> next;
  next.reserve(static_cast<std::size_t>(m));
  std::map<BinKey, int> bins;
  for (int k = 0; k < m; ++k) {
    Pose2D p = drawn[static_cast<std::size_t>(k)];
    if (w_diff > 0.0 && unit(rng_) < w_diff) {
      p = used_fresh < fresh.size() ? fresh[used_fresh++] : random_free_pose();
      ++step.random_particles;
    }
    next.push_back({p, 0.0});
    bins[bin_of(p)] += 1;
    if (static_cast<int>(next.size()) >= kld_limit(static_cast<int>(bins.size()))) break;
  }
  for (auto& p : next) p.weight = 1.0 / static_cast<double>(next.size());
  particles_ = std::move(next);
  // As AMCL: restart the averages after injecting (unless told to keep them going).
  if (averages_injected && config_.recovery_reset_averages) w_slow_ = w_fast_ = 0.0;
  step.resampled = true;
}

Pose2D Amcl::map_from_odom() const {
  const Pose2D odom = last_update_odom_ ? *last_update_odom_ : Pose2D{};
  return estimate().pose * odom.inverse();
}

PoseEstimate Amcl::estimate() const {
  PoseEstimate e;
  if (particles_.empty()) return e;
  // Clusters: connected occupied bins (8-neighbours in x, y; neighbours in theta, wrapping).
  std::map<BinKey, std::vector<std::size_t>> bins;
  for (std::size_t i = 0; i < particles_.size(); ++i) bins[bin_of(particles_[i].pose)].push_back(i);
  std::map<BinKey, int> label;
  const int theta_bins = 36;
  int clusters = 0;
  std::vector<double> cluster_weight;
  for (const auto& [key, members] : bins) {
    if (label.count(key)) continue;
    std::vector<BinKey> stack{key};
    label[key] = clusters;
    double w = 0.0;
    while (!stack.empty()) {
      const BinKey b = stack.back();
      stack.pop_back();
      for (std::size_t idx : bins[b]) w += particles_[idx].weight;
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dt = -1; dt <= 1; ++dt) {
            int t = std::get<2>(b) + dt;
            if (t < -theta_bins / 2) t += theta_bins;
            if (t >= theta_bins / 2) t -= theta_bins;
            const BinKey nb{std::get<0>(b) + dx, std::get<1>(b) + dy, t};
            if (bins.count(nb) && !label.count(nb)) {
              label[nb] = clusters;
              stack.push_back(nb);
            }
          }
        }
      }
    }
    cluster_weight.push_back(w);
    ++clusters;
  }
  const int best = static_cast<int>(std::max_element(cluster_weight.begin(), cluster_weight.end()) -
                                    cluster_weight.begin());
  double w = 0.0, sx = 0.0, sy = 0.0, sc = 0.0, ss = 0.0;
  for (const auto& [key, members] : bins) {
    if (label[key] != best) continue;
    for (std::size_t idx : members) {
      const Particle& p = particles_[idx];
      w += p.weight;
      sx += p.weight * p.pose.x;
      sy += p.weight * p.pose.y;
      sc += p.weight * std::cos(p.pose.theta);
      ss += p.weight * std::sin(p.pose.theta);
    }
  }
  double total = 0.0;
  for (const auto& p : particles_) total += p.weight;
  e.pose = {sx / w, sy / w, std::atan2(ss, sc)};
  e.cluster_weight = total > 0.0 ? w / total : 0.0;
  for (const auto& [key, members] : bins) {
    if (label[key] != best) continue;
    for (std::size_t idx : members) {
      const Particle& p = particles_[idx];
      const Eigen::Vector3d d(p.pose.x - e.pose.x, p.pose.y - e.pose.y,
                              normalize_angle(p.pose.theta - e.pose.theta));
      e.covariance += (p.weight / w) * d * d.transpose();
    }
  }
  return e;
}

}  // namespace veer::localization
