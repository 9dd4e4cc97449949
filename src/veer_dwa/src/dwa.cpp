#include "veer_dwa/dwa.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "arc_trace.hpp"

namespace veer::dwa {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

void require(bool ok, const char* field, const char* reason) {
  if (!ok) throw std::invalid_argument(std::string("DwaConfig.") + field + ": " + reason);
}

bool finite_positive(double v) { return std::isfinite(v) && v > 0.0; }

// What the search asks of a distance source.
// (on_grid: whether a distance may bound the next ones; off the grid it is max_distance,
// which says nothing of the cells an arc may come back to.)
struct FieldDistance {
  const DistanceField& field;
  double operator()(double x, double y) const { return field.at(x, y); }
  double resolution() const { return field.geometry().resolution; }
  bool on_grid(double x, double y) const {
    int mx, my;
    return field.geometry().world_to_map(x, y, mx, my);
  }
};

struct BruteForceDistance {
  const core::CostmapView& view;
  double max_distance;
  double operator()(double x, double y) const {
    return distance_brute_force(view, x, y, max_distance);
  }
  double resolution() const { return view.resolution(); }
  bool on_grid(double x, double y) const {
    int mx, my;
    return view.world_to_map(x, y, mx, my);
  }
};

// Where base_link is on the arc (v, w) from `pose` when its heading has turned to (ch, sh)
// after t seconds (radius v / w when turning; c0, s0 the heading at the start).
Eigen::Vector2d arc_point(const Pose2& pose, double v, double radius, bool turning, double t,
                          double ch, double sh, double c0, double s0) {
  if (turning) return {pose.x + radius * (sh - s0), pose.y - radius * (ch - c0)};
  return {pose.x + v * t * c0, pose.y + v * t * s0};
}

// Whether a footprint disc of radius `r` at (x, y) meets a mover's predicted disc (grown by
// moving_margin and moving_growth t) at time t ahead.
bool meets_mover(const std::vector<MovingObstacle>& moving, double x, double y, double r,
                 double t, const DwaConfig& c, double growth) {
  for (const MovingObstacle& m : moving) {
    const Eigen::Vector2d p = m.at(t);
    if (std::hypot(x - p.x(), y - p.y()) <= r + m.radius + c.moving_margin + growth * t) {
      return true;
    }
  }
  return false;
}

// Whether the footprint's discs, where the held arc (v, w) from `pose` has them after `tau`
// seconds, meet a mover's predicted disc (grown by `growth` m/s) at time t ahead. c0, s0:
// the heading at the start.
bool held_arc_meets_mover(const FootprintDiscs& discs, const Pose2& pose, double v, double w,
                          double c0, double s0, double tau, double t,
                          const std::vector<MovingObstacle>& moving, const DwaConfig& c,
                          double growth) {
  const bool turning = std::abs(w) > 1e-9;
  const double radius = turning ? v / w : 0.0;
  const double th = pose.yaw + w * tau;
  const double ch = std::cos(th), sh = std::sin(th);
  const Eigen::Vector2d at = arc_point(pose, v, radius, turning, tau, ch, sh, c0, s0);
  for (size_t i = 0; i < discs.centres.size(); ++i) {
    const Eigen::Vector2d& o = discs.centres[i];
    if (meets_mover(moving, at.x() + ch * o.x() - sh * o.y(), at.y() + sh * o.x() + ch * o.y(),
                    discs.radii[i], t, c, growth)) {
      return true;
    }
  }
  return false;
}

}  // namespace

