#include "veer_dwa/spacetime.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace veer::dwa {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
// A robot slower than this at a contact is standing: a mover that runs into it is not the
// planner's doing (the braking ICS check allows it, the evasion ranks it after contacts
// while moving).
constexpr double kStandingSpeed = 0.1;

// (c, s) turned by b radians: cos and sin of b as their Taylor series to b^7 (below 2e-13
// for |b| <= 0.05, a step's half turn at 2 rad/s and 0.05 s), in a few IEEE operations.
inline void turn(double& c, double& s, double b) {
  const double b2 = b * b;
  const double cb = 1.0 - b2 * (0.5 - b2 * (1.0 / 24.0 - b2 * (1.0 / 720.0)));
  const double sb = b * (1.0 - b2 * (1.0 / 6.0 - b2 * (1.0 / 120.0 - b2 * (1.0 / 5040.0))));
  const double nc = c * cb - s * sb;
  s = s * cb + c * sb;
  c = nc;
}

// v moved towards `target` for dt: |v| grows at `up` and shrinks at `down`.
inline double approach(double v, double target, double up, double down, double dt) {
  if (target > v) return std::min(target, v + (v < 0.0 ? down : up) * dt);
  return std::max(target, v - (v > 0.0 ? down : up) * dt);
}

double norm2(double x, double y) { return std::sqrt(x * x + y * y); }

// The movers worth checking this cycle: those whose predicted discs come within what the
// robot can reach over the horizon (its top speed times the horizon, its own reach and the
// clearance that the critic counts).
std::vector<size_t> movers_in_reach(const Prediction& p, const Pose2& pose, double reach) {
  std::vector<size_t> out;
  for (size_t j = 0; j < p.movers.size(); ++j) {
    const Prediction::Track& tr = p.movers[j];
    for (size_t k = 0; k < tr.x.size(); ++k) {
      if (norm2(tr.x[k] - pose.x, tr.y[k] - pose.y) - tr.radius[k] <= reach) {
        out.push_back(j);
        break;
      }
    }
  }
  return out;
}

}  // namespace

const char* profile_name(Profile p) {
  switch (p) {
    case Profile::kHold: return "hold";
    case Profile::kBrake: return "brake";
    case Profile::kTarget: return "target";
    case Profile::kSwerveBack: return "swerve_back";
    case Profile::kWaitGo: return "wait_go";
  }
  return "?";
}

std::vector<ControlSequence> sample_sequences(const DwaConfig& c, const Dwa::Window& win,
                                              double v_cap) {
  const std::vector<double> vs = window_samples(win.v_lo, win.v_hi, c.first_v_samples, false);
  const std::vector<double> ws = window_samples(win.w_lo, win.w_hi, c.first_w_samples, true);
  // The targets after the commit time, over the robot's whole range of velocities.
  const std::vector<double> v2s = window_samples(std::min(c.min_v, 0.0), v_cap, c.second_v_samples, false);
  const std::vector<double> w2s = window_samples(-c.max_w, c.max_w, c.second_w_samples, true);
  const double commit = std::max(c.control_period, c.reaction_time);
  constexpr double kWaits[] = {0.5, 1.0, 1.5, 2.0, 3.0};
  constexpr double kSwerveAfter = 1.0;  // s after the commit
  std::vector<ControlSequence> out;
  out.reserve(vs.size() * ws.size() * (v2s.size() * w2s.size() + 8));
  uint32_t first = 0;
  for (const double v1 : vs) {
    for (const double w1 : ws) {
      const auto add = [&](Profile p, double v2, double w2, double go = kInf, double v3 = 0.0,
                           double w3 = 0.0) {
        ControlSequence q;
        q.v1 = v1;
        q.w1 = w1;
        q.v2 = v2;
        q.w2 = w2;
        q.go_time = go;
        q.v3 = std::isfinite(go) ? v3 : v2;
        q.w3 = std::isfinite(go) ? w3 : w2;
        q.profile = p;
        q.first = first;
        out.push_back(q);
      };
      add(Profile::kHold, v1, w1);
      add(Profile::kBrake, 0.0, 0.0);
      for (const double v2 : v2s) {
        for (const double w2 : w2s) {
          if ((v2 == v1 && w2 == w1) || (v2 == 0.0 && w2 == 0.0)) continue;  // hold, brake
          add(Profile::kTarget, v2, w2);
        }
      }
      if (w1 != 0.0) add(Profile::kSwerveBack, v1, w1, commit + kSwerveAfter, v1, -w1);
      for (const double wait : kWaits) {
        if (wait < c.prediction_time) add(Profile::kWaitGo, 0.0, 0.0, wait, v_cap, 0.0);
      }
      ++first;
    }
  }
  return out;
}

