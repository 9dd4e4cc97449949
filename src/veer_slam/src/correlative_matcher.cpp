#include "veer_slam/correlative_matcher.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace veer::slam {

PrecomputationGrids::PrecomputationGrids(const LogOddsGrid& grid, int depth, double blur_sigma)
    : resolution_(grid.resolution()), origin_(grid.origin()), width_(grid.width()),
      height_(grid.height()), depth_(depth) {
  if (depth < 1 || depth > 12) throw std::invalid_argument("PrecomputationGrids: depth must be 1..12");
  if (!(blur_sigma >= 0.0)) throw std::invalid_argument("PrecomputationGrids: blur_sigma must be >= 0");
  std::vector<float> p(static_cast<std::size_t>(width_) * height_, 0.0f);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      if (grid.known(x, y)) p[static_cast<std::size_t>(y) * width_ + x] = static_cast<float>(grid.probability(x, y));
    }
  }
  // The blur's kernel: offsets within 2 sigma and their weights.
  struct Tap {
    int dx, dy;
    float w;
  };
  std::vector<Tap> taps{{0, 0, 1.0f}};
  const double sigma = blur_sigma / resolution_;  // cells
  const int r = static_cast<int>(std::floor(2.0 * sigma));
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const double d2 = dx * dx + dy * dy;
      if ((dx != 0 || dy != 0) && d2 <= 4.0 * sigma * sigma) {
        taps.push_back({dx, dy, static_cast<float>(std::exp(-d2 / (2.0 * sigma * sigma)))});
      }
    }
  }
  Level base;
  base.width = width_;
  base.height = height_;
  base.cells.resize(static_cast<std::size_t>(width_) * height_);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      float best = 0.0f;
      for (const Tap& t : taps) {
        const int nx = x + t.dx, ny = y + t.dy;
        if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_) continue;
        best = std::max(best, t.w * p[static_cast<std::size_t>(ny) * width_ + nx]);
      }
      base.cells[static_cast<std::size_t>(y) * width_ + x] = static_cast<uint8_t>(std::lround(255.0f * best));
    }
  }
  levels_.push_back(std::move(base));
  // The even depths, d from d - 2: the maximum of the sixteen cells of depth d - 2 that are
  // q = 2^(d-2) apart covers the 2^d x 2^d block (value() gives depth d - 1 from d - 2).
  for (int d = 2; d < depth; d += 2) {
    const int h = 1 << (d - 1);
    Level next;
    next.pad = (1 << d) - 1;
    next.width = width_ + next.pad;
    next.height = height_ + next.pad;
    next.cells.resize(static_cast<std::size_t>(next.width) * next.height);
    for (int iy = 0; iy < next.height; ++iy) {
      const int y = iy - next.pad;
      for (int ix = 0; ix < next.width; ++ix) {
        const int x = ix - next.pad;
        next.cells[static_cast<std::size_t>(iy) * next.width + ix] =
            std::max(std::max(value(d - 1, x, y), value(d - 1, x + h, y)),
                     std::max(value(d - 1, x, y + h), value(d - 1, x + h, y + h)));
      }
    }
    levels_.push_back(std::move(next));
  }
}

std::size_t PrecomputationGrids::memory_bytes() const {
  std::size_t bytes = 0;
  for (const auto& l : levels_) bytes += l.cells.capacity();
  return bytes;
}

