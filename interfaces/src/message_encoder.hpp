// Encoding of YAML field values into an XCDR1 sample, driven by a type description.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "cdr_writer.hpp"
#include "field_path.hpp"
#include "veer_interfaces/type_registry.hpp"

namespace veer::introspection {

// Writes one sample from a map of field values as `ros2 topic pub` takes
// them; a missing field gets its @default value or zero, and every value is
// checked against the type of its field.
class MessageEncoder {
 public:
  std::vector<uint8_t> encode(const TypeDescription& type, const YAML::Node& values);

 private:
  void message(const TypeDescription& type, const YAML::Node& values);
  void field(const FieldDescription& field, const YAML::Node& value);
  void default_field(const FieldDescription& field);
  void element(const FieldDescription& field, const YAML::Node& value);
  void zero_element(const FieldDescription& field);

  template <class T>
  void integer(const YAML::Node& value, const char* type_name);
  void floating(const FieldDescription& field, const YAML::Node& value);
  void boolean(const YAML::Node& value);
  void character(const YAML::Node& value);
  void string(const FieldDescription& field, const YAML::Node& value);

  const TypeDescription& nested(const FieldDescription& field);
  [[noreturn]] void wrong_value(const std::string& expected, const YAML::Node& value);

  FieldPath path_;
  CdrWriter writer_;
};

}  // namespace veer::introspection
