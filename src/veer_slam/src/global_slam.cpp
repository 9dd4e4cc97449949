#include "veer_slam/global_slam.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "veer_slam/scan_matcher.hpp"

namespace veer::slam {

namespace {

// The travel put between two sessions' nodes: more than any window grows over.
constexpr double kUntiedTravel = 1e6;  // m

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::string GlobalSlamConfig::validate() const {
  if (optimize_every_n_nodes < 0) return "optimize_every_n_nodes must be >= 0";
  if (branch_and_bound_depth < 1 || branch_and_bound_depth > 12) return "branch_and_bound_depth must be 1..12";
  if (max_cached_matchers < 1) return "max_cached_matchers must be positive";
  if (!(max_cached_matcher_mb >= 0.0)) return "max_cached_matcher_mb must be >= 0";
  if (!(min_score > 0.0 && min_score <= 1.0)) return "min_score must be in (0, 1]";
  if (!(blur_sigma >= 0.0)) return "blur_sigma must be >= 0";
  if (!(window_linear_min >= 0.0 && window_linear_max >= window_linear_min && window_linear_per_metre >= 0.0)) {
    return "need 0 <= window_linear_min <= window_linear_max and window_linear_per_metre >= 0";
  }
  if (!(window_angular_min >= 0.0 && window_angular_max >= window_angular_min && window_angular_per_metre >= 0.0)) {
    return "need 0 <= window_angular_min <= window_angular_max and window_angular_per_metre >= 0";
  }
  if (!(max_search_distance > 0.0)) return "max_search_distance must be positive";
  if (!(angular_step_range >= 0.0)) return "angular_step_range must be >= 0";
  if (submap_gap < 0) return "submap_gap must be >= 0";
  if (search_every_n_nodes < 1) return "search_every_n_nodes must be positive";
  if (!(outlier_translation >= 0.0 && outlier_rotation >= 0.0)) return "outlier thresholds must be >= 0";
  if (refine_iterations < 0) return "refine_iterations must be >= 0";
  for (double w : {intra_translation_weight, intra_rotation_weight, odometry_translation_weight,
                   odometry_rotation_weight, loop_translation_weight, loop_rotation_weight}) {
    if (!(w >= 0.0)) return "constraint weights must be >= 0";
  }
  return "";
}

GlobalSlam::GlobalSlam(const GlobalSlamConfig& config) : config_(config), graph_(config.graph) {
  if (const std::string bad = config_.validate(); !bad.empty()) {
    throw std::invalid_argument("GlobalSlamConfig: " + bad);
  }
}

Pose2D GlobalSlam::global_from_local() const {
  if (nodes_.size() <= session_first_node_) return session_global_from_local_;
  const int last = static_cast<int>(nodes_.size()) - 1;
  return graph_.node_pose(last) * nodes_[last].local_pose.inverse();
}

Pose2D GlobalSlam::global_pose(int node, const Pose2D& local) const {
  return graph_.node_pose(node) * nodes_.at(node).local_pose.between(local);
}

void GlobalSlam::add_submap(std::shared_ptr<const Submap> submap) {
  if (submap->id() != static_cast<int>(submaps_.size())) {
    throw std::invalid_argument("GlobalSlam::add_submap: submaps must arrive in id order");
  }
  graph_.add_submap(global_from_local() * submap->local_pose());
  SubmapEntry e;
  e.submap = std::move(submap);
  submaps_.push_back(std::move(e));
}

int GlobalSlam::add_node(const Pose2D& local_pose, std::vector<Eigen::Vector2d> points,
                         const std::vector<int>& submaps) {
  const Pose2D global = global_from_local() * local_pose;
  Node n;
  n.local_pose = local_pose;
  n.points = std::move(points);
  n.submaps = submaps;
  const bool session_start = nodes_.size() == session_first_node_;
  if (!nodes_.empty()) {
    // Travel is along one session's local trajectory; a new session starts far from every
    // old node, so that its windows against the old submaps are the largest.
    n.travel = nodes_.back().travel +
               (session_start ? kUntiedTravel : nodes_.back().local_pose.between(local_pose).norm());
  }
  const int id = graph_.add_node(global);
  if (id > 0 && !session_start) {
    PoseConstraint c;
    c.kind = PoseConstraint::Kind::kOdometry;
    c.from = id - 1;
    c.to = id;
    c.relative = nodes_.back().local_pose.between(local_pose);
    c.translation_weight = config_.odometry_translation_weight;
    c.rotation_weight = config_.odometry_rotation_weight;
    graph_.add_constraint(c);
  }
  for (int s : submaps) {
    if (s < 0 || s >= static_cast<int>(submaps_.size())) {
      throw std::out_of_range("GlobalSlam::add_node: unknown submap " + std::to_string(s));
    }
    PoseConstraint c;
    c.kind = PoseConstraint::Kind::kIntraSubmap;
    c.from = s;
    c.to = id;
    c.relative = submaps_[s].submap->local_pose().between(local_pose);
    c.translation_weight = config_.intra_translation_weight;
    c.rotation_weight = config_.intra_rotation_weight;
    graph_.add_constraint(c);
    SubmapEntry& e = submaps_[s];
    if (e.first_travel < 0.0) e.first_travel = n.travel;
    e.last_travel = n.travel;
  }
  nodes_.push_back(std::move(n));
  for (int s = 0; s < static_cast<int>(submaps_.size()); ++s) {
    if (submaps_[s].searchable) search(id, s);
  }
  ++nodes_since_optimization_;
  if (config_.optimize_every_n_nodes > 0 && nodes_since_optimization_ >= config_.optimize_every_n_nodes) {
    optimize();
  }
  return id;
}

void GlobalSlam::resume(const Pose2D& global_from_local) {
  graph_.freeze(submaps_.size(), nodes_.size());
  session_first_node_ = nodes_.size();
  session_global_from_local_ = global_from_local;
}

void GlobalSlam::finish_submap(int id) {
  SubmapEntry& e = submaps_.at(id);
  if (e.searchable || !config_.loop_closure) return;
  e.searchable = true;
  for (int n = 0; n < static_cast<int>(nodes_.size()); ++n) search(n, id);
}

const CorrelativeMatcher& GlobalSlam::matcher(int submap) {
  SubmapEntry& e = submaps_[submap];
  const auto it = std::find(matcher_cache_.begin(), matcher_cache_.end(), submap);
  if (it != matcher_cache_.end()) {
    matcher_cache_.erase(it);
  } else {
    e.matcher = std::make_shared<const CorrelativeMatcher>(e.submap->finest(), config_.branch_and_bound_depth,
                                                           config_.blur_sigma);
    ++stats_.matcher_builds;
    const std::size_t bytes = e.matcher->grids().memory_bytes();
    const double limit = config_.max_cached_matcher_mb * 1024.0 * 1024.0;
    // Drop the least recently used until the new one fits under both bounds.
    while (!matcher_cache_.empty() &&
           (static_cast<int>(matcher_cache_.size()) >= config_.max_cached_matchers ||
            (limit > 0.0 && static_cast<double>(matcher_bytes_ + bytes) > limit))) {
      SubmapEntry& old = submaps_[matcher_cache_.front()];
      matcher_bytes_ -= old.matcher->grids().memory_bytes();
      old.matcher.reset();
      matcher_cache_.erase(matcher_cache_.begin());
    }
    matcher_bytes_ += bytes;
    stats_.peak_matcher_bytes = std::max(stats_.peak_matcher_bytes, matcher_bytes_);
  }
  matcher_cache_.push_back(submap);
  return *e.matcher;
}

double GlobalSlam::travel_since_tie(const Node& node, const SubmapEntry& submap) const {
  double d = std::numeric_limits<double>::infinity();
  if (submap.first_travel >= 0.0) {
    if (node.travel >= submap.first_travel && node.travel <= submap.last_travel) return 0.0;
    d = std::min(std::abs(node.travel - submap.first_travel), std::abs(node.travel - submap.last_travel));
  }
  for (double t : submap.tie_travel) d = std::min(d, std::abs(node.travel - t));
  return d;
}

void GlobalSlam::search(int node_id, int submap_id) {
  const Node& node = nodes_[node_id];
  SubmapEntry& entry = submaps_[submap_id];
  if (node.points.empty() || node.submaps.empty()) return;
  if (node_id % config_.search_every_n_nodes != 0) return;
  const int lo = *std::min_element(node.submaps.begin(), node.submaps.end());
  const int hi = *std::max_element(node.submaps.begin(), node.submaps.end());
  if (submap_id >= lo - config_.submap_gap && submap_id <= hi + config_.submap_gap) return;
  const Submap& submap = *entry.submap;
  // The node's pose in the submap's grid frame (the local frame the submap was built in).
  const Pose2D initial = submap.local_pose() *
                         graph_.submap_pose(submap_id).between(graph_.node_pose(node_id));
  // The distance from the node to the box of the cells the submap knows.
  const LogOddsGrid& finest = submap.finest();
  const Eigen::Vector2d box_lo = finest.origin() + finest.resolution() * finest.known_min().cast<double>();
  const Eigen::Vector2d box_hi = finest.origin() + finest.resolution() * (finest.known_max().cast<double>() + Eigen::Vector2d::Ones());
  const Eigen::Vector2d at(initial.x, initial.y);
  if ((at - at.cwiseMax(box_lo).cwiseMin(box_hi)).norm() > config_.max_search_distance) return;
  const double d = travel_since_tie(node, entry);
  CorrelativeSearchWindow window;
  window.linear = std::min(config_.window_linear_max,
                           config_.window_linear_min + config_.window_linear_per_metre * d);
  window.angular = std::min(config_.window_angular_max,
                            config_.window_angular_min + config_.window_angular_per_metre * d);
  window.step_range = config_.angular_step_range;
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t evaluations = 0;
  const std::optional<CorrelativeMatch> match =
      matcher(submap_id).match(node.points, initial, window, config_.min_score, &evaluations);
  ++stats_.searches;
  stats_.evaluations += evaluations;
  if (!match) {
    stats_.search_seconds += seconds_since(t0);
    return;
  }
  Pose2D refined = match->pose;
  const int levels = static_cast<int>(submap.levels().size());
  for (int l = std::min(1, levels - 1); l >= 0 && config_.refine_iterations > 0; --l) {
    refined = match_scan(submap.levels()[l], node.points, refined, config_.refine_iterations).pose;
  }
  if (match->pose.between(refined).norm() > config_.max_refine_shift) refined = match->pose;
  stats_.search_seconds += seconds_since(t0);
  PoseConstraint c;
  c.kind = PoseConstraint::Kind::kLoopClosure;
  c.from = submap_id;
  c.to = node_id;
  c.relative = submap.local_pose().between(refined);
  c.translation_weight = config_.loop_translation_weight;
  c.rotation_weight = config_.loop_rotation_weight;
  c.score = match->score;
  graph_.add_constraint(c);
  entry.tie_travel.push_back(node.travel);
  ++stats_.loop_closures;
}

void GlobalSlam::optimize() {
  nodes_since_optimization_ = 0;
  const auto t0 = std::chrono::steady_clock::now();
  graph_.optimize();
  const bool reject = config_.outlier_translation > 0.0 && config_.outlier_rotation > 0.0;
  const std::size_t dropped =
      reject ? graph_.deactivate_loop_closures(config_.outlier_translation, config_.outlier_rotation) : 0;
  if (dropped > 0) {
    stats_.outliers += dropped;
    graph_.optimize();
  }
  stats_.optimize_seconds += seconds_since(t0);
  ++stats_.optimizations;
}

std::vector<std::pair<std::shared_ptr<const Submap>, Pose2D>> GlobalSlam::submaps() const {
  std::vector<std::pair<std::shared_ptr<const Submap>, Pose2D>> out;
  for (std::size_t i = 0; i < submaps_.size(); ++i) {
    out.emplace_back(submaps_[i].submap, graph_.submap_pose(static_cast<int>(i)));
  }
  return out;
}

std::vector<Pose2D> GlobalSlam::submap_poses() const {
  std::vector<Pose2D> out;
  for (std::size_t i = 0; i < submaps_.size(); ++i) out.push_back(graph_.submap_pose(static_cast<int>(i)));
  return out;
}

GlobalSlamMemory GlobalSlam::memory() const {
  GlobalSlamMemory m;
  for (const auto& e : submaps_) {
    if (e.submap->finished()) m.finished_submaps += e.submap->memory_bytes();
  }
  m.matchers = matcher_bytes_;
  m.cached_matchers = matcher_cache_.size();
  for (const auto& n : nodes_) m.node_points += n.points.capacity() * sizeof(Eigen::Vector2d);
  return m;
}

veer::localization::OccupancyMap assemble_map(
    const std::vector<std::pair<std::shared_ptr<const Submap>, Pose2D>>& submaps,
    double resolution, int margin) {
  veer::localization::OccupancyMap map;
  map.resolution = resolution;
  // Each submap's known box, corners in the global frame.
  struct Placed {
    const LogOddsGrid* grid;
    Pose2D global_from_grid;  // grid (local SLAM) frame to global
    Eigen::Vector2i lo, hi;   // known cells
  };
  std::vector<Placed> placed;
  Eigen::Vector2d lo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const auto& [submap, global] : submaps) {
    const LogOddsGrid& g = submap->finest();
    if (g.known_min().x() > g.known_max().x()) continue;
    Placed p{&g, global * submap->local_pose().inverse(), g.known_min(), g.known_max()};
    for (int cx : {p.lo.x(), p.hi.x() + 1}) {
      for (int cy : {p.lo.y(), p.hi.y() + 1}) {
        const Pose2D corner = p.global_from_grid *
                              Pose2D{g.origin().x() + cx * g.resolution(), g.origin().y() + cy * g.resolution(), 0.0};
        lo = lo.cwiseMin(Eigen::Vector2d(corner.x, corner.y));
        hi = hi.cwiseMax(Eigen::Vector2d(corner.x, corner.y));
      }
    }
    placed.push_back(p);
  }
  if (placed.empty()) {
    map.width = map.height = 2 * margin + 1;
    map.origin = {-margin * resolution, -margin * resolution, 0.0};
    map.data.assign(static_cast<std::size_t>(map.width) * map.height, -1);
    return map;
  }
  const Eigen::Vector2d corner = (lo / resolution).array().floor() * resolution - margin * resolution;
  map.width = static_cast<int>(std::ceil((hi.x() - corner.x()) / resolution)) + margin;
  map.height = static_cast<int>(std::ceil((hi.y() - corner.y()) / resolution)) + margin;
  map.origin = {corner.x(), corner.y(), 0.0};
  const std::size_t cells = static_cast<std::size_t>(map.width) * map.height;
  std::vector<float> sum(cells, 0.0f);
  std::vector<uint8_t> known(cells, 0);
  for (const Placed& p : placed) {
    const LogOddsGrid& g = *p.grid;
    // The submap's box in map cells.
    Eigen::Vector2d blo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
    Eigen::Vector2d bhi = -blo;
    for (int cx : {p.lo.x(), p.hi.x() + 1}) {
      for (int cy : {p.lo.y(), p.hi.y() + 1}) {
        const Pose2D c = p.global_from_grid *
                         Pose2D{g.origin().x() + cx * g.resolution(), g.origin().y() + cy * g.resolution(), 0.0};
        blo = blo.cwiseMin(Eigen::Vector2d(c.x, c.y));
        bhi = bhi.cwiseMax(Eigen::Vector2d(c.x, c.y));
      }
    }
    const int x0 = std::max(0, static_cast<int>(std::floor((blo.x() - corner.x()) / resolution)));
    const int y0 = std::max(0, static_cast<int>(std::floor((blo.y() - corner.y()) / resolution)));
    const int x1 = std::min(map.width - 1, static_cast<int>(std::ceil((bhi.x() - corner.x()) / resolution)));
    const int y1 = std::min(map.height - 1, static_cast<int>(std::ceil((bhi.y() - corner.y()) / resolution)));
    const Pose2D grid_from_global = p.global_from_grid.inverse();
    const double c = std::cos(grid_from_global.theta), s = std::sin(grid_from_global.theta);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const double wx = corner.x() + (x + 0.5) * resolution, wy = corner.y() + (y + 0.5) * resolution;
        const Eigen::Vector2d local(grid_from_global.x + c * wx - s * wy, grid_from_global.y + s * wx + c * wy);
        const Eigen::Vector2i cell = g.cell_of(local);
        if (!g.inside(cell.x(), cell.y()) || !g.known(cell.x(), cell.y())) continue;
        const std::size_t i = static_cast<std::size_t>(y) * map.width + x;
        sum[i] += g.log_odds(cell.x(), cell.y());
        known[i] = 1;
      }
    }
  }
  map.data.resize(cells);
  for (std::size_t i = 0; i < cells; ++i) {
    map.data[i] = known[i] ? static_cast<int8_t>(std::lround(100.0 * (1.0 - 1.0 / (1.0 + std::exp(std::clamp(sum[i], -20.0f, 20.0f))))))
                           : int8_t{-1};
  }
  return map;
}

}  // namespace veer::slam