double heading_critic(const Rollout& r, const PlanTargets& t) {
  const double ce = std::cos(r.heading_pose.yaw), se = std::sin(r.heading_pose.yaw);
  const double tx = t.target.x() - r.heading_pose.x, ty = t.target.y() - r.heading_pose.y;
  const double angle = std::atan2(ce * ty - se * tx, ce * tx + se * ty);
  return 1.0 - std::abs(angle) / kPi;
}

double clearance_critic(const Rollout& r, double cap) {
  return std::clamp(std::min(r.static_clearance, r.mover_clearance), 0.0, cap);
}

double progress_critic(const Rollout& r, const Pose2& start, const PlanTargets& t) {
  const Eigen::Vector2d& p = t.progress_point;
  return norm2(p.x() - start.x, p.y() - start.y) - norm2(p.x() - r.end.x, p.y() - r.end.y);
}

double time_critic(const Rollout& r, const PlanTargets& t, double horizon, double max_v) {
  if (std::isfinite(r.goal_time)) return r.goal_time;
  const Eigen::Vector2d& p = t.progress_point;
  return horizon + norm2(p.x() - r.end.x, p.y() - r.end.y) / max_v;
}

SpaceTimePlanner::SpaceTimePlanner(DwaConfig config, const core::Footprint& footprint)
    : config_((config.validate(), config)), discs_(FootprintDiscs::cover(footprint)) {
  for (double& r : discs_.radii) r += config_.disc_padding;
  discs_.reach += config_.disc_padding;
  steps_ = std::max(1, static_cast<int>(std::ceil(config_.prediction_time / config_.sim_dt - 1e-9)));
}

double SpaceTimePlanner::field_max_distance(double resolution) const {
  return std::max(config_.dist_cap, config_.clearance_cap) + discs_.reach + 2.0 * resolution;
}

Rollout SpaceTimePlanner::roll(const Pose2& pose, double v0, double w0, const ControlSequence& q,
                               const PlanTargets& targets, const DistanceField& field,
                               const Prediction& prediction) const {
  std::vector<Rollout> out(1);
  roll_all(pose, v0, w0, {q}, targets, field, prediction, out);
  return out[0];
}