long PrecomputationGrids::sum(int depth, const std::vector<Eigen::Vector2i>& cells,
                              const Eigen::Vector2i& lo, const Eigen::Vector2i& hi, int dx,
                              int dy) const {
  long total = 0;
  if (depth % 2 == 1) {
    // The maximum of the four cells of the stored depth below, h apart.
    const Level& l = levels_[depth / 2];
    const int h = 1 << (depth - 1);
    if (lo.x() + dx + l.pad >= 0 && lo.y() + dy + l.pad >= 0 && hi.x() + dx + h + l.pad < l.width &&
        hi.y() + dy + h + l.pad < l.height) {
      const uint8_t* base = l.cells.data() + static_cast<std::ptrdiff_t>(dy + l.pad) * l.width + dx + l.pad;
      const std::ptrdiff_t right = h, up = static_cast<std::ptrdiff_t>(h) * l.width;
      for (const auto& c : cells) {
        const uint8_t* q = base + static_cast<std::ptrdiff_t>(c.y()) * l.width + c.x();
        total += std::max(std::max(q[0], q[right]), std::max(q[up], q[up + right]));
      }
      return total;
    }
    for (const auto& c : cells) total += value(depth, c.x() + dx, c.y() + dy);
    return total;
  }
  const Level& l = levels_[depth / 2];
  if (lo.x() + dx + l.pad >= 0 && lo.y() + dy + l.pad >= 0 && hi.x() + dx + l.pad < l.width &&
      hi.y() + dy + l.pad < l.height) {
    const uint8_t* base = l.cells.data() + static_cast<std::ptrdiff_t>(dy + l.pad) * l.width + dx + l.pad;
    for (const auto& c : cells) total += base[static_cast<std::ptrdiff_t>(c.y()) * l.width + c.x()];
    return total;
  }
  for (const auto& c : cells) total += value(depth, c.x() + dx, c.y() + dy);
  return total;
}

CorrelativeMatcher::CorrelativeMatcher(const LogOddsGrid& grid, int depth, double blur_sigma)
    : grids_(grid, depth, blur_sigma) {}

std::vector<CorrelativeMatcher::DiscreteScan> CorrelativeMatcher::discretize(
    const std::vector<Eigen::Vector2d>& points, const Pose2D& initial,
    const CorrelativeSearchWindow& window) const {
  double max_range = 0.0;
  for (const auto& p : points) max_range = std::max(max_range, p.norm());
  if (window.step_range > 0.0) max_range = std::min(max_range, window.step_range);
  const double res = grids_.resolution();
  // The heading step that moves the farthest point by one cell (Olson 2009).
  double step = max_range > res ? std::acos(1.0 - res * res / (2.0 * max_range * max_range))
                                : 0.1;
  step = std::max(step, 1e-4);
  const int n = static_cast<int>(std::ceil(std::max(0.0, window.angular) / step));
  std::vector<DiscreteScan> scans;
  scans.reserve(2 * n + 1);
  for (int k = -n; k <= n; ++k) {
    DiscreteScan s;
    s.angle = initial.theta + k * step;
    const double c = std::cos(s.angle), si = std::sin(s.angle);
    s.cells.reserve(points.size());
    s.lo = Eigen::Vector2i(std::numeric_limits<int>::max(), std::numeric_limits<int>::max());
    s.hi = -s.lo;
    for (const auto& p : points) {
      const Eigen::Vector2d w(initial.x + c * p.x() - si * p.y(), initial.y + si * p.x() + c * p.y());
      const Eigen::Vector2d g = (w - grids_.origin()) / res;
      const Eigen::Vector2i cell(static_cast<int>(std::floor(g.x())), static_cast<int>(std::floor(g.y())));
      s.cells.push_back(cell);
      s.lo = s.lo.cwiseMin(cell);
      s.hi = s.hi.cwiseMax(cell);
    }
    scans.push_back(std::move(s));
  }
  return scans;
}

double CorrelativeMatcher::score(const DiscreteScan& scan, int depth, int x, int y) const {
  if (scan.cells.empty()) return 0.0;
  const long sum = grids_.sum(depth, scan.cells, scan.lo, scan.hi, x, y);
  return static_cast<double>(sum) / (255.0 * static_cast<double>(scan.cells.size()));
}

namespace {

// Highest score first; ties in a fixed order, so that the search repeats.
template <typename C>
bool better(const C& a, const C& b) {
  if (a.score != b.score) return a.score > b.score;
  if (a.scan != b.scan) return a.scan < b.scan;
  if (a.x != b.x) return a.x < b.x;
  return a.y < b.y;
}

}  // namespace

