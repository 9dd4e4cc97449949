#include "veer_planner/path_smoothing.hpp"

#include <algorithm>
#include <cmath>

namespace veer::planner {
namespace {

double heading(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::atan2(b.y() - a.y(), b.x() - a.x());
}

}  // namespace

double polyline_length(const std::vector<Eigen::Vector2d>& points) {
  double sum = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) sum += (points[i] - points[i - 1]).norm();
  return sum;
}

double polyline_cost(const std::vector<Eigen::Vector2d>& points, const CostmapSpace& space) {
  double sum = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    sum += space.motion_cost(points[i - 1], points[i]);
  }
  return sum;
}

bool polyline_valid(const std::vector<Eigen::Vector2d>& points, const CostmapSpace& space) {
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (!space.motion_valid(points[i - 1], points[i])) return false;
    if (space.heading_matters() && i + 1 < points.size() &&
        !space.turn_valid(points[i], heading(points[i - 1], points[i]),
                          heading(points[i], points[i + 1]))) {
      return false;
    }
  }
  return true;
}

bool repair_turns(std::vector<Eigen::Vector2d>& points, const CostmapSpace& space) {
  if (!space.heading_matters()) return true;
  const double res = space.resolution();
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    const Eigen::Vector2d p = points[i - 1], v = points[i], n = points[i + 1];
    if (space.turn_valid(v, heading(p, v), heading(v, n))) continue;
    const double room = 0.5 * std::min((v - p).norm(), (n - v).norm());
    bool cut = false;
    for (int k = 1; k <= 8 && k * res <= room && !cut; ++k) {
      const double d = k * res;
      const Eigen::Vector2d a = v + (p - v).normalized() * d;
      const Eigen::Vector2d b = v + (n - v).normalized() * d;
      if (!space.motion_valid(a, b) || !space.turn_valid(a, heading(p, a), heading(a, b)) ||
          !space.turn_valid(b, heading(a, b), heading(b, n))) {
        continue;
      }
      points[i] = a;
      points.insert(points.begin() + static_cast<std::ptrdiff_t>(i) + 1, b);
      ++i;  // b's turn is valid; the next corner is n
      cut = true;
    }
    if (!cut) return false;
  }
  return true;
}

std::vector<Eigen::Vector2d> shortcut_polyline(const std::vector<Eigen::Vector2d>& points,
                                               const CostmapSpace& space) {
  if (points.size() <= 2) return points;
  const std::size_t n = points.size();
  // cumulative[i]: the cost of the polyline up to points[i].
  std::vector<double> cumulative(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    cumulative[i] = cumulative[i - 1] + space.motion_cost(points[i - 1], points[i]);
  }
  std::vector<Eigen::Vector2d> out{points.front()};
  // For a polygon, the turn on the spot at points[i] from the heading the robot arrives with
  // must be free too.
  auto reachable = [&](std::size_t i, std::size_t j) {
    if (!space.motion_valid(points[i], points[j])) return false;
    if (space.heading_matters() && out.size() >= 2 &&
        !space.turn_valid(points[i], heading(out[out.size() - 2], points[i]),
                          heading(points[i], points[j]))) {
      return false;
    }
    return !space.has_soft_costs() ||
           space.motion_cost(points[i], points[j]) <= cumulative[j] - cumulative[i] + 1e-9;
  };
  std::size_t i = 0;
  while (i + 1 < n) {
    // Double the stride while the shortcut holds, then bisect between the last good stride
    // and the first bad one. The next point is kept even when not reachable (a polygon's turn):
    // check_path then rejects the path.
    std::size_t good = i + 1, stride = 2;
    std::size_t bad = n;
    while (true) {
      const std::size_t j = std::min(i + stride, n - 1);
      if (reachable(i, j)) {
        good = j;
        if (j == n - 1) break;
        stride *= 2;
      } else {
        bad = j;
        break;
      }
    }
    while (bad < n && bad - good > 1) {
      const std::size_t mid = good + (bad - good) / 2;
      if (reachable(i, mid)) {
        good = mid;
      } else {
        bad = mid;
      }
    }
    out.push_back(points[good]);
    i = good;
  }
  return out;
}

