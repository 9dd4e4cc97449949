// ROS 2 names: validation, expansion against a node's namespace, remapping, and the DDS
// mangling of rmw_fastrtps (rt/ for topics, rq/ and rr/ for services).
#pragma once

#include <string>
#include <vector>

namespace veer::names {

/// Throws veer::Error naming `what` ("topic", "node name", ...) and the rule it breaks when
/// `name` is not a valid ROS 2 name (relative names and `~` allowed unless `fully_qualified`).
void validate_topic_name(const std::string& name, const std::string& what = "topic name");
/// A node name: letters, digits and underscores, not starting with a digit.
void validate_node_name(const std::string& name);
/// A namespace: empty, "/" or an absolute name.
void validate_namespace(const std::string& ns);

/// "/ns" for "ns", "/" for "" or "/", "/a/b" unchanged; strips a trailing '/'.
std::string normalize_namespace(const std::string& ns);

/// The fully qualified name of a node: "/ns/name" (or "/name").
std::string node_fqn(const std::string& ns, const std::string& name);

/// Expands `name` against the node `node_name` in namespace `ns`: "/abs" stays, "rel" becomes
/// "/ns/rel", "~" and "~/x" become "/ns/node" and "/ns/node/x". Validates the result.
std::string expand(const std::string& name, const std::string& node_name, const std::string& ns);

/// One remapping rule "from:=to"; both sides are expanded for the node before matching.
struct Remap {
  std::string from;
  std::string to;
};
/// Parses "from:=to"; throws veer::Error naming the rule when it is malformed.
Remap parse_remap(const std::string& rule);
/// Applies the first rule whose expanded `from` equals the expanded `fqn`.
std::string remap(const std::string& fqn, const std::vector<Remap>& rules,
                  const std::string& node_name, const std::string& ns);

/// DDS topic names as rmw_fastrtps builds them.
inline std::string topic_to_dds(const std::string& fqn) { return "rt" + fqn; }
inline std::string service_request_to_dds(const std::string& fqn) { return "rq" + fqn + "Request"; }
inline std::string service_reply_to_dds(const std::string& fqn) { return "rr" + fqn + "Reply"; }

/// The ROS topic name of a DDS topic ("rt/chatter" -> "/chatter"), or "" when the DDS topic
/// is not a ROS topic.
std::string dds_to_topic(const std::string& dds_name);
/// The ROS service name of a rq/.../rr/ DDS topic, or "".
std::string dds_to_service(const std::string& dds_name);

/// "geometry_msgs::msg::dds_::Twist_" -> "geometry_msgs/msg/Twist"; other names unchanged.
std::string dds_to_ros_type(const std::string& dds_type);
/// "geometry_msgs/msg/Twist" -> "geometry_msgs::msg::dds_::Twist_".
std::string ros_to_dds_type(const std::string& ros_type);

/// True when some token of the name starts with '_' (hidden as `ros2 topic list` hides it).
bool is_hidden(const std::string& fqn);

}  // namespace veer::names
