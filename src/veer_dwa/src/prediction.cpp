#include "veer_dwa/prediction.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "veer_core/cost_values.hpp"

namespace veer::dwa {

Eigen::Vector2d MovingObstacle::at(double t) const {
  if (known_future()) {
    // path[k] is the centre at (k + 1) path_dt; position is the centre at 0.
    const double u = t / path_dt;
    const double n = static_cast<double>(path.size());
    if (u >= n) return path.back() + velocity * (t - n * path_dt);
    const size_t k = static_cast<size_t>(u);  // the segment from k (position for 0) to k + 1
    const Eigen::Vector2d& a = k == 0 ? position : path[k - 1];
    return a + (path[k] - a) * (u - static_cast<double>(k));
  }
  return position + velocity * (t <= turn_back ? t : 2.0 * turn_back - t);
}

int drop_bad_movers(std::vector<MovingObstacle>& moving, const MoverLimits& limits,
                    std::string* why) {
  int dropped = 0;
  std::vector<MovingObstacle> kept;
  kept.reserve(moving.size());
  for (size_t i = 0; i < moving.size(); ++i) {
    const MovingObstacle& m = moving[i];
    std::string reason;
    if (!m.position.allFinite() || !m.velocity.allFinite() || !std::isfinite(m.radius)) {
      reason = "a non-finite position, velocity or radius";
    } else if (m.radius < 0.0 || m.radius > limits.max_radius) {
      reason = "a radius of " + std::to_string(m.radius) + " m (outside [0, " +
               std::to_string(limits.max_radius) + "])";
    } else if (m.velocity.norm() > limits.max_speed) {
      reason = "a speed of " + std::to_string(m.velocity.norm()) + " m/s (over " +
               std::to_string(limits.max_speed) + ")";
    } else if (!m.path.empty() && !(std::isfinite(m.path_dt) && m.path_dt > 0.0)) {
      reason = "a path without a positive step";
    } else if (std::any_of(m.path.begin(), m.path.end(),
                           [](const Eigen::Vector2d& p) { return !p.allFinite(); })) {
      reason = "a non-finite point on its path";
    }
    if (reason.empty()) {
      kept.push_back(m);
      continue;
    }
    if (why != nullptr && dropped == 0) *why = "mover " + std::to_string(i) + " has " + reason;
    ++dropped;
  }
  moving = std::move(kept);
  return dropped;
}

ConstantVelocityModel::ConstantVelocityModel(double growth, double growth_cap)
    : growth_(growth), growth_cap_(growth_cap) {
  if (!(std::isfinite(growth) && growth >= 0.0) || !(std::isfinite(growth_cap) && growth_cap >= 0.0)) {
    throw std::invalid_argument("ConstantVelocityModel: growth and growth_cap must be finite and "
                                "not negative (got " + std::to_string(growth) + ", " +
                                std::to_string(growth_cap) + ")");
  }
}

double ConstantVelocityModel::uncertainty(const MovingObstacle& m, double t) const {
  if (m.known_future()) return 0.0;
  return std::min(growth_ * t, growth_cap_);
}

std::vector<uint8_t> walls_of(const std::vector<bool>& occupied, int size_x, int size_y,
                              double resolution, double min_extent) {
  if (size_x < 0 || size_y < 0 || occupied.size() != static_cast<size_t>(size_x) * size_y) {
    throw std::invalid_argument("walls_of: the grid is " + std::to_string(size_x) + " x " +
                                std::to_string(size_y) + " but has " +
                                std::to_string(occupied.size()) + " cells");
  }
  std::vector<uint8_t> out(occupied.size(), core::kFreeSpace);
  std::vector<int> label(occupied.size(), -1);
  std::vector<size_t> stack, members;
  for (size_t start = 0; start < occupied.size(); ++start) {
    if (!occupied[start] || label[start] >= 0) continue;
    // One region, by flood fill; its bounding box.
    members.clear();
    stack.assign(1, start);
    label[start] = 0;
    int x0 = size_x, y0 = size_y, x1 = -1, y1 = -1;
    while (!stack.empty()) {
      const size_t i = stack.back();
      stack.pop_back();
      members.push_back(i);
      const int x = static_cast<int>(i % size_x), y = static_cast<int>(i / size_x);
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= size_x || ny >= size_y) continue;
          const size_t j = static_cast<size_t>(ny) * size_x + nx;
          if (occupied[j] && label[j] < 0) {
            label[j] = 0;
            stack.push_back(j);
          }
        }
      }
    }
    const double extent = std::max(x1 - x0 + 1, y1 - y0 + 1) * resolution;
    if (extent >= min_extent) {
      for (const size_t i : members) out[i] = core::kLethalObstacle;
    }
  }
  return out;
}

Prediction predict(const std::vector<MovingObstacle>& moving, const MotionModel& model, double dt,
                   int steps, double margin, double buffer) {
  Prediction p;
  p.dt = dt;
  p.steps = steps;
  p.movers.resize(moving.size());
  for (size_t i = 0; i < moving.size(); ++i) {
    Prediction::Track& tr = p.movers[i];
    const size_t n = static_cast<size_t>(steps) + 1;
    tr.x.resize(n);
    tr.y.resize(n);
    tr.radius.resize(n);
    tr.nominal.resize(n);
    for (size_t k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) * dt;
      const Eigen::Vector2d c = model.centre(moving[i], t);
      tr.x[k] = c.x();
      tr.y[k] = c.y();
      tr.nominal[k] = moving[i].radius + margin;
      tr.radius[k] = tr.nominal[k] + buffer + model.uncertainty(moving[i], t);
    }
  }
  return p;
}

}  // namespace veer::dwa
