#include "pyyaml_emitter.hpp"

#include "yaml_scalar_style.hpp"

namespace veer::introspection {
namespace {

bool is_collection(const PythonValue& value) {
  return value.kind == PythonValue::Kind::Map || value.kind == PythonValue::Kind::List;
}

bool is_empty_collection(const PythonValue& value) {
  return (value.kind == PythonValue::Kind::Map && value.items.empty()) ||
         (value.kind == PythonValue::Kind::List && value.elements.empty());
}

}  // namespace

std::string PyYamlEmitter::emit(const PythonValue& root, bool flow) {
  flow_ = flow;
  out_.clear();
  if (!is_collection(root)) {
    out_ += scalar(root, false, 0) + "\n";
  } else if (is_empty_collection(root)) {
    out_ += root.kind == PythonValue::Kind::Map ? "{}\n" : "[]\n";
  } else if (root.kind == PythonValue::Kind::List && flow_) {
    flow_collection(root, 0);
    out_ += "\n";
  } else if (root.kind == PythonValue::Kind::Map) {
    block_map(root, 0, false);
  } else {
    block_list(root, 0, false);
  }
  return out_;
}

void PyYamlEmitter::block_map(const PythonValue& map, int indent, bool first_inline) {
  bool first = true;
  for (const auto& [key, value] : map.items) {
    if (!(first && first_inline)) {
      out_ += std::string(static_cast<size_t>(indent), ' ');
    }
    first = false;
    out_ += key + ":";
    block_value(value, indent, false);
  }
}

void PyYamlEmitter::block_list(const PythonValue& list, int indent, bool first_inline) {
  bool first = true;
  for (const PythonValue& element : list.elements) {
    if (!(first && first_inline)) {
      out_ += std::string(static_cast<size_t>(indent), ' ');
    }
    first = false;
    out_ += "-";
    block_value(element, indent, true);
  }
}

// Writes what follows "key:" or "-": the value and its line break. indent is
// the column of the key or dash.
void PyYamlEmitter::block_value(const PythonValue& value, int indent, bool in_list) {
  if (!is_collection(value) || is_empty_collection(value)) {
    out_ += " ";
    if (is_collection(value)) {
      out_ += value.kind == PythonValue::Kind::Map ? "{}" : "[]";
    } else {
      out_ += scalar(value, false, indent + 2);
    }
    out_ += '\n';
    return;
  }
  if (value.kind == PythonValue::Kind::List && flow_) {
    out_ += " ";
    flow_collection(value, indent);
    out_ += '\n';
    return;
  }
  if (in_list) {
    // A collection in a sequence item starts on the dash line.
    out_ += " ";
    if (value.kind == PythonValue::Kind::Map) {
      block_map(value, indent + 2, true);
    } else {
      block_list(value, indent + 2, true);
    }
    return;
  }
  out_ += '\n';
  if (value.kind == PythonValue::Kind::Map) {
    block_map(value, indent + 2, false);
  } else {
    // A sequence that is a mapping value is not indented.
    block_list(value, indent, false);
  }
}

// Writes "{...}" or "[...]" on one line. indent is the indentation PyYAML
// holds outside the collection: it adds two for the collection and two more
// for a scalar inside it, which matters only for multi-line quoted strings.
void PyYamlEmitter::flow_collection(const PythonValue& value, int indent) {
  const auto write = [this, indent](const PythonValue& child) {
    if (is_collection(child)) {
      flow_collection(child, indent + 2);
    } else {
      out_ += scalar(child, true, indent + 4);
    }
  };
  if (value.kind == PythonValue::Kind::Map) {
    out_ += "{";
    bool first = true;
    for (const auto& [key, item] : value.items) {
      out_ += first ? "" : ", ";
      first = false;
      out_ += key + ": ";
      write(item);
    }
    out_ += "}";
    return;
  }
  out_ += "[";
  bool first = true;
  for (const PythonValue& element : value.elements) {
    out_ += first ? "" : ", ";
    first = false;
    write(element);
  }
  out_ += "]";
}

std::string PyYamlEmitter::scalar(const PythonValue& value, bool flow, int indent) const {
  if (value.kind == PythonValue::Kind::Raw) {
    return value.text;
  }
  return format_string_scalar(value.text, flow, indent);
}

}  // namespace veer::introspection
