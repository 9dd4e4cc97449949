// Private part of TransformBuffer: the transforms of one frame link over time.
#pragma once

#include <Eigen/Geometry>
#include <deque>
#include <optional>

#include "veer_runtime/time.hpp"

namespace veer {

/// One transform of a link: parent_from_child as a translation and a unit quaternion.
struct TransformSample {
  Time stamp{};
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();

  Eigen::Isometry3d isometry() const;
};

/// The samples of one link, sorted by time. A static cache holds one sample valid at every
/// time; a dynamic one keeps 'cache_time' behind its newest sample and interpolates.
class TransformTimeCache {
 public:
  TransformTimeCache(bool is_static, Duration cache_time)
      : is_static_(is_static), cache_time_(cache_time) {}

  bool is_static() const { return is_static_; }
  bool empty() const { return samples_.empty(); }
  size_t size() const { return samples_.size(); }
  /// Precondition for both: not 'empty()'.
  Time oldest() const { return samples_.front().stamp; }
  Time newest() const { return samples_.back().stamp; }

  /// Stores 'sample' (replacing one with the same stamp) and prunes what fell out of the
  /// cache time. Returns false for a dynamic sample older than the cache keeps.
  bool insert(const TransformSample& sample);

  /// The transform at 'time', interpolated between the samples around it; empty when
  /// 'time' is outside [oldest, newest] of a dynamic cache.
  std::optional<TransformSample> at(Time time) const;

 private:
  bool is_static_;
  Duration cache_time_;
  std::deque<TransformSample> samples_{};
};

}  // namespace veer
