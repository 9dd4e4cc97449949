// TransformTimeCache: insertion, pruning and interpolation of one link's samples.
#include "tf_buffer_time_cache.hpp"

#include <algorithm>

namespace veer {

Eigen::Isometry3d TransformSample::isometry() const {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = rotation.toRotationMatrix();
  out.translation() = translation;
  return out;
}

bool TransformTimeCache::insert(const TransformSample& sample) {
  if (is_static_) {
    samples_.assign(1, sample);
    return true;
  }
  if (!samples_.empty() && sample.stamp < newest() - cache_time_) return false;
  const auto later = std::lower_bound(
      samples_.begin(), samples_.end(), sample.stamp,
      [](const TransformSample& stored, Time stamp) { return stored.stamp < stamp; });
  if (later != samples_.end() && later->stamp == sample.stamp) {
    *later = sample;
  } else {
    samples_.insert(later, sample);
  }
  const Time keep_from = newest() - cache_time_;
  while (samples_.front().stamp < keep_from) samples_.pop_front();
  return true;
}

std::optional<TransformSample> TransformTimeCache::at(Time time) const {
  if (samples_.empty()) return std::nullopt;
  if (is_static_) return samples_.front();
  if (time < oldest() || time > newest()) return std::nullopt;
  const auto after = std::lower_bound(
      samples_.begin(), samples_.end(), time,
      [](const TransformSample& stored, Time stamp) { return stored.stamp < stamp; });
  if (after->stamp == time) return *after;
  const TransformSample& before = *(after - 1);
  const double ratio = static_cast<double>((time - before.stamp).ns) /
                       static_cast<double>((after->stamp - before.stamp).ns);
  TransformSample out;
  out.stamp = time;
  out.translation = before.translation + ratio * (after->translation - before.translation);
  out.rotation = before.rotation.slerp(ratio, after->rotation).normalized();
  return out;
}

}  // namespace veer
