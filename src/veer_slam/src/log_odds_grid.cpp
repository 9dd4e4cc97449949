#include "veer_slam/log_odds_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace veer::slam {

LogOddsGrid::LogOddsGrid(double resolution, int width, int height, const Eigen::Vector2d& origin)
    : resolution_(resolution), width_(width), height_(height), origin_(origin) {
  if (!(resolution > 0.0) || width <= 0 || height <= 0) {
    throw std::invalid_argument("LogOddsGrid: resolution and size must be positive");
  }
  const std::size_t n = static_cast<std::size_t>(width) * height;
  cells_.assign(n, 0.0f);
  touched_.assign(n, 0);
  stamp_.assign(n, 0);
}

LogOddsGrid::LogOddsGrid(double resolution, int width, int height, const Eigen::Vector2d& origin,
                         std::vector<float> cells, std::vector<uint8_t> touched)
    : LogOddsGrid(resolution, width, height, origin) {
  if (cells.size() != cells_.size() || touched.size() != touched_.size()) {
    throw std::invalid_argument("LogOddsGrid: cells do not match the size");
  }
  cells_ = std::move(cells);
  touched_ = std::move(touched);
  stamp_.clear();
  stamp_.shrink_to_fit();
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      if (!touched_[index(x, y)]) continue;
      if (known_min_.x() > known_max_.x()) {
        known_min_ = known_max_ = {x, y};
      } else {
        known_min_ = known_min_.cwiseMin(Eigen::Vector2i(x, y));
        known_max_ = known_max_.cwiseMax(Eigen::Vector2i(x, y));
      }
    }
  }
}

LogOddsGrid LogOddsGrid::cropped(Eigen::Vector2i lo, Eigen::Vector2i hi) const {
  lo = lo.cwiseMax(Eigen::Vector2i(0, 0));
  hi = hi.cwiseMin(Eigen::Vector2i(width_ - 1, height_ - 1));
  if (lo.x() > hi.x() || lo.y() > hi.y()) hi = lo = Eigen::Vector2i(0, 0);
  LogOddsGrid out(resolution_, hi.x() - lo.x() + 1, hi.y() - lo.y() + 1,
                  origin_ + resolution_ * lo.cast<double>());
  for (int y = 0; y < out.height_; ++y) {
    for (int x = 0; x < out.width_; ++x) {
      const std::size_t to = out.index(x, y);
      out.cells_[to] = log_odds(lo.x() + x, lo.y() + y);
      out.touched_[to] = known(lo.x() + x, lo.y() + y) ? 1 : 0;
    }
  }
  if (known_min_.x() <= known_max_.x()) {
    out.known_min_ = (known_min_ - lo).cwiseMax(Eigen::Vector2i(0, 0));
    out.known_max_ = (known_max_ - lo).cwiseMin(Eigen::Vector2i(out.width_ - 1, out.height_ - 1));
  }
  // A cropped grid is read, not updated: no stamps.
  out.stamp_.clear();
  out.stamp_.shrink_to_fit();
  return out;
}

double LogOddsGrid::probability(int x, int y) const { return cell_probability(x, y); }

std::vector<float> LogOddsGrid::cells() const {
  if (packed_.empty()) return cells_;
  std::vector<float> out(packed_.size());
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) out[index(x, y)] = log_odds(x, y);
  }
  return out;
}

std::vector<uint8_t> LogOddsGrid::touched() const {
  if (packed_.empty()) return touched_;
  std::vector<uint8_t> out(packed_.size());
  for (std::size_t i = 0; i < packed_.size(); ++i) out[i] = packed_[i] != kUnknown;
  return out;
}

void LogOddsGrid::pack() {
  if (!packed_.empty()) return;
  float largest = 0.0f;
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    if (touched_[i]) largest = std::max(largest, std::abs(cells_[i]));
  }
  packed_step_ = largest > 0.0f ? largest / 127.0f : 1.0f;
  packed_.resize(cells_.size());
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    packed_[i] = touched_[i] ? static_cast<int8_t>(std::clamp(std::lround(cells_[i] / packed_step_), -127L, 127L))
                             : kUnknown;
  }
  std::vector<float>().swap(cells_);
  std::vector<uint8_t>().swap(touched_);
  std::vector<uint32_t>().swap(stamp_);
}