void DwaConfig::validate() const {
  require(finite_positive(max_v), "max_v", "must be positive");
  require(std::isfinite(min_v) && min_v <= 0.0, "min_v",
          "must not be positive (0 forbids reversing)");
  require(finite_positive(max_w), "max_w", "must be positive");
  require(finite_positive(acc_v), "acc_v", "must be positive");
  require(finite_positive(dec_v), "dec_v", "must be positive");
  require(finite_positive(acc_w), "acc_w", "must be positive");
  require(finite_positive(control_period), "control_period", "must be positive");
  require(v_samples >= 1 && v_samples <= 1000, "v_samples", "must lie in [1, 1000]");
  require(w_samples >= 1 && w_samples <= 1000, "w_samples", "must lie in [1, 1000]");
  require(finite_positive(sim_dt), "sim_dt", "must be positive");
  require(std::isfinite(sim_time) && sim_time >= sim_dt, "sim_time", "must be at least sim_dt");
  require(std::isfinite(alpha) && alpha >= 0.0, "alpha", "must not be negative");
  require(std::isfinite(beta) && beta >= 0.0, "beta", "must not be negative");
  require(std::isfinite(gamma) && gamma >= 0.0, "gamma", "must not be negative");
  require(alpha + beta + gamma > 0.0, "alpha", "alpha, beta and gamma must not all be zero");
  require(finite_positive(dist_cap), "dist_cap", "must be positive");
  require(std::isfinite(prediction_time) && prediction_time >= 0.0, "prediction_time",
          "must not be negative");
  require(std::isfinite(reaction_time) && reaction_time >= 0.0, "reaction_time",
          "must not be negative");
  require(std::isfinite(moving_margin) && moving_margin >= 0.0, "moving_margin",
          "must not be negative");
  require(std::isfinite(moving_growth) && moving_growth >= 0.0, "moving_growth",
          "must not be negative");
  require(std::isfinite(disc_padding) && disc_padding >= 0.0, "disc_padding",
          "must not be negative");
  require(std::isfinite(moving_safety_time) && moving_safety_time >= 0.0, "moving_safety_time",
          "must not be negative");
  require(std::isfinite(delta) && delta >= 0.0, "delta", "must not be negative");
  require(std::isfinite(epsilon) && epsilon >= 0.0, "epsilon", "must not be negative");
  require(finite_positive(clearance_cap), "clearance_cap", "must be positive");
  require(first_v_samples >= 1 && first_v_samples <= 1000, "first_v_samples", "must lie in [1, 1000]");
  require(first_w_samples >= 1 && first_w_samples <= 1000, "first_w_samples", "must lie in [1, 1000]");
  require(second_v_samples >= 1 && second_v_samples <= 1000, "second_v_samples", "must lie in [1, 1000]");
  require(second_w_samples >= 1 && second_w_samples <= 1000, "second_w_samples", "must lie in [1, 1000]");
  require(std::isfinite(moving_growth_cap) && moving_growth_cap >= 0.0, "moving_growth_cap",
          "must not be negative");
  require(std::isfinite(moving_buffer) && moving_buffer >= 0.0, "moving_buffer", "must not be negative");
  require(finite_positive(max_mover_speed), "max_mover_speed", "must be positive");
  require(finite_positive(max_mover_radius), "max_mover_radius", "must be positive");
  require(planner != Planner::kSpaceTime || prediction_time >= sim_dt, "prediction_time",
          "the space-time planner's horizon must be at least sim_dt");
}

FootprintDiscs FootprintDiscs::cover(const core::Footprint& footprint, int max_discs) {
  FootprintDiscs d;
  d.circumscribed_radius = footprint.circumscribed_radius();
  if (footprint.is_circle()) {
    d.centres.emplace_back(0.0, 0.0);
    d.radii.push_back(footprint.circumscribed_radius());
  } else {
    double x0 = kInf, y0 = kInf, x1 = -kInf, y1 = -kInf;
    for (const auto& p : footprint.points()) {
      x0 = std::min(x0, p.x());
      y0 = std::min(y0, p.y());
      x1 = std::max(x1, p.x());
      y1 = std::max(y1, p.y());
    }
    const bool along_x = (x1 - x0) >= (y1 - y0);
    const double length = along_x ? x1 - x0 : y1 - y0;
    const double width = along_x ? y1 - y0 : x1 - x0;
    // Equal slices of the box along its longer side (at most max_discs); each disc covers its
    // slice's rectangle, so the discs cover the box and the polygon in it.
    // Slices of half the width keep the discs' bulge past the sides small (about 3 %).
    const int n = std::clamp(static_cast<int>(std::ceil(2.0 * length / std::max(width, 1e-9) - 1e-9)),
                             1, std::max(1, max_discs));
    const double slice = length / n;
    const double r = 0.5 * std::hypot(slice, width);
    for (int i = 0; i < n; ++i) {
      const double a = (along_x ? x0 : y0) + (i + 0.5) * slice;
      const double b = along_x ? 0.5 * (y0 + y1) : 0.5 * (x0 + x1);
      d.centres.push_back(along_x ? Eigen::Vector2d(a, b) : Eigen::Vector2d(b, a));
      d.radii.push_back(r);
    }
  }
  for (size_t i = 0; i < d.centres.size(); ++i) {
    d.reach = std::max(d.reach, d.centres[i].norm() + d.radii[i]);
  }
  return d;
}

Dwa::Dwa(DwaConfig config, const core::Footprint& footprint)
    : config_((config.validate(), config)), discs_(FootprintDiscs::cover(footprint)) {
  for (double& r : discs_.radii) r += config_.disc_padding;
  discs_.reach += config_.disc_padding;
  steps_ = std::max(1, static_cast<int>(std::lround(config_.sim_time / config_.sim_dt)));
}

double Dwa::field_max_distance(double resolution) const {
  // Room for the footprint and for skipping the whole look-ahead (dist_cap) at once.
  return config_.dist_cap + discs_.reach + 2.0 * resolution;
}

std::vector<double> window_samples(double lo, double hi, int n, bool add_zero) {
  std::vector<double> out;
  if (!(hi > lo) || n <= 1) {
    out.push_back(hi > lo ? 0.5 * (lo + hi) : lo);
  } else {
    for (int i = 0; i < n; ++i) out.push_back(lo + (hi - lo) * i / (n - 1));
  }
  // Straight ahead (w = 0) is always worth a look when the window holds it.
  if (add_zero && lo < 0.0 && hi > 0.0 &&
      std::none_of(out.begin(), out.end(), [](double x) { return x == 0.0; })) {
    out.insert(std::upper_bound(out.begin(), out.end(), 0.0), 0.0);
  }
  return out;
}

