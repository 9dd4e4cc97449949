#include "message_encoder.hpp"

#include <limits>

#include "scalar_text.hpp"
#include "type_sizes.hpp"

namespace veer::introspection {
namespace {

// A short description of a YAML value for error messages.
std::string describe(const YAML::Node& value) {
  switch (value.Type()) {
    case YAML::NodeType::Scalar:
      return "'" + value.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Map:
      return "a map";
    default:
      return "null";
  }
}

// The YAML value of a default given as literal text: a scalar for single
// values; for containers the Python tuple or list text "(1, 2)" read as a
// YAML sequence.
YAML::Node default_node(const FieldDescription& field) {
  const std::string text(field.default_value);
  if (field.container == ContainerKind::None) {
    return YAML::Node(text);
  }
  std::string list = text;
  if (!list.empty() && list.front() == '(' && list.back() == ')') {
    list = "[" + list.substr(1, list.size() - 2) + "]";
  }
  return YAML::Load(list);
}

}  // namespace

std::vector<uint8_t> MessageEncoder::encode(const TypeDescription& type, const YAML::Node& values) {
  message(type, values);
  return writer_.take();
}

void MessageEncoder::message(const TypeDescription& type, const YAML::Node& values) {
  const bool given = values.IsDefined() && !values.IsNull();
  if (given && !values.IsMap()) {
    wrong_value("a map of the fields of " + std::string(type.ros_name), values);
  }
  if (given) {
    // Reject unknown fields before writing anything.
    for (const auto& item : values) {
      const std::string key = item.first.Scalar();
      bool known = false;
      for (const FieldDescription& field : type.fields) {
        known = known || field.name == key;
      }
      if (!known) {
        PathScope scope(path_, key);
        path_.fail("unknown field of " + std::string(type.ros_name));
      }
    }
  }
  for (const FieldDescription& description : type.fields) {
    PathScope scope(path_, description.name);
    // A default-constructed YAML::Node is null, not undefined: only a value
    // found in the map counts as given.
    const YAML::Node value = given ? values[std::string(description.name)] : YAML::Node();
    if (given && value.IsDefined()) {
      field(description, value);
    } else {
      default_field(description);
    }
  }
}

void MessageEncoder::field(const FieldDescription& description, const YAML::Node& value) {
  if (description.container == ContainerKind::None) {
    element(description, value);
    return;
  }
  if (!value.IsSequence()) {
    wrong_value("a sequence", value);
  }
  const size_t count = value.size();
  if (description.container == ContainerKind::Array && count != description.capacity) {
    path_.fail("expected " + std::to_string(description.capacity) + " elements, got " +
               std::to_string(count));
  }
  if (description.container == ContainerKind::BoundedSequence && count > description.capacity) {
    path_.fail(std::to_string(count) + " elements exceed the bound of " +
               std::to_string(description.capacity));
  }
  if (description.container != ContainerKind::Array) {
    writer_.write(static_cast<uint32_t>(count));
  }
  for (size_t i = 0; i < count; ++i) {
    PathScope scope(path_, i);
    element(description, value[i]);
  }
}

void MessageEncoder::default_field(const FieldDescription& description) {
  if (!description.default_value.empty()) {
    field(description, default_node(description));
    return;
  }
  switch (description.container) {
    case ContainerKind::None:
      zero_element(description);
      break;
    case ContainerKind::Array:
      for (uint32_t i = 0; i < description.capacity; ++i) {
        zero_element(description);
      }
      break;
    case ContainerKind::BoundedSequence:
    case ContainerKind::UnboundedSequence:
      writer_.write(uint32_t{0});
      break;
  }
}

void MessageEncoder::zero_element(const FieldDescription& description) {
  switch (description.kind) {
    case FieldKind::Nested:
      message(nested(description), YAML::Node());
      return;
    case FieldKind::String:
      writer_.write_string("");
      return;
    case FieldKind::WString:
      writer_.write_wstring(u"");
      return;
    default:
      break;
  }
  // Every other kind is a primitive whose zero is all zero bytes.
  switch (primitive_size(description.kind)) {
    case 1:
      writer_.write(uint8_t{0});
      break;
    case 2:
      writer_.write(uint16_t{0});
      break;
    case 4:
      writer_.write(uint32_t{0});
      break;
    default:
      writer_.write(uint64_t{0});
      break;
  }
}

void MessageEncoder::element(const FieldDescription& description, const YAML::Node& value) {
  switch (description.kind) {
    case FieldKind::Nested:
      message(nested(description), value);
      return;
    case FieldKind::Boolean:
      boolean(value);
      return;
    case FieldKind::Octet:
    case FieldKind::Char:
      character(value);
      return;
    case FieldKind::Uint8:
      integer<uint8_t>(value, "uint8");
      return;
    case FieldKind::Int8:
      integer<int8_t>(value, "int8");
      return;
    case FieldKind::Int16:
      integer<int16_t>(value, "int16");
      return;
    case FieldKind::Uint16:
      integer<uint16_t>(value, "uint16");
      return;
    case FieldKind::Int32:
      integer<int32_t>(value, "int32");
      return;
    case FieldKind::Uint32:
      integer<uint32_t>(value, "uint32");
      return;
    case FieldKind::Int64:
      integer<int64_t>(value, "int64");
      return;
    case FieldKind::Uint64:
      integer<uint64_t>(value, "uint64");
      return;
    case FieldKind::Float32:
    case FieldKind::Float64:
      floating(description, value);
      return;
    case FieldKind::String:
    case FieldKind::WString:
      string(description, value);
      return;
  }
}

template <class T>
void MessageEncoder::integer(const YAML::Node& value, const char* type_name) {
  const auto parsed = value.IsScalar() ? parse_integer(value.Scalar()) : std::nullopt;
  if (!parsed) {
    wrong_value(std::string("an integer (") + type_name + ")", value);
  }
  const uint64_t max = static_cast<uint64_t>(std::numeric_limits<T>::max());
  // The magnitude of the most negative value, -(min + 1) + 1 to avoid overflow.
  const uint64_t min_magnitude =
      std::numeric_limits<T>::is_signed
          ? static_cast<uint64_t>(-(std::numeric_limits<T>::min() + 1)) + 1
          : 0;
  const bool in_range =
      parsed->negative ? parsed->magnitude <= min_magnitude : parsed->magnitude <= max;
  if (!in_range) {
    path_.fail(value.Scalar() + " is out of range for " + type_name);
  }
  if (parsed->negative) {
    writer_.write(static_cast<T>(-static_cast<int64_t>(parsed->magnitude - 1) - 1));
  } else {
    writer_.write(static_cast<T>(parsed->magnitude));
  }
}

void MessageEncoder::floating(const FieldDescription& description, const YAML::Node& value) {
  const auto parsed = value.IsScalar() ? parse_float(value.Scalar()) : std::nullopt;
  if (!parsed) {
    wrong_value("a number", value);
  }
  if (description.kind == FieldKind::Float32) {
    writer_.write(static_cast<float>(*parsed));
  } else {
    writer_.write(*parsed);
  }
}

void MessageEncoder::boolean(const YAML::Node& value) {
  std::optional<bool> parsed;
  if (value.IsScalar()) {
    parsed = parse_bool(value.Scalar());
    if (!parsed && (value.Scalar() == "0" || value.Scalar() == "1")) {
      parsed = value.Scalar() == "1";
    }
  }
  if (!parsed) {
    wrong_value("a boolean", value);
  }
  writer_.write(static_cast<uint8_t>(*parsed ? 1 : 0));
}

void MessageEncoder::character(const YAML::Node& value) {
  // A byte is given as its value 0 to 255 or as a one-character string.
  if (value.IsScalar()) {
    const auto parsed = parse_integer(value.Scalar());
    if (parsed && !parsed->negative && parsed->magnitude <= 255) {
      writer_.write(static_cast<uint8_t>(parsed->magnitude));
      return;
    }
    if (parsed) {
      path_.fail(value.Scalar() + " is out of range for a byte");
    }
    const std::u32string code_points = utf8_to_code_points(value.Scalar());
    if (code_points.size() == 1 && code_points[0] <= 255) {
      writer_.write(static_cast<uint8_t>(code_points[0]));
      return;
    }
  }
  wrong_value("a byte (0 to 255 or one character)", value);
}

void MessageEncoder::string(const FieldDescription& description, const YAML::Node& value) {
  if (!value.IsScalar()) {
    wrong_value("a string", value);
  }
  const std::string& text = value.Scalar();
  if (description.kind == FieldKind::WString) {
    const std::u16string units = utf8_to_utf16(text);
    if (description.string_capacity != 0 && units.size() > description.string_capacity) {
      path_.fail("wstring of " + std::to_string(units.size()) +
                 " characters is longer than its bound " +
                 std::to_string(description.string_capacity));
    }
    writer_.write_wstring(units);
    return;
  }
  if (description.string_capacity != 0 && text.size() > description.string_capacity) {
    path_.fail("string of " + std::to_string(text.size()) + " bytes is longer than its bound " +
               std::to_string(description.string_capacity));
  }
  writer_.write_string(text);
}

const TypeDescription& MessageEncoder::nested(const FieldDescription& description) {
  const TypeDescription* type = nested_type(description);
  if (type == nullptr) {
    path_.fail("unknown type " + std::string(description.nested_type));
  }
  return *type;
}

void MessageEncoder::wrong_value(const std::string& expected, const YAML::Node& value) {
  path_.fail("expected " + expected + ", got " + describe(value));
}

}  // namespace veer::introspection