// Every sequence rolled out side by side, step by step: the state of all of them in arrays
// (a sequence's steps depend on one another, different sequences' do not, so the loop over
// them keeps the processor busy where one sequence alone would wait on each product), the
// checks only for those still clear of everything.
void SpaceTimePlanner::roll_all(const Pose2& pose, double v0, double w0,
                                const std::vector<ControlSequence>& seqs, const PlanTargets& targets,
                                const DistanceField& field, const Prediction& prediction,
                                std::vector<Rollout>& out) const {
  const DwaConfig& c = config_;
  const size_t n = seqs.size();
  out.assign(n, Rollout{});
  if (n == 0) return;
  const double dt = c.sim_dt;
  const double commit = std::max(c.control_period, c.reaction_time);
  const int heading_step = std::min(steps_, std::max(1, static_cast<int>(std::lround(c.sim_time / dt))));
  const double cap = c.clearance_cap;
  const size_t n_discs = discs_.centres.size();
  const double reach = discs_.reach;
  // The skip of static checks (sphere tracing): the robot's centre and its discs move at
  // most `disp` a step, and the field is measured between cell centres.
  const double top = std::max(c.max_v, -c.min_v);
  const double disp = (top + c.max_w * reach) * dt + 1e-9;
  const double slack = field.geometry().resolution * std::sqrt(2.0) + 1e-9;
  // The field's value at a point, and whether the point is on its grid (off it the field
  // reads its cap, which bounds nothing).
  const core::GridGeometry& g = field.geometry();
  const double inv_res = 1.0 / g.resolution, ox = g.origin.x(), oy = g.origin.y();
  const double nx = g.size_x, ny = g.size_y;
  const double* cells = field.cells();
  const size_t off_grid = static_cast<size_t>(g.size_x) * static_cast<size_t>(g.size_y);
  const auto lookup = [&](double wx, double wy, bool& on) {
    const double fx = (wx - ox) * inv_res, fy = (wy - oy) * inv_res;
    on = fx >= 0.0 && fy >= 0.0 && fx < nx && fy < ny;
    return cells[on ? static_cast<size_t>(static_cast<int>(fy)) * g.size_x + static_cast<int>(fx) : off_grid];
  };
  std::vector<double> x(n, pose.x), y(n, pose.y), ch(n, std::cos(pose.yaw)), sh(n, std::sin(pose.yaw));
  std::vector<double> v(n, v0), w(n, w0);
  std::vector<int> next_static(n, 1);
  std::vector<uint8_t> alive(n, 1);
  std::vector<double> end_x(n, pose.x), end_y(n, pose.y), end_c(n, ch[0]), end_s(n, sh[0]);
  std::vector<double> head_x(n, pose.x), head_y(n, pose.y), head_c(n, ch[0]), head_s(n, sh[0]);
  const bool goal = targets.goal.has_value();
  const double gx = goal ? targets.goal->x() : 0.0, gy = goal ? targets.goal->y() : 0.0;
  const double goal_tol2 = targets.goal_tolerance * targets.goal_tolerance;
  size_t living = n;
  for (int k = 1; k <= steps_ && living > 0; ++k) {
    const double t0 = (k - 1) * dt, t = k * dt;
    const bool committed = t0 < commit;
    for (size_t i = 0; i < n; ++i) {
      if (!alive[i]) continue;
      // The dynamics: the step's target, reached at the limits; the mean velocities of the
      // step turn the heading half way, then move the robot, then turn it the rest.
      const ControlSequence& q = seqs[i];
      const double tv = committed ? q.v1 : (t0 < q.go_time ? q.v2 : q.v3);
      const double tw = committed ? q.w1 : (t0 < q.go_time ? q.w2 : q.w3);
      const double v1 = approach(v[i], tv, c.acc_v, c.dec_v, dt);
      const double w1 = approach(w[i], tw, c.acc_w, c.acc_w, dt);
      const double vm = 0.5 * (v[i] + v1), half = 0.25 * (w[i] + w1) * dt;
      v[i] = v1;
      w[i] = w1;
      double ci = ch[i], si = sh[i];
      turn(ci, si, half);
      const double xi = x[i] + vm * dt * ci, yi = y[i] + vm * dt * si;
      turn(ci, si, half);
      x[i] = xi;
      y[i] = yi;
      ch[i] = ci;
      sh[i] = si;
      // The checks.
      Rollout& r = out[i];
      const bool moving = std::abs(v[i]) > kStandingSpeed || std::abs(w[i]) * reach > kStandingSpeed;
      bool hit_static = false;
      if (k >= next_static[i]) {
        bool on = false;
        const double room = lookup(xi, yi, on) - reach - slack;
        if (room > cap && on) {
          next_static[i] = k + std::max(1, static_cast<int>((room - cap) / disp));
          r.static_clearance = std::min(r.static_clearance, cap);
        } else {
          double least = kInf;
          for (size_t d = 0; d < n_discs; ++d) {
            const Eigen::Vector2d& o = discs_.centres[d];
            bool on_d = false;
            least = std::min(least, lookup(xi + ci * o.x() - si * o.y(), yi + si * o.x() + ci * o.y(), on_d) -
                                        discs_.radii[d]);
          }
          r.static_clearance = std::min(r.static_clearance, least);
          hit_static = least <= 0.0;
          next_static[i] = k + 1;
        }
      }
      bool hit_grown = false, hit_nominal = false;
      if (k <= prediction.steps) {
        for (const Prediction::Track& tr : prediction.movers) {
          const double mx = tr.x[k], my = tr.y[k];
          const double far = reach + tr.radius[k] + cap;
          const double ex = xi - mx, ey = yi - my;
          if (ex * ex + ey * ey > far * far) continue;
          double least = kInf;
          for (size_t d = 0; d < n_discs; ++d) {
            const Eigen::Vector2d& o = discs_.centres[d];
            least = std::min(least, norm2(xi + ci * o.x() - si * o.y() - mx, yi + si * o.x() + ci * o.y() - my) -
                                        discs_.radii[d]);
          }
          r.mover_clearance = std::min(r.mover_clearance, least - tr.nominal[k]);
          hit_grown = hit_grown || least <= tr.radius[k];
          hit_nominal = hit_nominal || least <= tr.nominal[k];
        }
      }
      if (hit_static && !std::isfinite(r.static_contact_time)) r.static_contact_time = t;
      if ((hit_static || hit_grown) && !std::isfinite(r.contact_time)) {
        r.contact_time = t;
        r.moving_at_contact = moving;
      }
      if (hit_static || hit_nominal) {
        r.nominal_contact_time = t;
        r.brake_contact_time = moving ? t : kInf;  // (read for the braking sequences)
        r.moving_at_nominal_contact = moving;
        alive[i] = 0;
        --living;
        continue;
      }
      if (k <= heading_step && !std::isfinite(r.contact_time)) {
        head_x[i] = xi;
        head_y[i] = yi;
        head_c[i] = ci;
        head_s[i] = si;
      }
      end_x[i] = xi;
      end_y[i] = yi;
      end_c[i] = ci;
      end_s[i] = si;
      if (goal && !std::isfinite(r.goal_time)) {
        const double dx = xi - gx, dy = yi - gy;
        if (dx * dx + dy * dy <= goal_tol2) r.goal_time = t;
      }
    }
  }
  for (size_t i = 0; i < n; ++i) {
    Rollout& r = out[i];
    r.heading_pose = {head_x[i], head_y[i], std::atan2(head_s[i], head_c[i])};
    r.end = {end_x[i], end_y[i], std::atan2(end_s[i], end_c[i])};
    r.static_clearance = std::min(r.static_clearance, cap);
    r.mover_clearance = std::min(r.mover_clearance, cap);
  }
}

