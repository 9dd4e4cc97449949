// What the navigator's components share: durations for Nav2's messages, the robot's pose from
// tf, and the footprint at a pose on a costmap of veer_costmap's in-process registry.
#pragma once

#include <algorithm>
#include <memory>
#include <optional>
#include <string>

#include <builtin_interfaces/msg/duration.hpp>

#include "veer_core/costmap_view.hpp"
#include "veer_core/footprint.hpp"
#include "veer_costmap/costmap_registry.hpp"
#include "veer_navigator/navigator.hpp"
#include "veer_runtime/node.hpp"
#include "veer_runtime/tf.hpp"

namespace veer_navigator {

inline builtin_interfaces::msg::Duration to_duration(double seconds) {
  const veer::Time t = veer::Time::from_seconds(std::max(0.0, seconds));
  builtin_interfaces::msg::Duration d;
  d.sec(t.sec());
  d.nanosec(t.nanosec());
  return d;
}

/// The pose of `base` in `frame` (x, y, yaw), none without a transform or when the latest is
/// older than `timeout_s` on the node's clock.
inline std::optional<veer::nav::Pose2D> robot_pose(const veer::TransformBuffer& tf, const veer::Node& node,
                                                   const std::string& frame, const std::string& base,
                                                   double timeout_s) {
  try {
    const auto t = tf.lookup(frame, base, veer::Time{0});
    if ((node.now() - t.stamp).seconds() > timeout_s) return std::nullopt;
    return veer::nav::Pose2D{t.transform.translation().x(), t.transform.translation().y(),
                             veer::yaw_of(t.transform)};
  } catch (const veer::TransformError&) {
    return std::nullopt;
  }
}

/// A costmap of the registry, its footprint, and a pose in that costmap's frame.
struct FootprintAt {
  std::shared_ptr<const veer::core::CostmapView> view;
  std::shared_ptr<const veer::core::Footprint> footprint;
  double x{0.0}, y{0.0}, yaw{0.0};
};

/// The footprint of costmap `costmap` at pose `p` of frame `frame`; none without the costmap
/// (or an empty one), its footprint, or a transform from `frame` to the costmap's frame.
inline std::optional<FootprintAt> footprint_at(const veer::TransformBuffer& tf, const std::string& costmap,
                                               const std::string& frame, const veer::nav::Pose2D& p) {
  auto& registry = veer::costmap::CostmapRegistry::instance();
  FootprintAt f;
  f.view = registry.find(costmap);
  f.footprint = registry.find_footprint(costmap);
  if (!f.view || f.view->empty() || !f.footprint) return std::nullopt;
  try {
    const auto t = tf.lookup(f.view->frame_id(), frame, veer::Time{0});
    const Eigen::Vector3d q = t.transform * Eigen::Vector3d(p.x, p.y, 0.0);
    f.x = q.x();
    f.y = q.y();
    f.yaw = p.yaw + veer::yaw_of(t.transform);
    return f;
  } catch (const veer::TransformError&) {
    return std::nullopt;
  }
}

}  // namespace veer_navigator