Window dynamic_window(const DwaConfig& c, double v0, double w0) {
  const double dt = c.control_period;
  Window win;
  // Braking lowers |v| at dec_v, speeding up raises it at acc_v.
  const double down = v0 > 0.0 ? c.dec_v : c.acc_v;
  const double up = v0 < 0.0 ? c.dec_v : c.acc_v;
  win.v_lo = std::max(c.min_v, v0 - down * dt);
  win.v_hi = std::min(c.max_v, v0 + up * dt);
  if (win.v_hi < win.v_lo) win.v_hi = win.v_lo = std::clamp(v0, c.min_v, c.max_v);
  win.w_lo = std::max(-c.max_w, w0 - c.acc_w * dt);
  win.w_hi = std::min(c.max_w, w0 + c.acc_w * dt);
  if (win.w_hi < win.w_lo) win.w_hi = win.w_lo = std::clamp(w0, -c.max_w, c.max_w);
  return win;
}

std::vector<Pose2> Dwa::rollout(const Pose2& pose, double v, double w) const {
  std::vector<Pose2> out;
  out.push_back(pose);
  for (int k = 1; k <= steps_; ++k) {
    const double t = k * config_.sim_dt;
    const double th = pose.yaw + w * t;
    Pose2 p;
    if (std::abs(w) > 1e-9) {
      p.x = pose.x + v / w * (std::sin(th) - std::sin(pose.yaw));
      p.y = pose.y - v / w * (std::cos(th) - std::cos(pose.yaw));
    } else {
      p.x = pose.x + v * t * std::cos(pose.yaw);
      p.y = pose.y + v * t * std::sin(pose.yaw);
    }
    p.yaw = std::remainder(th, 2.0 * kPi);
    out.push_back(p);
  }
  return out;
}

