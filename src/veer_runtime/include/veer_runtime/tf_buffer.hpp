// A buffer of coordinate frames over time, like tf2's BufferCore, with Eigen transforms.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "veer_runtime/error.hpp"
#include "veer_runtime/time.hpp"

namespace veer {

/// A transform at a time: 'transform' is parent_from_child, mapping points expressed in
/// 'child_frame' into 'parent_frame' (geometry_msgs/TransformStamped's header.frame_id is
/// the parent, child_frame_id the child).
struct StampedTransform {
  Time stamp{};
  std::string parent_frame{};
  std::string child_frame{};
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
};

/// A failed transform operation; 'kind()' tells which failure it was.
class TransformError : public Error {
 public:
  enum class Kind { UnknownFrame, NotConnected, Extrapolation, InvalidArgument };

  TransformError(Kind kind, const std::string& what) : Error(what), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

/// The isometry of 'translation' and 'rotation' (x, y, z, w as in geometry_msgs). The
/// quaternion is normalized; a quaternion of (near) zero length or any NaN throws
/// TransformError of kind InvalidArgument.
Eigen::Isometry3d make_transform(const Eigen::Vector3d& translation,
                                 const Eigen::Quaterniond& rotation);

/// The heading (rotation about z) of a transform, in (-pi, pi]: the yaw of a planar pose.
inline double yaw_of(const Eigen::Isometry3d& transform) {
  const Eigen::Matrix3d r = transform.linear();
  return std::atan2(r(1, 0), r(0, 0));
}

class TransformTimeCache;

/// The tree of frames: each child frame has one parent, and a history of dynamic transforms
/// or a single static one. Lookups walk both frames up to their common ancestor and compose;
/// dynamic transforms interpolate linearly in translation and by slerp in rotation, static
/// ones hold at every time. Thread-safe.
class TransformBuffer {
 public:
  /// Keeps dynamic data for 'cache_time' behind the newest sample of each frame.
  explicit TransformBuffer(Duration cache_time = Duration::from_seconds(10));
  ~TransformBuffer();
  TransformBuffer(const TransformBuffer&) = delete;
  TransformBuffer& operator=(const TransformBuffer&) = delete;

  /// Adds a transform from 'authority' (the publisher, for diagnostics). A leading '/' of a
  /// frame id is dropped. A transform with empty frames, 'parent == child', a NaN, a linear
  /// part that is not a rotation, or one that would close a loop throws TransformError of
  /// kind InvalidArgument. A frame that gets a new parent, or changes between static and
  /// dynamic, forgets its history. Returns false, storing nothing, for dynamic data older
  /// than the cache keeps behind the frame's newest sample.
  bool set_transform(const StampedTransform& transform, const std::string& authority,
                     bool is_static);

  /// target_from_source at 'time': maps points in 'source_frame' into 'target_frame'.
  /// 'time' 0 means the latest time for which every dynamic link of the chain has data;
  /// the result's stamp is that time (0 if the chain is all static). Throws TransformError:
  /// UnknownFrame, NotConnected, Extrapolation (time outside a link's data: how a stale
  /// frame shows), InvalidArgument (an empty frame id).
  StampedTransform lookup(const std::string& target_frame, const std::string& source_frame,
                          Time time) const;

  /// Whether 'lookup' would succeed; if not and 'error' is given, why.
  bool can_transform(const std::string& target_frame, const std::string& source_frame, Time time,
                     std::string* error = nullptr) const;

  /// Every frame known as a child or a parent, sorted.
  std::vector<std::string> frames() const;

  /// One line a child frame: parent, static or the time span of its data, and authority.
  std::string frames_as_string() const;

  /// Forgets all dynamic data; static transforms stay, as in tf2.
  void clear();

 private:
  /// A child frame's parent and its transforms over time.
  struct Link {
    std::string parent;
    std::string authority;
    std::unique_ptr<TransformTimeCache> cache;
  };

  const Link* link_of(const std::string& child) const;
  std::vector<std::string> chain_to_root(const std::string& frame) const;
  void check_known(const std::string& frame) const;

  const Duration cache_time_;
  mutable std::mutex mutex_;           ///< Guards the members below.
  std::map<std::string, Link> links_;  ///< By child frame.
  std::set<std::string> frames_;
};

}  // namespace veer
