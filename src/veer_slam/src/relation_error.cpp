#include "veer_slam/relation_error.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace veer::slam {

namespace {

// The index of the scan nearest in time to `t`, if within `tolerance`; `order` sorts
// `timestamps`.
bool nearest(const std::vector<double>& timestamps, const std::vector<std::size_t>& order, double t,
             double tolerance, std::size_t& index) {
  const auto it = std::lower_bound(order.begin(), order.end(), t,
                                   [&](std::size_t k, double v) { return timestamps[k] < v; });
  double best = tolerance;
  bool found = false;
  for (auto c = it == order.begin() ? it : it - 1; c != order.end() && c <= it; ++c) {
    const double d = std::abs(timestamps[*c] - t);
    if (d <= best) {
      best = d;
      index = *c;
      found = true;
    }
  }
  return found;
}

}  // namespace

std::vector<Relation> read_relations(const std::string& path, const std::vector<double>& timestamps,
                                     double tolerance, std::size_t* unmatched) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<std::size_t> order(timestamps.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return timestamps[a] < timestamps[b]; });
  std::vector<Relation> out;
  std::size_t missing = 0, line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream s(line);
    double v[8];
    for (double& x : v) {
      if (!(s >> x) || !std::isfinite(x)) {
        throw std::runtime_error(path + ":" + std::to_string(line_no) +
                                 ": a relation needs 8 numbers: t1 t2 x y z roll pitch yaw");
      }
    }
    Relation r;
    if (!nearest(timestamps, order, v[0], tolerance, r.i) || !nearest(timestamps, order, v[1], tolerance, r.j)) {
      ++missing;
      continue;
    }
    r.motion = {v[2], v[3], veer::localization::normalize_angle(v[7])};
    out.push_back(r);
  }
  if (unmatched != nullptr) *unmatched = missing;
  return out;
}

std::vector<Relation> relations_from_reference(const std::vector<Pose2D>& reference) {
  std::vector<Relation> out;
  for (std::size_t i = 0; i + 1 < reference.size(); ++i) {
    out.push_back({i, i + 1, reference[i].between(reference[i + 1])});
  }
  return out;
}

RelationError relation_error(const std::vector<Pose2D>& estimate, const std::vector<Relation>& relations) {
  RelationError e;
  std::vector<double> t, r;
  for (const Relation& rel : relations) {
    if (rel.i >= estimate.size() || rel.j >= estimate.size()) continue;
    const Pose2D err = rel.motion.between(estimate[rel.i].between(estimate[rel.j]));
    t.push_back(err.norm());
    r.push_back(std::abs(err.theta));
  }
  e.relations = t.size();
  auto stats = [](const std::vector<double>& v, double& mean, double& sd) {
    if (v.empty()) return;
    double sum = 0.0;
    for (double x : v) sum += x;
    mean = sum / static_cast<double>(v.size());
    double ss = 0.0;
    for (double x : v) ss += (x - mean) * (x - mean);
    sd = std::sqrt(ss / static_cast<double>(v.size()));
  };
  stats(t, e.translation_mean_m, e.translation_std_m);
  stats(r, e.rotation_mean_rad, e.rotation_std_rad);
  return e;
}

}  // namespace veer::slam