template <class Distance>
DwaResult Dwa::search(const Pose2& pose, double v0, double w0, const Eigen::Vector2d& target,
                      const Distance& distance, bool shortcut,
                      const std::vector<MovingObstacle>& moving, std::optional<double> max_v_now,
                      std::vector<Candidate>* all) const {
  const DwaConfig& c = config_;
  Window win = window(v0, w0);
  if (max_v_now) {
    // Slow down for the goal, but never faster than the brakes allow.
    win.v_hi = std::max(win.v_lo, std::min(win.v_hi, *max_v_now));
  }
  const std::vector<double> vs = window_samples(win.v_lo, win.v_hi, c.v_samples, false);
  const std::vector<double> ws = window_samples(win.w_lo, win.w_hi, c.w_samples, true);
  const double cap = c.dist_cap;
  const bool predict = c.predict_moving_obstacles && !moving.empty();
  const bool continuations = predict && c.moving_continuations;
  const size_t n_discs = discs_.centres.size();
  // A disc's distance (measured at its cell's centre) changes by at most its displacement
  // plus a cell diagonal between two poses, and its centre moves at most
  // (|v| + |w| |o|) sim_dt a step. So a disc s metres clear of every obstacle cannot touch one
  // for the next (s - slack) / displacement steps: the search skips those checks (sphere
  // tracing along the arc), and its result stays exactly that of the straightforward search.
  // (On the grid, that is: a point off it reads max_distance, and bounds nothing.) The
  // computed poses are a few ulps off the true arc, and the tabled turn drifts by ~1e-16 a
  // step, which |v / w| magnifies; the slack and the displacement carry margins far above
  // both (1e-9 m plus 1e-12 of the coordinates and the radius; 1e-9 relative plus 1e-14 of
  // the radius a step), far below anything that changes a skip in practice.
  const double cell_slack = distance.resolution() * std::sqrt(2.0) * (1.0 + 1e-9) + 1e-9 +
                            1e-12 * (std::abs(pose.x) + std::abs(pose.y));
  constexpr size_t kMaxDiscs = detail::kMaxDiscs;
  if (n_discs > kMaxDiscs) throw std::logic_error("too many footprint discs");
  double disc_norm[kMaxDiscs];
  for (size_t i = 0; i < n_discs; ++i) disc_norm[i] = discs_.centres[i].norm();
  std::vector<Candidate> candidates;
  candidates.reserve(vs.size() * ws.size());
  // Every arc of one w turns the same: the heading change after k steps, (cos, sin) of
  // w k sim_dt, once per w (by incremental rotation) for all the v that share it. A pose at
  // any step is then a few products, and the search jumps straight to the next step at which
  // some disc's distance must be looked up.
  const int predict_steps =
      std::min(3 * steps_, static_cast<int>(std::ceil(c.prediction_time / c.sim_dt - 1e-9)));
  const int max_horizon = 3 * steps_;
  const size_t stride = static_cast<size_t>(max_horizon) + 1;
  std::vector<double> rot_c_all(stride * ws.size()), rot_s_all(rot_c_all.size());
  // (Step by step for all w at once: each w's rotation is a chain of dependent products,
  // and the chains of the other w fill its latency.)
  std::vector<double> cos_d(ws.size()), sin_d(ws.size());
  for (size_t wi = 0; wi < ws.size(); ++wi) {
    cos_d[wi] = std::cos(ws[wi] * c.sim_dt);
    sin_d[wi] = std::sin(ws[wi] * c.sim_dt);
    rot_c_all[wi * stride] = 1.0;
    rot_s_all[wi * stride] = 0.0;
  }
  for (int k = 1; k <= max_horizon; ++k) {
    for (size_t wi = 0; wi < ws.size(); ++wi) {
      double* rc = &rot_c_all[wi * stride];
      double* rs = &rot_s_all[wi * stride];
      rc[k] = rc[k - 1] * cos_d[wi] - rs[k - 1] * sin_d[wi];
      rs[k] = rs[k - 1] * cos_d[wi] + rc[k - 1] * sin_d[wi];
    }
  }
  const double c0 = std::cos(pose.yaw), s0 = std::sin(pose.yaw);
  // The arc is followed for sim_time, and further along the same curve (up to three times
  // as long) until dist_cap metres are covered: dist looks that far ahead, as Fox et al.'s
  // distance along the curvature does.
  const auto horizon_of = [&](double speed) {
    int horizon = steps_;
    if (speed * c.sim_dt > 0.0) {
      horizon = std::clamp(static_cast<int>(std::ceil(cap / (speed * c.sim_dt))), steps_, max_horizon);
    }
    // Movers are checked over the whole prediction horizon, a robot turning on the spot too.
    if (predict) horizon = std::max(horizon, predict_steps);
    return horizon;
  };
  // The fast search traces the turning arcs side by side (detail::trace_arcs: the loop below
  // in SIMD lanes, the same result) where the CPU allows.
  std::vector<detail::ArcTrace> traced;
  if constexpr (std::is_same_v<Distance, FieldDistance>) {
    if (shortcut && !predict && detail::trace_arcs_available(distance.field) &&
        stride * ws.size() < (static_cast<size_t>(1) << 31)) {  // the lanes' 32-bit indices
      traced.resize(vs.size() * ws.size());
      std::vector<int> horizon(vs.size());
      for (size_t vi = 0; vi < vs.size(); ++vi) horizon[vi] = horizon_of(std::abs(vs[vi]));
      double disc_x[kMaxDiscs], disc_y[kMaxDiscs];
      for (size_t i = 0; i < n_discs; ++i) {
        disc_x[i] = discs_.centres[i].x();
        disc_y[i] = discs_.centres[i].y();
      }
      detail::ArcBatch batch;
      batch.n_v = static_cast<int>(vs.size());
      batch.n_w = static_cast<int>(ws.size());
      batch.v = vs.data();
      batch.w = ws.data();
      batch.horizon = horizon.data();
      batch.rot_c = rot_c_all.data();
      batch.rot_s = rot_s_all.data();
      batch.stride = static_cast<int>(stride);
      batch.x = pose.x;
      batch.y = pose.y;
      batch.c0 = c0;
      batch.s0 = s0;
      batch.sim_dt = c.sim_dt;
      batch.n_discs = static_cast<int>(n_discs);
      batch.disc_x = disc_x;
      batch.disc_y = disc_y;
      batch.disc_r = discs_.radii.data();
      batch.disc_norm = disc_norm;
      batch.cell_slack = cell_slack;
      detail::trace_arcs(batch, distance.field, traced.data());
    }
  }
  for (size_t vi = 0; vi < vs.size(); ++vi) {
    const double v = vs[vi];
    for (size_t wi = 0; wi < ws.size(); ++wi) {
      const double w = ws[wi];
      const double* rot_c = &rot_c_all[wi * stride];
      const double* rot_s = &rot_s_all[wi * stride];
      const bool turning = std::abs(w) > 1e-9;
      Candidate cand;
      cand.v = v;
      cand.w = w;
      const double radius = turning ? v / w : 0.0;
      const double speed = std::abs(v);
      const int horizon = horizon_of(speed);
      double steps_per_metre[kMaxDiscs] = {}, slack = cell_slack;
      if (shortcut) {
        for (size_t i = 0; i < n_discs; ++i) {
          steps_per_metre[i] = detail::steps_per_metre(speed, w, radius, disc_norm[i], c.sim_dt);
        }
        slack = detail::skip_slack(cell_slack, radius);
      }
      // The same for the disc of radius `reach` round base_link, which holds every disc: one
      // lookup clears them all while the robot is far from everything.
      const double steps_per_metre_all =
          shortcut ? detail::steps_per_metre(speed, w, radius, discs_.reach, c.sim_dt) : 0.0;
      int free_steps = 0;
      int skip_until[kMaxDiscs] = {0, 0, 0, 0, 0, 0, 0, 0};
      bool collided = false;
      const bool was_traced = !traced.empty() && turning;
      if (was_traced) {
        free_steps = traced[vi * ws.size() + wi].free_steps;
        collided = traced[vi * ws.size() + wi].collided;
      }
      // With continuations, once the held arc meets a predicted mover it goes on, checked
      // against the static obstacles only, so that the continuations know how far the curve
      // is free of them.
      bool met_mover = false;
      int k = 0;
      while (!was_traced) {
        // The next step where a check is due: every step with prediction (the movers move),
        // else the first step at which some disc's skip runs out.
        int next = k + 1;
        if (shortcut && !predict) {
          int due = skip_until[0];
          for (size_t i = 1; i < n_discs; ++i) due = std::min(due, skip_until[i]);
          next = std::max(next, due + 1);
        }
        if (next > horizon) {
          free_steps = horizon;
          break;
        }
        k = next;
        // The pose after k steps, exactly on the arc.
        const double t = k * c.sim_dt;
        const double ch = c0 * rot_c[k] - s0 * rot_s[k];
        const double sh = s0 * rot_c[k] + c0 * rot_s[k];
        const Eigen::Vector2d at = arc_point(pose, v, radius, turning, t, ch, sh, c0, s0);
        const double x = at.x(), y = at.y();
        if (shortcut && n_discs > 1) {
          const double s_all = distance(x, y) - discs_.reach;
          if (s_all > slack && distance.on_grid(x, y)) {
            const int until = k + static_cast<int>(std::min((s_all - slack) * steps_per_metre_all, 1e6));
            for (size_t i = 0; i < n_discs; ++i) skip_until[i] = std::max(skip_until[i], until);
            if (!predict) continue;
          }
        }
        bool hit = false;
        for (size_t i = 0; i < n_discs && !hit; ++i) {
          if (k <= skip_until[i]) continue;
          const Eigen::Vector2d& o = discs_.centres[i];
          const double dx = x + ch * o.x() - sh * o.y();
          const double dy = y + sh * o.x() + ch * o.y();
          const double s_i = distance(dx, dy) - discs_.radii[i];
          if (s_i <= 0.0) {
            hit = true;
          } else if (shortcut && s_i > slack && distance.on_grid(dx, dy)) {
            skip_until[i] = k + static_cast<int>(std::min((s_i - slack) * steps_per_metre[i], 1e6));
          }
        }
        if (!hit && predict && t <= c.prediction_time && !met_mover) {
          bool hit_mover = false;
          for (size_t i = 0; i < n_discs && !hit_mover; ++i) {
            const Eigen::Vector2d& o = discs_.centres[i];
            hit_mover = meets_mover(moving, x + ch * o.x() - sh * o.y(), y + sh * o.x() + ch * o.y(),
                                    discs_.radii[i], t, c, c.moving_growth);
          }
          if (hit_mover) {
            cand.mover_collision_time = t;
            if (continuations) {
              met_mover = true;
            } else {
              hit = true;
            }
          }
        }
        if (hit) {
          collided = true;
          free_steps = k - 1;  // every step before was checked or provably clear
          break;
        }
      }
      // Static obstacles alone: free for static_free_steps (all of the horizon when not
      // collided_static). With continuations the movers are judged by the continuations
      // (below), and an arc that is admissible has one that keeps clear of them: its dist in
      // space-time, under that continuation, is its static clearance. (An arc that meets a
      // mover when held would otherwise lose dist to one that merely goes slower and meets
      // it after prediction_time: the robot crept, and was caught in a crossing lane.)
      const int static_free_steps = free_steps;
      const bool collided_static = collided;
      // The pose the heading is judged at: the end of sim_time, or the last free pose.
      const int k_end = std::min(free_steps, steps_);
      const double t_end = k_end * c.sim_dt;
      const double th = pose.yaw + w * t_end;
      const double ce = c0 * rot_c[k_end] - s0 * rot_s[k_end];
      const double se = s0 * rot_c[k_end] + c0 * rot_s[k_end];
      if (turning) {
        cand.end = {pose.x + radius * (se - s0), pose.y - radius * (ce - c0), th};
      } else {
        cand.end = {pose.x + v * t_end * c0, pose.y + v * t_end * s0, th};
      }
      const double t_free = free_steps * c.sim_dt;
      cand.collides = collided || std::isfinite(cand.mover_collision_time);
      cand.collision_distance =
          collided ? speed * t_free + discs_.circumscribed_radius * std::abs(w) * t_free : kInf;
      cand.dist = std::min(cap, cand.collision_distance);
      // Eq. 1, with the braking starting reaction_time late: the command holds that long
      // before the next cycle can brake, so the distance to stop in is what is left after it.
      // (With reaction_time 0 this is the paper's eq. 1 exactly; with a control period or more
      // an arc admissible now leaves a braking arc admissible next cycle, so the robot does
      // not drive itself to where nothing is.)
      // (With continuations the movers have their own check below: eq. 1 is about braking
      // for the static obstacles.)
      const double t_static = static_free_steps * c.sim_dt;
      const double eq1_dist =
          continuations ? std::min(cap, collided_static ? speed * t_static +
                                                              discs_.circumscribed_radius *
                                                                  std::abs(w) * t_static
                                                        : kInf)
                        : cand.dist;
      const double room = std::max(0.0, eq1_dist - c.reaction_time * (speed + std::abs(w) * discs_.circumscribed_radius));
      cand.admissible = speed <= std::sqrt(2.0 * room * c.dec_v) &&
                        std::abs(w) <= std::sqrt(2.0 * room * c.acc_w);
      if (continuations) {
        // Holding the arc is a safe way on only when it meets nothing, static or moving,
        // within prediction_time (an arc cut short by a wall must brake, and braking must
        // keep clear of the movers too).
        if (std::isfinite(cand.mover_collision_time) ||
            (collided_static && t_static <= c.prediction_time)) {
          cand.static_free_time = collided_static ? t_static : kInf;
          escape(cand, pose, distance, moving, cand.static_free_time, c.moving_growth);
        }
      } else if (cand.mover_collision_time < c.moving_safety_time) {
        // Braking does not save the robot from something that comes at it: an arc that meets
        // a moving obstacle's predicted position sooner than moving_safety_time is out.
        cand.admissible = false;
      }
      // The angle between the heading at the end (ce, se) and the direction to the target.
      const double tx = target.x() - cand.end.x, ty = target.y() - cand.end.y;
      const double angle = std::atan2(ce * ty - se * tx, ce * tx + se * ty);
      cand.heading = 1.0 - std::abs(angle) / kPi;
      candidates.push_back(cand);
    }
  }

  // With prediction, the admissible arcs that meet no mover within prediction_time come
  // first: when there are any, only they are scored (an arc that meets a mover later than
  // moving_safety_time is admissible, but never preferred to one that keeps clear of all).
  DwaResult r;
  r.candidates = static_cast<int>(candidates.size());
  bool clear_of_movers = false;
  for (Candidate& k : candidates) {
    // With continuations: an arc from which every way on meets something is out.
    if (continuations && std::isfinite(k.escape_time)) k.admissible = false;
    if (!k.admissible) continue;
    ++r.admissible;
    if (!std::isfinite(k.mover_collision_time)) clear_of_movers = true;
  }
  if (clear_of_movers && !continuations) {
    for (Candidate& k : candidates) {
      if (k.admissible && std::isfinite(k.mover_collision_time)) {
        k.admissible = false;
        k.deferred = true;
      }
    }
  }
  // Normalize over the admissible candidates and pick the best (the first of equals).
  double max_h = 0.0, max_d = 0.0, max_vel = 0.0;
  for (const Candidate& k : candidates) {
    if (!k.admissible) continue;
    max_h = std::max(max_h, k.heading);
    max_d = std::max(max_d, k.dist);
    max_vel = std::max(max_vel, k.v);
  }
  int best = -1;
  for (size_t i = 0; i < candidates.size(); ++i) {
    Candidate& k = candidates[i];
    if (!k.admissible) continue;
    k.score = (max_h > 0.0 ? c.alpha * k.heading / max_h : 0.0) +
              (max_d > 0.0 ? c.beta * k.dist / max_d : 0.0) +
              (max_vel > 0.0 ? c.gamma * std::max(0.0, k.v) / max_vel : 0.0);
    if (best < 0 || k.score > candidates[best].score) best = static_cast<int>(i);
  }
  if (best >= 0) {
    r.found = true;
    r.best = candidates[best];
    r.v = r.best.v;
    r.w = r.best.w;
  } else {
    // Nothing admissible. When what makes the arcs inadmissible is a moving obstacle, get out
    // of its way: the arc whose first collision is with the mover, as late as possible.
    // (With continuations: the arc whose best way on meets something latest.)
    const auto latest = [&](const Candidate& k) {
      return continuations ? k.escape_time : k.mover_collision_time;
    };
    // With continuations and moving_growth, first the latest first contact with the movers
    // where they are predicted to be (no growth): the growth stands for the tracker's error,
    // and once every arc meets the grown discs it says more about the growth than about the
    // movers (a mover coming back up its lane, a box passing ahead: backing away or edging
    // forward out of the lane both meet a grown disc within a second or two, and only the
    // prediction itself tells them apart). Then the latest grown contact, then heading.
    // (The candidates in that order without the first key, each then checked against the
    // predicted discs until one keeps clear of them: the same choice as checking them all.)
    std::vector<int> order;
    for (size_t i = 0; i < candidates.size(); ++i) {
      if (std::isfinite(candidates[i].mover_collision_time)) order.push_back(static_cast<int>(i));
    }
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      const Candidate &ka = candidates[a], &kb = candidates[b];
      return latest(ka) > latest(kb) || (latest(ka) == latest(kb) && ka.heading > kb.heading);
    });
    int evade = order.empty() ? -1 : order.front();
    if (continuations && c.moving_growth > 0.0) {
      double best_mean = -kInf;
      for (const int i : order) {
        Candidate k = candidates[i];
        k.mover_collision_time = first_mover_contact(k, pose, moving, 0.0);
        k.escape_time = kInf;
        if (std::isfinite(k.mover_collision_time) || k.static_free_time <= c.prediction_time) {
          escape(k, pose, distance, moving, k.static_free_time, 0.0);
        }
        if (k.escape_time > best_mean) {
          best_mean = k.escape_time;
          evade = i;
        }
        if (!std::isfinite(best_mean)) break;
      }
    }
    if (evade >= 0) {
      r.best = candidates[evade];
      r.v = r.best.v;
      r.w = r.best.w;
      r.evading = true;
      r.stop_reason =
          std::string(kEvadingReason) +
          (continuations ? ": every arc of the window, held, braked or sped up, meets it or an "
                           "obstacle within " + std::to_string(c.prediction_time) + " s"
                         : " predicted to meet every arc within " +
                               std::to_string(c.moving_safety_time) + " s");
    } else {
      // Brake at the limits, straight.
      r.v = v0 > 0.0 ? std::max(0.0, v0 - c.dec_v * c.control_period)
                     : std::min(0.0, v0 + c.dec_v * c.control_period);
      r.w = w0 > 0.0 ? std::max(0.0, w0 - c.acc_w * c.control_period)
                     : std::min(0.0, w0 + c.acc_w * c.control_period);
      r.stop_reason = "no admissible velocity: every arc of the window meets an obstacle too near "
                      "to stop before it";
    }
  }
  if (all) *all = std::move(candidates);
  return r;
}