void tighten_polyline(std::vector<Eigen::Vector2d>& points, const CostmapSpace& space,
                      std::chrono::steady_clock::time_point deadline, int max_sweeps) {
  const double min_gain = 1e-3 * space.resolution();
  const bool turns = space.heading_matters();
  // Whether points[i] may be at `p`: both motions valid and, for a polygon, the turns on the
  // spot at points[i - 1], at `p` and at points[i + 1].
  auto placeable = [&](std::size_t i, const Eigen::Vector2d& p) {
    const Eigen::Vector2d& a = points[i - 1];
    const Eigen::Vector2d& b = points[i + 1];
    if (!space.motion_valid(a, p) || !space.motion_valid(p, b)) return false;
    if (!turns) return true;
    if (i >= 2 && !space.turn_valid(a, heading(points[i - 2], a), heading(a, p))) return false;
    if (!space.turn_valid(p, heading(a, p), heading(p, b))) return false;
    return i + 2 >= points.size() || space.turn_valid(b, heading(p, b), heading(b, points[i + 2]));
  };
  // Whether points[i] may go: the chord valid and, for a polygon, the turns at its ends.
  auto removable = [&](std::size_t i) {
    const Eigen::Vector2d& a = points[i - 1];
    const Eigen::Vector2d& b = points[i + 1];
    if (!space.motion_valid(a, b)) return false;
    if (!turns) return true;
    if (i >= 2 && !space.turn_valid(a, heading(points[i - 2], a), heading(a, b))) return false;
    return i + 2 >= points.size() || space.turn_valid(b, heading(a, b), heading(b, points[i + 2]));
  };
  auto local_cost = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& v,
                        const Eigen::Vector2d& b) {
    return space.motion_cost(a, v) + space.motion_cost(v, b);
  };
  // A point is worth another try only when it or a neighbour moved in the last sweep.
  std::vector<uint8_t> active(points.size(), 1), next(points.size(), 0);
  auto wake = [&](std::size_t i) {
    for (std::size_t k = i == 0 ? 0 : i - 1; k <= i + 1 && k < next.size(); ++k) next[k] = 1;
  };
  for (int sweep = 0; sweep < max_sweeps && points.size() > 2; ++sweep) {
    if (std::chrono::steady_clock::now() > deadline) return;
    double gain = 0.0;
    next.assign(points.size(), 0);
    for (std::size_t i = 1; i + 1 < points.size();) {
      if (!active[i]) {
        ++i;
        continue;
      }
      const Eigen::Vector2d a = points[i - 1], v = points[i], b = points[i + 1];
      const double before = local_cost(a, v, b);
      // The chord alone: the point goes.
      if (removable(i)) {
        const double chord = space.motion_cost(a, b);
        if (chord <= before + 1e-12) {
          gain += before - chord;
          points.erase(points.begin() + static_cast<std::ptrdiff_t>(i));
          active.erase(active.begin() + static_cast<std::ptrdiff_t>(i));
          next.erase(next.begin() + static_cast<std::ptrdiff_t>(i));
          wake(i - 1);
          if (i < next.size()) wake(i);
          continue;
        }
      }
      // Else slide it: towards the closest point of the chord, and towards either neighbour
      // (which pulls it round the corner that stops the first move), as far as is valid.
      const Eigen::Vector2d ab = b - a;
      const double ab2 = ab.squaredNorm();
      const double t = ab2 > 0.0 ? std::clamp((v - a).dot(ab) / ab2, 0.0, 1.0) : 0.0;
      const Eigen::Vector2d targets[3] = {a + t * ab, a, b};
      Eigen::Vector2d best = v;
      double best_cost = before;
      for (const Eigen::Vector2d& target : targets) {
        const Eigen::Vector2d dir = target - best;
        if (dir.squaredNorm() < 1e-18) continue;
        double lo = 0.0, hi = 1.0;
        const Eigen::Vector2d from = best;
        for (int k = 0; k < 14; ++k) {
          const double mid = 0.5 * (lo + hi);
          const Eigen::Vector2d p = from + mid * dir;
          if (local_cost(a, p, b) < best_cost && placeable(i, p)) {
            lo = mid;
          } else {
            hi = mid;
          }
        }
        if (lo > 0.0) {
          const Eigen::Vector2d p = from + lo * dir;
          best = p;
          best_cost = local_cost(a, p, b);
        }
      }
      if (best_cost < before) {
        gain += before - best_cost;
        points[i] = best;
        wake(i);
      }
      ++i;
    }
    if (gain < min_gain) return;
    active.swap(next);
  }
}

std::vector<Pose2D> resample_polyline(const std::vector<Eigen::Vector2d>& points,
                                      double max_spacing, double goal_yaw) {
  std::vector<Eigen::Vector2d> kept;
  for (const Eigen::Vector2d& p : points) {
    if (kept.empty() || (p - kept.back()).squaredNorm() > 1e-18) kept.push_back(p);
  }
  std::vector<Pose2D> poses;
  if (kept.empty()) return poses;
  for (std::size_t i = 0; i + 1 < kept.size(); ++i) {
    const Eigen::Vector2d d = kept[i + 1] - kept[i];
    const double len = d.norm();
    const double yaw = std::atan2(d.y(), d.x());
    const int pieces = std::max(1, static_cast<int>(std::ceil(len / max_spacing - 1e-9)));
    for (int k = 0; k < pieces; ++k) {
      const Eigen::Vector2d p = kept[i] + d * (static_cast<double>(k) / pieces);
      poses.push_back({p.x(), p.y(), yaw});
    }
  }
  poses.push_back({kept.back().x(), kept.back().y(), goal_yaw});
  return poses;
}

}  // namespace veer::planner
