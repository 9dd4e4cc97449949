#include "scalar_reader.hpp"

#include "scalar_text.hpp"

namespace veer::introspection {

std::string read_scalar_text(CdrReader& reader, FieldKind kind) {
  switch (kind) {
    case FieldKind::Boolean:
      return reader.read_bool() ? "true" : "false";
    case FieldKind::Octet:
    case FieldKind::Uint8:
    case FieldKind::Char:
      return std::to_string(reader.read<uint8_t>());
    case FieldKind::Int8:
      return std::to_string(reader.read<int8_t>());
    case FieldKind::Int16:
      return std::to_string(reader.read<int16_t>());
    case FieldKind::Uint16:
      return std::to_string(reader.read<uint16_t>());
    case FieldKind::Int32:
      return std::to_string(reader.read<int32_t>());
    case FieldKind::Uint32:
      return std::to_string(reader.read<uint32_t>());
    case FieldKind::Int64:
      return std::to_string(reader.read<int64_t>());
    case FieldKind::Uint64:
      return std::to_string(reader.read<uint64_t>());
    case FieldKind::Float32:
      return format_float(static_cast<double>(reader.read<float>()));
    case FieldKind::Float64:
      return format_float(reader.read<double>());
    case FieldKind::Nested:
    case FieldKind::String:
    case FieldKind::WString:
      break;
  }
  return "";
}

}  // namespace veer::introspection
