// CDR deserialization through the fastddsgen type support (what a Subscription<T> does with a
// sample from another process) of the types the components and tools subscribe to. Input:
// "pkg/msg/Name\n" then the sample. A sample that deserializes is serialized again and must
// deserialize once more.
#include <cstdlib>
#include <map>
#include <functional>

#include <builtin_interfaces/msg/time.hpp>
#include <geometry_msgs/msg/pose_stamped.hpp>
#include <geometry_msgs/msg/pose_with_covariance_stamped.hpp>
#include <geometry_msgs/msg/twist.hpp>
#include <nav_msgs/msg/occupancy_grid.hpp>
#include <nav_msgs/msg/odometry.hpp>
#include <nav_msgs/msg/path.hpp>
#include <rcl_interfaces/msg/log.hpp>
#include <rcl_interfaces/msg/parameter_event.hpp>
#include <rosgraph_msgs/msg/clock.hpp>
#include <sensor_msgs/msg/laser_scan.hpp>
#include <std_msgs/msg/empty.hpp>
#include <tf2_msgs/msg/tf_message.hpp>
#include <veer_msgs/msg/dwa_diagnostics.hpp>
#include <veer_msgs/msg/navigation_status.hpp>
#include <veer_msgs/msg/planner_status.hpp>
#include <visualization_msgs/msg/marker_array.hpp>

#include "fuzz_common.hpp"
#include "veer_runtime/detail/typed.hpp"

namespace {

template <class T>
void round_trip(const uint8_t* body, size_t size) {
  const std::vector<uint8_t> bytes(body, body + size);
  T msg;
  if (!veer::detail::deserialize(bytes, msg)) return;
  const std::vector<uint8_t> again = veer::detail::serialize(msg);
  T back;
  if (!veer::detail::deserialize(again, back)) std::abort();  // what we wrote must read back
}

using Fn = void (*)(const uint8_t*, size_t);

template <class T>
std::pair<std::string, Fn> entry() {
  return {veer::MessageTraits<T>::ros_name, &round_trip<T>};
}

const std::map<std::string, Fn>& table() {
  static const std::map<std::string, Fn> t = {
      entry<geometry_msgs::msg::Twist>(),
      entry<geometry_msgs::msg::PoseStamped>(),
      entry<geometry_msgs::msg::PoseWithCovarianceStamped>(),
      entry<nav_msgs::msg::Odometry>(),
      entry<nav_msgs::msg::OccupancyGrid>(),
      entry<nav_msgs::msg::Path>(),
      entry<sensor_msgs::msg::LaserScan>(),
      entry<std_msgs::msg::Empty>(),
      entry<tf2_msgs::msg::TFMessage>(),
      entry<rosgraph_msgs::msg::Clock>(),
      entry<rcl_interfaces::msg::Log>(),
      entry<rcl_interfaces::msg::ParameterEvent>(),
      entry<veer_msgs::msg::NavigationStatus>(),
      entry<veer_msgs::msg::PlannerStatus>(),
      entry<veer_msgs::msg::DwaDiagnostics>(),
      entry<visualization_msgs::msg::MarkerArray>(),
  };
  return t;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string name;
  const uint8_t* body = nullptr;
  size_t body_size = 0;
  if (!veer_fuzz::split_type_name(data, size, name, body, body_size)) return 0;
  const auto it = table().find(name);
  if (it == table().end()) return 0;
  it->second(body, body_size);
  return 0;
}