template <class Distance>
void Dwa::escape(Candidate& cand, const Pose2& pose, const Distance& distance,
                 const std::vector<MovingObstacle>& moving, double t_static,
                 double growth) const {
  const DwaConfig& c = config_;
  const double v = cand.v, w = cand.w;
  const bool turning = std::abs(w) > 1e-9;
  const double c0 = std::cos(pose.yaw), s0 = std::sin(pose.yaw);
  // Braking follows the arc's curve (the same curvature; a turn on the spot slows its turn):
  // after t seconds the robot is where the held arc is after tau(t) <= t, so the held arc's
  // trace says where it meets a static obstacle.
  const bool driving = std::abs(v) > 1e-9;
  const double u0 = driving ? std::abs(v) : std::abs(w);
  const double a_down = driving ? c.dec_v : c.acc_w;
  const double delay = std::max(c.control_period, c.reaction_time);
  const auto collides_at = [&](double t, double tau) {
    return tau > t_static ||
           held_arc_meets_mover(discs_, pose, v, w, c0, s0, tau, t, moving, c, growth);
  };
  const int steps = static_cast<int>(std::floor(c.prediction_time / c.sim_dt + 1e-9));
  cand.escape_time = std::min(cand.mover_collision_time, t_static);
  cand.continuation = Candidate::Continuation::kHold;
  if (u0 > 1e-9) {  // (standing still, braking and holding are the same)
    // Braking's first contact, +inf when it keeps clear for prediction_time.
    double brake = kInf;
    for (int k = 1; k <= steps && !std::isfinite(brake); ++k) {
      const double t = k * c.sim_dt, s = t - delay, stop = u0 / a_down;
      const double tau = t <= delay ? t
                                    : delay + (s < stop ? s - a_down * s * s / (2.0 * u0)
                                                        : 0.5 * u0 / a_down);
      if (collides_at(t, tau)) brake = t;
    }
    if (brake > cand.escape_time) {
      cand.escape_time = brake;
      cand.continuation = Candidate::Continuation::kBrake;
    }
  }
  if (!std::isfinite(cand.escape_time)) return;
  // Speeding up: v grows at acc_v (forwards from a standstill) to its limit while w holds,
  // so the curve opens; stepped arc by arc, each step's static obstacles looked up.
  const double sign = v < 0.0 ? -1.0 : 1.0;
  const double v_limit = v < 0.0 ? c.min_v : c.max_v;
  if (std::abs(v_limit) <= std::abs(v) * (1.0 + 1e-9)) return;
  double x = pose.x, y = pose.y, th = pose.yaw, speed_up = kInf;
  for (int k = 1; k <= steps && !std::isfinite(speed_up); ++k) {
    const double t = k * c.sim_dt;
    const auto v_at = [&](double tt) {
      return tt <= delay ? v
                         : sign * std::min(std::abs(v_limit), std::abs(v) + c.acc_v * (tt - delay));
    };
    const double vm = 0.5 * (v_at(t - c.sim_dt) + v_at(t));  // the step's mean speed
    if (turning) {
      const double th1 = th + w * c.sim_dt;
      x += vm / w * (std::sin(th1) - std::sin(th));
      y -= vm / w * (std::cos(th1) - std::cos(th));
      th = th1;
    } else {
      x += vm * c.sim_dt * std::cos(th);
      y += vm * c.sim_dt * std::sin(th);
    }
    const double ch = std::cos(th), sh = std::sin(th);
    for (size_t i = 0; i < discs_.centres.size() && !std::isfinite(speed_up); ++i) {
      const Eigen::Vector2d& o = discs_.centres[i];
      const double dx = x + ch * o.x() - sh * o.y();
      const double dy = y + sh * o.x() + ch * o.y();
      if (distance(dx, dy) - discs_.radii[i] <= 0.0 ||
          meets_mover(moving, dx, dy, discs_.radii[i], t, c, growth)) {
        speed_up = t;
      }
    }
  }
  if (speed_up > cand.escape_time) {
    cand.escape_time = speed_up;
    cand.continuation = Candidate::Continuation::kSpeedUp;
  }
}

