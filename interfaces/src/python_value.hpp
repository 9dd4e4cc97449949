// A message as the Python objects `ros2 topic echo` hands to PyYAML.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "cdr_reader.hpp"
#include "field_path.hpp"
#include "veer_interfaces/dynamic_message.hpp"

namespace veer::introspection {

// An ordered dict, a list, a str, or a number or boolean already in its
// PyYAML text (Raw): what rosidl_runtime_py's message_to_ordereddict makes of
// a message, with --no-arr, --no-str and --truncate-length applied.
struct PythonValue {
  enum class Kind { Map, List, Str, Raw };

  Kind kind = Kind::Map;
  std::string text;
  std::vector<std::pair<std::string, PythonValue>> items;
  std::vector<PythonValue> elements;

  static PythonValue str(std::string text);
  static PythonValue raw(std::string text);
};

// Reads one sample straight into its Python view. Elements that the options
// hide (--no-arr, past --truncate-length) are checked and skipped, not kept,
// so a large map or scan prints without holding every cell twice.
class PythonValueReader {
 public:
  PythonValueReader(const uint8_t* data, size_t size, const YamlOptions& options);

  PythonValue read(const TypeDescription& type);

 private:
  PythonValue message(const TypeDescription& type);
  PythonValue field(const FieldDescription& field);
  PythonValue element(const FieldDescription& field);
  void skip_elements(const FieldDescription& field, size_t count);
  PythonValue text(const std::string& value) const;
  PythonValue character(uint32_t code, bool is_bytes) const;
  std::string abbreviation(const FieldDescription& field, size_t length) const;
  bool over_limit(size_t length) const;

  YamlOptions options_;
  FieldPath path_;
  CdrReader reader_;
};

}  // namespace veer::introspection
