// The components each handler harness loads and the input topics it feeds; shared with the
// seed generator. One of VEER_FUZZ_COSTMAP, VEER_FUZZ_DWA, VEER_FUZZ_AMCL, VEER_FUZZ_NAVIGATOR
// picks the set (the seed generator names the set explicitly).
#pragma once

#include <cstdlib>
#include <string>
#include <vector>

namespace veer_fuzz {

struct HandlerComponent {
  std::string package;
  std::string plugin;
  std::string name;
  std::vector<std::string> parameters;
};

struct HandlerTopic {
  std::string topic;
  std::string type;
};

struct HandlerSet {
  std::string harness;
  std::vector<HandlerComponent> components;
  std::vector<HandlerTopic> topics;
};

inline const std::vector<HandlerSet>& handler_sets() {
  static const std::vector<HandlerSet> sets = {
      {"costmap",
       {{"veer_costmap", "veer_costmap::Costmap", "local_costmap", {}}},
       {{"/scan", "sensor_msgs/msg/LaserScan"},
        {"/map", "nav_msgs/msg/OccupancyGrid"},
        {"/local_costmap/clear", "std_msgs/msg/Empty"},
        {"/tf", "tf2_msgs/msg/TFMessage"},
        {"/tf_static", "tf2_msgs/msg/TFMessage"}}},
      {"dwa",
       {{"veer_costmap", "veer_costmap::Costmap", "local_costmap", {}},
        {"veer_dwa", "veer_dwa::DwaController", "dwa_controller", {}}},
       {{"/odom", "nav_msgs/msg/Odometry"},
        {"/scan", "sensor_msgs/msg/LaserScan"},
        {"/map", "nav_msgs/msg/OccupancyGrid"},
        {"/plan", "nav_msgs/msg/Path"},
        {"/goal_pose", "geometry_msgs/msg/PoseStamped"},
        {"/tf", "tf2_msgs/msg/TFMessage"}}},
      {"amcl",
       {{"veer_localization", "veer_localization::Amcl", "amcl", {}}},
       {{"/map", "nav_msgs/msg/OccupancyGrid"},
        {"/scan", "sensor_msgs/msg/LaserScan"},
        {"/initialpose", "geometry_msgs/msg/PoseWithCovarianceStamped"},
        {"/global_localization", "std_msgs/msg/Empty"},
        {"/tf", "tf2_msgs/msg/TFMessage"}}},
      {"navigator",
       {{"veer_navigator", "veer_navigator::Navigator", "navigator", {}}},
       {{"/goal_pose", "geometry_msgs/msg/PoseStamped"},
        {"/navigation/cancel", "std_msgs/msg/Empty"},
        {"/plan", "nav_msgs/msg/Path"},
        {"/planner/status", "veer_msgs/msg/PlannerStatus"},
        {"/dwa/diagnostics", "veer_msgs/msg/DwaDiagnostics"},
        {"/tf", "tf2_msgs/msg/TFMessage"}}},
  };
  return sets;
}

#if defined(VEER_FUZZ_HANDLER_SET)
inline const HandlerSet& handler_set() {
  for (const auto& s : handler_sets())
    if (s.harness == VEER_FUZZ_HANDLER_SET) return s;
  std::abort();
}
inline const std::vector<HandlerComponent>& handler_components() { return handler_set().components; }
inline const std::vector<HandlerTopic>& handler_topics() { return handler_set().topics; }
#endif

}  // namespace veer_fuzz