double Dwa::first_mover_contact(const Candidate& cand, const Pose2& pose,
                                const std::vector<MovingObstacle>& moving, double growth) const {
  const DwaConfig& c = config_;
  const double c0 = std::cos(pose.yaw), s0 = std::sin(pose.yaw);
  const int steps = static_cast<int>(std::floor(c.prediction_time / c.sim_dt + 1e-9));
  for (int k = 1; k <= steps; ++k) {
    const double t = k * c.sim_dt;
    if (held_arc_meets_mover(discs_, pose, cand.v, cand.w, c0, s0, t, t, moving, c, growth)) {
      return t;
    }
  }
  return kInf;
}

namespace {
// Whether `is_static` holds at some point of the circle of radius r about p (32 of them):
// where the nearest obstacle, r off, is one of the static map's.
bool static_within(const std::function<bool(const Eigen::Vector2d&)>& is_static,
                   const Eigen::Vector2d& p, double r) {
  constexpr int kRays = 32;
  for (int i = 0; i < kRays; ++i) {
    const double a = 2.0 * kPi * i / kRays;
    if (is_static(p + r * Eigen::Vector2d(std::cos(a), std::sin(a)))) return true;
  }
  return false;
}
}  // namespace

void turn_back_at_obstacles(std::vector<MovingObstacle>& moving, const DistanceField& field,
                            double horizon, double dt, double clearance,
                            const std::function<bool(const Eigen::Vector2d&)>& is_static) {
  if (!(dt > 0.0) || !std::isfinite(dt) || !std::isfinite(horizon) || horizon < 0.0 ||
      !std::isfinite(clearance) || clearance < 0.0) {
    throw std::invalid_argument(
        "turn_back_at_obstacles: dt must be positive and finite, horizon and clearance finite and "
        "not negative (got dt " + std::to_string(dt) + ", horizon " + std::to_string(horizon) +
        ", clearance " + std::to_string(clearance) + ")");
  }
  const core::GridGeometry& g = field.geometry();
  const auto on_grid = [&](const Eigen::Vector2d& p) {
    int mx, my;
    return g.world_to_map(p.x(), p.y(), mx, my);
  };
  for (MovingObstacle& m : moving) {
    m.turn_back = kInf;
    // A mover whose future its source knows goes where its path says.
    if (m.known_future() || m.velocity.squaredNorm() == 0.0 || !on_grid(m.position)) continue;
    const double contact =
        std::min(m.radius + clearance, 0.5 * field.at(m.position.x(), m.position.y()));
    const int steps = static_cast<int>(std::floor(horizon / dt + 1e-9));
    for (int k = 1; k <= steps; ++k) {
      const Eigen::Vector2d p = m.position + m.velocity * (k * dt);
      if (!on_grid(p)) break;
      const double d = field.at(p.x(), p.y());
      if (d <= contact && (!is_static || static_within(is_static, p, d + g.resolution))) {
        m.turn_back = (k - 1) * dt;
        break;
      }
    }
  }
}