void CorrelativeMatcher::search(const std::vector<DiscreteScan>& scans, int wx, int depth,
                                std::vector<Candidate>& candidates, double& best_score,
                                Candidate& best, std::size_t& evaluations) const {
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& a, const Candidate& b) { return better(a, b); });
  for (const Candidate& c : candidates) {
    if (c.score <= best_score) break;  // sorted: no later set can beat the best either
    if (depth == 0) {
      best_score = c.score;
      best = c;
      break;
    }
    const int half = 1 << (depth - 1);
    std::vector<Candidate> children;
    children.reserve(4);
    for (int dy : {0, half}) {
      for (int dx : {0, half}) {
        const int x = c.x + dx, y = c.y + dy;
        if (x > wx || y > wx) continue;
        children.push_back({c.scan, x, y, score(scans[c.scan], depth - 1, x, y)});
        ++evaluations;
      }
    }
    search(scans, wx, depth - 1, children, best_score, best, evaluations);
  }
}

CorrelativeMatch CorrelativeMatcher::to_match(const std::vector<DiscreteScan>& scans,
                                              const Pose2D& initial, const Candidate& c) const {
  CorrelativeMatch m;
  m.pose = {initial.x + c.x * grids_.resolution(), initial.y + c.y * grids_.resolution(),
            veer::localization::normalize_angle(scans[c.scan].angle)};
  m.score = c.score;
  return m;
}

std::optional<CorrelativeMatch> CorrelativeMatcher::match(
    const std::vector<Eigen::Vector2d>& points, const Pose2D& initial,
    const CorrelativeSearchWindow& window, double min_score, std::size_t* evaluations) const {
  const std::vector<DiscreteScan> scans = discretize(points, initial, window);
  const int wx = static_cast<int>(std::ceil(std::max(0.0, window.linear) / grids_.resolution()));
  const int top = grids_.depth() - 1;
  const int step = 1 << top;
  std::size_t evals = 0;
  std::vector<Candidate> candidates;
  for (int s = 0; s < static_cast<int>(scans.size()); ++s) {
    for (int y = -wx; y <= wx; y += step) {
      for (int x = -wx; x <= wx; x += step) {
        candidates.push_back({s, x, y, score(scans[s], top, x, y)});
        ++evals;
      }
    }
  }
  double best_score = min_score - 1e-12;
  Candidate best{-1, 0, 0, 0.0};
  search(scans, wx, top, candidates, best_score, best, evals);
  if (evaluations != nullptr) *evaluations = evals;
  if (best.scan < 0) return std::nullopt;
  CorrelativeMatch m = to_match(scans, initial, best);
  m.evaluations = evals;
  return m;
}

std::optional<CorrelativeMatch> CorrelativeMatcher::match_brute_force(
    const std::vector<Eigen::Vector2d>& points, const Pose2D& initial,
    const CorrelativeSearchWindow& window, double min_score, std::size_t* evaluations) const {
  const std::vector<DiscreteScan> scans = discretize(points, initial, window);
  const int wx = static_cast<int>(std::ceil(std::max(0.0, window.linear) / grids_.resolution()));
  std::size_t evals = 0;
  Candidate best{-1, 0, 0, min_score - 1e-12};
  for (int s = 0; s < static_cast<int>(scans.size()); ++s) {
    for (int y = -wx; y <= wx; ++y) {
      for (int x = -wx; x <= wx; ++x) {
        const Candidate c{s, x, y, score(scans[s], 0, x, y)};
        ++evals;
        if (better(c, best)) best = c;
      }
    }
  }
  if (evaluations != nullptr) *evaluations = evals;
  if (best.scan < 0) return std::nullopt;
  CorrelativeMatch m = to_match(scans, initial, best);
  m.evaluations = evals;
  return m;
}

}  // namespace veer::slam
