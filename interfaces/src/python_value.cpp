#include "python_value.hpp"

#include "scalar_reader.hpp"
#include "scalar_text.hpp"
#include "type_sizes.hpp"

namespace veer::introspection {
namespace {

// The IDL name Python prints for the element type of a container field.
std::string element_type_name(const FieldDescription& field) {
  switch (field.kind) {
    case FieldKind::Nested:
      return std::string(field.nested_type);
    case FieldKind::Boolean:
      return "boolean";
    case FieldKind::Octet:
      return "octet";
    case FieldKind::Uint8:
      return "uint8";
    case FieldKind::Char:
      return "char";
    case FieldKind::Int8:
      return "int8";
    case FieldKind::Int16:
      return "int16";
    case FieldKind::Uint16:
      return "uint16";
    case FieldKind::Int32:
      return "int32";
    case FieldKind::Uint32:
      return "uint32";
    case FieldKind::Int64:
      return "int64";
    case FieldKind::Uint64:
      return "uint64";
    case FieldKind::Float32:
      return "float";
    case FieldKind::Float64:
      return "double";
    case FieldKind::String:
      return "string";
    case FieldKind::WString:
      return "wstring";
  }
  return "unknown";
}

}  // namespace

PythonValue PythonValue::str(std::string text) {
  PythonValue value;
  value.kind = Kind::Str;
  value.text = std::move(text);
  return value;
}

PythonValue PythonValue::raw(std::string text) {
  PythonValue value;
  value.kind = Kind::Raw;
  value.text = std::move(text);
  return value;
}

PythonValueReader::PythonValueReader(const uint8_t* data, size_t size, const YamlOptions& options)
    : options_(options), reader_(data, size, path_) {}

PythonValue PythonValueReader::read(const TypeDescription& type) { return message(type); }

PythonValue PythonValueReader::message(const TypeDescription& type) {
  PythonValue out;
  // rclpy hides the dummy member of a message without fields.
  const bool empty = is_empty_message(type);
  for (const FieldDescription& description : type.fields) {
    PathScope scope(path_, description.name);
    PythonValue value = field(description);
    if (!empty) {
      out.items.emplace_back(std::string(description.name), std::move(value));
    }
  }
  return out;
}

PythonValue PythonValueReader::field(const FieldDescription& description) {
  if (description.container == ContainerKind::None) {
    return element(description);
  }
  size_t length = description.capacity;
  if (description.container != ContainerKind::Array) {
    length = reader_.read_length(min_element_size(description));
  }
  if (options_.no_arr) {
    skip_elements(description, length);
    return PythonValue::str(abbreviation(description, length));
  }
  PythonValue list;
  list.kind = PythonValue::Kind::List;
  const bool cut = over_limit(length);
  const size_t shown = cut ? static_cast<size_t>(options_.truncate_length) : length;
  list.elements.reserve(shown + (cut ? 1 : 0));
  for (size_t i = 0; i < shown; ++i) {
    PathScope scope(path_, i);
    list.elements.push_back(element(description));
  }
  if (cut) {
    skip_elements(description, length - shown);
    list.elements.push_back(PythonValue::str("..."));
  }
  return list;
}

void PythonValueReader::skip_elements(const FieldDescription& description, size_t count) {
  const size_t size = primitive_size(description.kind);
  if (size != 0) {
    reader_.skip(count, size);
    return;
  }
  for (size_t i = 0; i < count; ++i) {
    PathScope scope(path_, i);
    element(description);
  }
}

PythonValue PythonValueReader::element(const FieldDescription& description) {
  switch (description.kind) {
    case FieldKind::Nested: {
      const TypeDescription* nested = nested_type(description);
      if (nested == nullptr) {
        path_.fail("unknown type " + std::string(description.nested_type));
      }
      return message(*nested);
    }
    case FieldKind::String:
      return text(reader_.read_string());
    case FieldKind::WString:
      return text(utf16_to_utf8(reader_.read_wstring()));
    case FieldKind::Octet:
      return character(reader_.read<uint8_t>(), true);
    case FieldKind::Char:
      return character(reader_.read<uint8_t>(), false);
    default:
      return PythonValue::raw(read_scalar_text(reader_, description.kind));
  }
}

PythonValue PythonValueReader::text(const std::string& value) const {
  if (!options_.no_str && options_.truncate_length < 0) {
    return PythonValue::str(value);
  }
  const std::u32string code_points = utf8_to_code_points(value);
  if (options_.no_str) {
    return PythonValue::str("<string length: <" + std::to_string(code_points.size()) + ">>");
  }
  if (over_limit(code_points.size())) {
    std::string cut;
    for (size_t i = 0; i < static_cast<size_t>(options_.truncate_length); ++i) {
      cut += code_point_to_utf8(code_points[i]);
    }
    return PythonValue::str(cut + "...");
  }
  return PythonValue::str(value);
}

PythonValue PythonValueReader::character(uint32_t code, bool is_bytes) const {
  // rclpy holds a byte as a bytes object of length 1 and a char as a str of
  // length 1; echo prints both as the character with that code, and applies
  // --no-str to the str only.
  const std::string character = code_point_to_utf8(static_cast<char32_t>(code));
  if (!is_bytes) {
    return text(character);
  }
  return PythonValue::str(over_limit(1) ? "..." : character);
}

std::string PythonValueReader::abbreviation(const FieldDescription& description,
                                            size_t length) const {
  const std::string type = element_type_name(description);
  if (description.container == ContainerKind::Array) {
    return "<array type: " + type + "[" + std::to_string(description.capacity) + "]>";
  }
  if (description.container == ContainerKind::BoundedSequence) {
    return "<sequence type: " + type + "[" + std::to_string(description.capacity) +
           "], length: " + std::to_string(length) + ">";
  }
  return "<sequence type: " + type + ", length: " + std::to_string(length) + ">";
}

bool PythonValueReader::over_limit(size_t length) const {
  return options_.truncate_length >= 0 && length > static_cast<size_t>(options_.truncate_length);
}

}  // namespace veer::introspection
