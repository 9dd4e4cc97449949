#include "veer_bridge/definitions.hpp"

#include <algorithm>
#include <functional>
#include <set>
#include <stdexcept>
#include <veer_interfaces/type_registry.hpp>

namespace veer_bridge {

const std::string_view* find_definition(std::string_view name) {
  const auto& all = interface_definitions();
  auto it =
      std::lower_bound(all.begin(), all.end(), name,
                       [](const InterfaceDefinition& d, std::string_view n) { return d.name < n; });
  if (it == all.end() || it->name != name) return nullptr;
  return &it->text;
}

namespace {

// "geometry_msgs/msg/Pose" -> "geometry_msgs/Pose", as the MSG: lines name types.
std::string short_name(std::string_view ros_name) {
  const auto first = ros_name.find('/');
  const auto last = ros_name.rfind('/');
  if (first == std::string_view::npos || first == last) return std::string(ros_name);
  return std::string(ros_name.substr(0, first)) + std::string(ros_name.substr(last));
}

}  // namespace

std::string ros2msg_schema(const std::string& ros_type) {
  namespace in = veer::introspection;
  const in::TypeDescription* root = in::find_type(ros_type);
  if (root == nullptr) throw std::invalid_argument("unknown message type '" + ros_type + "'");
  const std::string_view* root_text = find_definition(root->ros_name);
  if (root_text == nullptr) {
    throw std::invalid_argument("no .msg definition of '" + std::string(root->ros_name) + "'");
  }
  std::string schema(*root_text);
  std::set<std::string_view> seen{root->ros_name};
  std::function<void(const in::TypeDescription&)> add_dependencies =
      [&](const in::TypeDescription& type) {
        for (const auto& field : type.fields) {
          if (field.kind != in::FieldKind::Nested || !seen.insert(field.nested_type).second)
            continue;
          const in::TypeDescription* nested = in::find_type(field.nested_type);
          const std::string_view* text = find_definition(field.nested_type);
          if (nested == nullptr || text == nullptr) {
            throw std::invalid_argument("no .msg definition of '" + std::string(field.nested_type) +
                                        "' (used by '" + ros_type + "')");
          }
          if (!schema.empty() && schema.back() != '\n') schema += '\n';
          schema += std::string(80, '=') + "\nMSG: " + short_name(nested->ros_name) + "\n";
          schema += *text;
          add_dependencies(*nested);
        }
      };
  add_dependencies(*root);
  return schema;
}

}  // namespace veer_bridge