core::CostmapView without_moving_obstacles(
    const core::CostmapView& view, const std::vector<MovingObstacle>& moving, double lag,
    double margin, std::vector<uint8_t>& buffer,
    const std::function<bool(const Eigen::Vector2d&)>& keep) {
  if (view.empty() || moving.empty()) return view;
  const core::GridGeometry& g = view.geometry();
  buffer.assign(view.data(), view.data() + g.cell_count());
  for (const MovingObstacle& m : moving) {
    // The capsule from where the mover was `lag` seconds ago to where it is now.
    const Eigen::Vector2d b = m.position, a = m.position - m.velocity * lag;
    const double reach = m.radius + margin;
    const Eigen::Vector2d lo = a.cwiseMin(b).array() - reach, hi = a.cwiseMax(b).array() + reach;
    const auto cell = [&](double w, double o, int n) {
      if (!std::isfinite(w)) return w > 0.0 ? n - 1 : 0;
      return static_cast<int>(std::clamp(std::floor((w - o) / g.resolution), 0.0, n - 1.0));
    };
    const int x0 = cell(lo.x(), g.origin.x(), g.size_x), x1 = cell(hi.x(), g.origin.x(), g.size_x);
    const int y0 = cell(lo.y(), g.origin.y(), g.size_y), y1 = cell(hi.y(), g.origin.y(), g.size_y);
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    for (int my = y0; my <= y1; ++my) {
      for (int mx = x0; mx <= x1; ++mx) {
        uint8_t& cost = buffer[g.index(mx, my)];
        if (cost != core::kLethalObstacle) continue;
        const Eigen::Vector2d p = g.map_to_world(mx, my);
        const double u = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
        if ((p - (a + u * ab)).norm() <= reach && !(keep && keep(p))) cost = core::kFreeSpace;
      }
    }
  }
  return core::CostmapView(g, view.frame_id(), buffer.data());
}

DwaResult Dwa::compute(const Pose2& pose, double v0, double w0, const Eigen::Vector2d& target,
                       const DistanceField& field, const std::vector<MovingObstacle>& moving,
                       std::optional<double> max_v_now, std::vector<Candidate>* all) const {
  return search(pose, v0, w0, target, FieldDistance{field}, true, moving, max_v_now, all);
}

DwaResult Dwa::compute_reference(const Pose2& pose, double v0, double w0,
                                 const Eigen::Vector2d& target, const core::CostmapView& view,
                                 const std::vector<MovingObstacle>& moving,
                                 std::optional<double> max_v_now,
                                 std::vector<Candidate>* all) const {
  return search(pose, v0, w0, target,
                BruteForceDistance{view, field_max_distance(view.resolution())}, false,
                moving, max_v_now, all);
}

}  // namespace veer::dwa
