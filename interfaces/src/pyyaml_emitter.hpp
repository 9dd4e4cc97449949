// Text of a PythonValue as PyYAML's yaml.dump writes it for `ros2 topic echo`.
#pragma once

#include <string>

#include "python_value.hpp"

namespace veer::introspection {

// Writes a value tree the way rosidl_runtime_py's message_to_yaml does:
// `yaml.dump(value, allow_unicode=True, width=sys.maxsize,
// default_flow_style=flow)` with its own representer for ordered dicts.
// Mappings are in block style, indented by two, with sequences inside them
// not indented; empty collections are "{}" and "[]". The representer leaves
// the style of mappings unset, so flow style only changes sequences: they
// are written on one line, "[a, b]", with everything inside them. The text
// ends with a newline.
class PyYamlEmitter {
 public:
  std::string emit(const PythonValue& root, bool flow);

 private:
  void block_map(const PythonValue& map, int indent, bool first_inline);
  void block_list(const PythonValue& list, int indent, bool first_inline);
  void block_value(const PythonValue& value, int indent, bool in_list);
  void flow_collection(const PythonValue& value, int indent);
  std::string scalar(const PythonValue& value, bool flow, int indent) const;

  bool flow_ = false;
  std::string out_;
};

}  // namespace veer::introspection