double LogOddsGrid::cell_probability(int x, int y) const {
  const float l = log_odds(x, y);
  return 1.0 - 1.0 / (1.0 + std::exp(static_cast<double>(l)));
}

Eigen::Vector2i LogOddsGrid::cell_of(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d c = (p - origin_) / resolution_;
  return {static_cast<int>(std::floor(c.x())), static_cast<int>(std::floor(c.y()))};
}

double LogOddsGrid::interpolate(const Eigen::Vector2d& p, Eigen::Vector2d* gradient) const {
  // Continuous coordinates in which cell centres are integers.
  const Eigen::Vector2d c = (p - origin_) / resolution_ - Eigen::Vector2d(0.5, 0.5);
  const int x0 = static_cast<int>(std::floor(c.x())), y0 = static_cast<int>(std::floor(c.y()));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= width_ || y0 + 1 >= height_) {
    if (gradient != nullptr) gradient->setZero();
    return 0.0;
  }
  const double fx = c.x() - x0, fy = c.y() - y0;
  const double m00 = cell_probability(x0, y0), m10 = cell_probability(x0 + 1, y0);
  const double m01 = cell_probability(x0, y0 + 1), m11 = cell_probability(x0 + 1, y0 + 1);
  if (gradient != nullptr) {
    gradient->x() = ((1.0 - fy) * (m10 - m00) + fy * (m11 - m01)) / resolution_;
    gradient->y() = ((1.0 - fx) * (m01 - m00) + fx * (m11 - m10)) / resolution_;
  }
  return (1.0 - fy) * ((1.0 - fx) * m00 + fx * m10) + fy * ((1.0 - fx) * m01 + fx * m11);
}

void LogOddsGrid::update(const Eigen::Vector2d& sensor, const std::vector<Eigen::Vector2d>& hits,
                         const GridUpdateConfig& config) {
  if (!packed_.empty()) throw std::logic_error("LogOddsGrid::update: the grid is packed (read-only)");
  if (stamp_.size() != cells_.size()) stamp_.assign(cells_.size(), 0);
  // Stamps 2u (occupied this scan) and 2u + 1 (cleared this scan); wrap before overflow.
  if (++update_ >= 0x7fffffffu) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    update_ = 1;
  }
  // Occupied first, so that free updates of this scan skip the cells its beams end in.
  auto touch = [this](int x, int y, float delta, float lo, float hi) {
    const std::size_t i = index(x, y);
    cells_[i] = std::clamp(cells_[i] + delta, lo, hi);
    if (!touched_[i]) {
      touched_[i] = 1;
      if (known_min_.x() > known_max_.x()) {
        known_min_ = known_max_ = {x, y};
      } else {
        known_min_ = known_min_.cwiseMin(Eigen::Vector2i(x, y));
        known_max_ = known_max_.cwiseMax(Eigen::Vector2i(x, y));
      }
    }
  };
  std::vector<Eigen::Vector2i> ends;
  ends.reserve(hits.size());
  for (const auto& h : hits) {
    const Eigen::Vector2i e = cell_of(h);
    ends.push_back(e);
    if (!inside(e.x(), e.y()) || stamp_[index(e.x(), e.y())] == 2 * update_) continue;
    stamp_[index(e.x(), e.y())] = 2 * update_;
    touch(e.x(), e.y(), config.occupied_log_odds, config.min_log_odds, config.max_log_odds);
  }
  const Eigen::Vector2i s = cell_of(sensor);
  for (const auto& e : ends) {
    // Bresenham from the sensor's cell to (not including) the end cell.
    int x = s.x(), y = s.y();
    const int dx = std::abs(e.x() - x), dy = -std::abs(e.y() - y);
    const int sx = x < e.x() ? 1 : -1, sy = y < e.y() ? 1 : -1;
    int err = dx + dy;
    while (x != e.x() || y != e.y()) {
      if (inside(x, y)) {
        uint32_t& st = stamp_[index(x, y)];
        if (st != 2 * update_ && st != 2 * update_ + 1) {
          st = 2 * update_ + 1;
          touch(x, y, config.free_log_odds, config.min_log_odds, config.max_log_odds);
        }
      }
      const int e2 = 2 * err;
      if (e2 >= dy) {
        err += dy;
        x += sx;
      }
      if (e2 <= dx) {
        err += dx;
        y += sy;
      }
    }
  }
}

}  // namespace veer::slam
