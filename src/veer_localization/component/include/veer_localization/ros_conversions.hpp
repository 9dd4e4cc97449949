// Conversions between the library types and ROS 2 messages, for the components of
// veer_localization and veer_slam (header-only; needs veer_interfaces and veer_runtime).
#pragma once

#include <cmath>
#include <geometry_msgs/msg/pose.hpp>
#include <nav_msgs/msg/occupancy_grid.hpp>
#include <sensor_msgs/msg/laser_scan.hpp>
#include <string>

#include "veer_localization/occupancy_map.hpp"
#include "veer_localization/pose2d.hpp"
#include "veer_runtime/tf_buffer.hpp"
#include "veer_runtime/time.hpp"

namespace veer::localization::ros {

inline Pose2D pose_of(const Eigen::Isometry3d& t) {
  return {t.translation().x(), t.translation().y(), veer::yaw_of(t)};
}

inline Pose2D pose_of(const geometry_msgs::msg::Pose& p) {
  const auto& q = p.orientation();
  const double yaw =
      std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
  return {p.position().x(), p.position().y(), yaw};
}

inline geometry_msgs::msg::Pose to_pose_msg(const Pose2D& p) {
  geometry_msgs::msg::Pose m;
  m.position().x(p.x);
  m.position().y(p.y);
  m.position().z(0.0);
  m.orientation().z(std::sin(0.5 * p.theta));
  m.orientation().w(std::cos(0.5 * p.theta));
  return m;
}

/// `parent`_from_`child` = `p` at `stamp`.
inline veer::StampedTransform to_transform(const std::string& parent, const std::string& child,
                                           const Pose2D& p, veer::Time stamp) {
  veer::StampedTransform t;
  t.stamp = stamp;
  t.parent_frame = parent;
  t.child_frame = child;
  t.transform = Eigen::Translation3d(p.x, p.y, 0.0) *
                Eigen::AngleAxisd(p.theta, Eigen::Vector3d::UnitZ());
  return t;
}

inline veer::Time stamp_of(const sensor_msgs::msg::LaserScan& m) {
  return veer::Time::from_msg(m.header().stamp().sec(), m.header().stamp().nanosec());
}

inline nav_msgs::msg::OccupancyGrid to_grid_msg(const OccupancyMap& map, veer::Time stamp,
                                                const std::string& frame) {
  nav_msgs::msg::OccupancyGrid msg;
  veer::set_header(msg.header(), stamp, frame);
  msg.info().map_load_time(msg.header().stamp());
  msg.info().resolution(static_cast<float>(map.resolution));
  msg.info().width(static_cast<uint32_t>(map.width));
  msg.info().height(static_cast<uint32_t>(map.height));
  msg.info().origin(to_pose_msg(map.origin));
  msg.data(map.data);
  return msg;
}

inline OccupancyMap from_grid_msg(const nav_msgs::msg::OccupancyGrid& msg) {
  OccupancyMap map;
  map.resolution = msg.info().resolution();
  map.width = static_cast<int>(msg.info().width());
  map.height = static_cast<int>(msg.info().height());
  map.origin = pose_of(msg.info().origin());
  map.data = msg.data();
  return map;
}

}  // namespace veer::localization::ros