std::vector<Pose2> SpaceTimePlanner::trajectory(const Pose2& pose, double v0, double w0,
                                                const ControlSequence& q) const {
  const DwaConfig& c = config_;
  const double dt = c.sim_dt;
  const double commit = std::max(c.control_period, c.reaction_time);
  std::vector<Pose2> out{pose};
  double x = pose.x, y = pose.y, ch = std::cos(pose.yaw), sh = std::sin(pose.yaw), yaw = pose.yaw;
  double v = v0, w = w0;
  for (int k = 1; k <= steps_; ++k) {
    const double t0 = (k - 1) * dt;
    const double tv = t0 < commit ? q.v1 : (t0 < q.go_time ? q.v2 : q.v3);
    const double tw = t0 < commit ? q.w1 : (t0 < q.go_time ? q.w2 : q.w3);
    const double v1 = approach(v, tv, c.acc_v, c.dec_v, dt);
    const double w1 = approach(w, tw, c.acc_w, c.acc_w, dt);
    const double vm = 0.5 * (v + v1), wm = 0.5 * (w + w1);
    v = v1;
    w = w1;
    turn(ch, sh, 0.5 * wm * dt);
    x += vm * dt * ch;
    y += vm * dt * sh;
    turn(ch, sh, 0.5 * wm * dt);
    yaw += wm * dt;
    out.push_back({x, y, std::remainder(yaw, 2.0 * kPi)});
  }
  return out;
}

