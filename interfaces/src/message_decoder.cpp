#include "message_decoder.hpp"

#include <string>

#include "scalar_reader.hpp"
#include "scalar_text.hpp"
#include "type_sizes.hpp"

namespace veer::introspection {

MessageDecoder::MessageDecoder(const uint8_t* data, size_t size) : reader_(data, size, path_) {}

YAML::Node MessageDecoder::decode(const TypeDescription& type) { return message(type); }

YAML::Node MessageDecoder::message(const TypeDescription& type) {
  YAML::Node node(YAML::NodeType::Map);
  const bool empty = is_empty_message(type);
  for (const FieldDescription& description : type.fields) {
    PathScope scope(path_, description.name);
    YAML::Node value = field(description);
    if (!empty) {
      node[std::string(description.name)] = value;
    }
  }
  return node;
}

YAML::Node MessageDecoder::field(const FieldDescription& description) {
  if (description.container == ContainerKind::None) {
    return element(description);
  }
  uint32_t count = description.capacity;
  if (description.container != ContainerKind::Array) {
    count = reader_.read_length(min_element_size(description));
  }
  YAML::Node list(YAML::NodeType::Sequence);
  for (uint32_t i = 0; i < count; ++i) {
    PathScope scope(path_, i);
    list.push_back(element(description));
  }
  return list;
}

YAML::Node MessageDecoder::element(const FieldDescription& description) {
  switch (description.kind) {
    case FieldKind::Nested: {
      const TypeDescription* nested = nested_type(description);
      if (nested == nullptr) {
        path_.fail("unknown type " + std::string(description.nested_type));
      }
      return message(*nested);
    }
    case FieldKind::String:
      return YAML::Node(reader_.read_string());
    case FieldKind::WString:
      return YAML::Node(utf16_to_utf8(reader_.read_wstring()));
    default:
      return YAML::Node(read_scalar_text(reader_, description.kind));
  }
}

}  // namespace veer::introspection
