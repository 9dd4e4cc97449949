// Run-time descriptions of every interface type built into veer_interfaces.
//
// The table is generated from the .idl files: each type lists its fields in
// wire order, its constants, the @default values and its RIHS01 type hash.
// The generic codec of dynamic_message.hpp, and tools such as
// `veer topic echo`, work from these descriptions alone.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace veer::introspection {

// The element type of a field. Char is the IDL char; a .msg `char` is Uint8
// and a .msg `byte` is Octet, as rosidl_adapter maps them.
enum class FieldKind {
  Nested,
  Boolean,
  Octet,
  Uint8,
  Char,
  Int8,
  Int16,
  Uint16,
  Int32,
  Uint32,
  Int64,
  Uint64,
  Float32,
  Float64,
  String,
  WString,
};

// How the elements of a field are held: one value, a fixed array of
// `capacity` values, a sequence of at most `capacity` values, or a sequence of
// any length.
enum class ContainerKind { None, Array, BoundedSequence, UnboundedSequence };

struct FieldDescription {
  std::string_view name;
  FieldKind kind;
  ContainerKind container;
  // The array size or the sequence bound, else 0.
  uint32_t capacity;
  // The bound of a bounded string or wstring, else 0.
  uint32_t string_capacity;
  // "pkg/msg/Name" when kind is Nested, else "".
  std::string_view nested_type;
  // The @default value as literal text ("1.0", "true", "abc"), or "" when
  // the field has none.
  std::string_view default_value;
};

struct ConstantDescription {
  std::string_view name;
  FieldKind kind;
  // The value as literal text, e.g. "10" or "0.5".
  std::string_view value;
};

struct TypeDescription {
  // "geometry_msgs/msg/Twist", or "rcl_interfaces/srv/GetParameters_Request".
  std::string_view ros_name;
  // "geometry_msgs::msg::dds_::Twist_", the name used in DDS discovery.
  std::string_view dds_name;
  // "RIHS01_" and 64 lowercase hex digits.
  std::string_view type_hash;
  std::vector<FieldDescription> fields;
  std::vector<ConstantDescription> constants;
};

// Finds a type by "pkg/msg/Name", "pkg/Name" or its DDS name; nullptr if unknown.
const TypeDescription* find_type(std::string_view name);

// Every type, sorted by ROS name.
const std::vector<const TypeDescription*>& all_types();

// The name rosidl gives the only member of a message that has no fields
// (std_msgs/msg/Empty). It is on the wire but hidden from YAML, as in ROS 2.
inline constexpr std::string_view kEmptyStructureMember = "structure_needs_at_least_one_member";

// Whether a type is such an empty message.
bool is_empty_message(const TypeDescription& type);

}  // namespace veer::introspection