DwaResult SpaceTimePlanner::compute(const Pose2& pose, double v0, double w0,
                                    const PlanTargets& targets, const DistanceField& field,
                                    const Prediction& prediction, std::optional<double> max_v_now,
                                    std::vector<std::pair<ControlSequence, Rollout>>* all) const {
  const DwaConfig& c = config_;
  if (!prediction.empty() && (prediction.steps < steps_ || std::abs(prediction.dt - c.sim_dt) > 1e-12)) {
    throw std::invalid_argument("SpaceTimePlanner::compute: the prediction covers " +
                                std::to_string(prediction.steps) + " steps of " +
                                std::to_string(prediction.dt) + " s; the planner needs " +
                                std::to_string(steps_) + " of " + std::to_string(c.sim_dt) + " s");
  }
  Dwa::Window win = dynamic_window(c, v0, w0);
  double v_cap = c.max_v;
  if (max_v_now) {
    win.v_hi = std::max(win.v_lo, std::min(win.v_hi, *max_v_now));
    v_cap = std::max(0.0, std::min(c.max_v, *max_v_now));
  }
  const std::vector<ControlSequence> seqs = sample_sequences(c, win, v_cap);
  // Only the movers the robot can reach within the horizon are checked.
  const double reach_all = std::max(c.max_v, -c.min_v) * c.prediction_time + discs_.reach + c.clearance_cap;
  Prediction near;
  near.dt = prediction.dt;
  near.steps = prediction.steps;
  for (const size_t j : movers_in_reach(prediction, pose, reach_all)) near.movers.push_back(prediction.movers[j]);
  std::vector<Rollout> rolls;
  roll_all(pose, v0, w0, seqs, targets, field, near, rolls);

  // Braking ICS: a first command is safe when, braked after the commit time, the robot
  // stands before anything touches it (the grown discs, or only the nominal ones).
  const uint32_t n_first = seqs.empty() ? 0 : seqs.back().first + 1;
  std::vector<char> brake_ok_grown(n_first, 0), brake_ok_nominal(n_first, 0);
  for (size_t i = 0; i < seqs.size(); ++i) {
    if (seqs[i].profile != Profile::kBrake) continue;
    const Rollout& b = rolls[i];
    brake_ok_nominal[seqs[i].first] = !std::isfinite(b.brake_contact_time);
    brake_ok_grown[seqs[i].first] =
        brake_ok_nominal[seqs[i].first] && (!std::isfinite(b.contact_time) || !b.moving_at_contact);
  }
  const auto admissible_at = [&](int level) {
    int n = 0;
    for (size_t i = 0; i < seqs.size(); ++i) {
      Rollout& r = rolls[i];
      const uint32_t f = seqs[i].first;
      r.admissible = level == 0   ? !std::isfinite(r.contact_time) && brake_ok_grown[f]
                     : level == 1 ? !std::isfinite(r.nominal_contact_time) && brake_ok_nominal[f]
                                  : !std::isfinite(r.nominal_contact_time);
      n += r.admissible;
    }
    return n;
  };
  DwaResult res;
  res.candidates = static_cast<int>(seqs.size());
  // First clear of the grown discs with a safe braking; then of the nominal ones; then of
  // the nominal ones though braking would not be safe (driving on is the way out).
  for (int level = 0; level < 3; ++level) {
    res.admissible = admissible_at(level);
    if (res.admissible > 0) {
      res.level = level;
      break;
    }
  }

  // The critics' raw terms, and their largest values over the admissible sequences.
  double max_h = 0.0, max_c = 0.0, max_v = 0.0, max_p = 0.0, min_t = kInf;
  for (size_t i = 0; i < seqs.size(); ++i) {
    Rollout& r = rolls[i];
    r.heading = heading_critic(r, targets);
    r.clearance = clearance_critic(r, c.clearance_cap);
    r.velocity = std::max(0.0, seqs[i].v1);
    r.progress = progress_critic(r, pose, targets);
    r.time = time_critic(r, targets, c.prediction_time, c.max_v);
    if (!r.admissible) continue;
    max_h = std::max(max_h, r.heading);
    max_c = std::max(max_c, r.clearance);
    max_v = std::max(max_v, r.velocity);
    max_p = std::max(max_p, r.progress);
    min_t = std::min(min_t, r.time);
  }
  int best = -1;
  for (size_t i = 0; i < seqs.size(); ++i) {
    Rollout& r = rolls[i];
    if (!r.admissible) continue;
    r.score = (max_h > 0.0 ? c.alpha * r.heading / max_h : 0.0) +
              (max_c > 0.0 ? c.beta * r.clearance / max_c : 0.0) +
              (max_v > 0.0 ? c.gamma * r.velocity / max_v : 0.0) +
              (max_p > 0.0 ? c.delta * r.progress / max_p : 0.0) +
              (std::isfinite(min_t) && r.time > 0.0 ? c.epsilon * min_t / r.time : 0.0);
    if (best < 0 || r.score > rolls[best].score) best = static_cast<int>(i);
  }
  const auto fill = [&](int i) {
    const ControlSequence& q = seqs[i];
    const Rollout& r = rolls[i];
    res.v = q.v1;
    res.w = q.w1;
    res.best.v = q.v1;
    res.best.w = q.w1;
    res.best.admissible = r.admissible;
    res.best.score = r.score;
    res.best.heading = r.heading;
    res.best.dist = r.clearance;
    res.best.mover_collision_time = r.contact_time;
    res.best.end = r.end;
    res.profile = profile_name(q.profile);
    res.path = trajectory(pose, v0, w0, q);
  };
  if (best >= 0) {
    res.found = true;
    fill(best);
  } else {
    // Nothing keeps clear even of the nominal discs: the sequence whose first contact comes
    // latest; among equals one standing at the contact, then clearance, then heading.
    const auto key = [&](const Rollout& r) {
      return r.nominal_contact_time + (r.moving_at_nominal_contact ? 0.0 : 0.5 * c.sim_dt);
    };
    bool movers_involved = false;
    int evade = -1;
    for (size_t i = 0; i < seqs.size(); ++i) {
      const Rollout& r = rolls[i];
      if (r.static_contact_time > r.nominal_contact_time) movers_involved = true;
      if (evade < 0) {
        evade = static_cast<int>(i);
        continue;
      }
      const Rollout& e = rolls[evade];
      const double ka = key(r), kb = key(e);
      if (ka > kb || (ka == kb && (r.clearance > e.clearance ||
                                   (r.clearance == e.clearance && r.heading > e.heading)))) {
        evade = static_cast<int>(i);
      }
    }
    if (movers_involved && evade >= 0) {
      fill(evade);
      res.evading = true;
      res.stop_reason = std::string(kEvadingReason) +
                        ": every sequence of the window meets a mover or an obstacle within " +
                        std::to_string(c.prediction_time) + " s";
    } else {
      res.v = v0 > 0.0 ? std::max(0.0, v0 - c.dec_v * c.control_period)
                       : std::min(0.0, v0 + c.dec_v * c.control_period);
      res.w = w0 > 0.0 ? std::max(0.0, w0 - c.acc_w * c.control_period)
                       : std::min(0.0, w0 + c.acc_w * c.control_period);
      res.stop_reason = "no admissible velocity: every sequence of the window meets an obstacle";
    }
  }
  if (all) {
    all->clear();
    all->reserve(seqs.size());
    for (size_t i = 0; i < seqs.size(); ++i) all->emplace_back(seqs[i], rolls[i]);
  }
  return res;
}

}  // namespace veer::dwa
