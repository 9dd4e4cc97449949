// The interface definitions (.msg and .srv text) the build found in veer_interfaces, and the
// ros2msg schema of a message type as foxglove_bridge and rosbag2 send it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace veer_bridge {

struct InterfaceDefinition {
  // "geometry_msgs/msg/PoseStamped" or "rcl_interfaces/srv/GetParameters".
  std::string_view name;
  // The file's text, unchanged.
  std::string_view text;
};

// Every .msg and .srv file of veer_interfaces, sorted by name (generated at build time).
const std::vector<InterfaceDefinition>& interface_definitions();

// The text of one definition by "pkg/msg/Name" (or "pkg/srv/Name"); nullptr when unknown.
const std::string_view* find_definition(std::string_view name);

// The ros2msg schema of message type `ros_type` ("sensor_msgs/msg/LaserScan"): its .msg text,
// then the text of each type it uses (directly or not), once each, in the order first met,
// each after a line of 80 '=' and a line "MSG: pkg/Name". Throws std::invalid_argument naming
// the type when it, or a type it uses, has no definition.
std::string ros2msg_schema(const std::string& ros_type);

}  // namespace veer_bridge
