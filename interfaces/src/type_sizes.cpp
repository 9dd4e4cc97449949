#include "type_sizes.hpp"

#include <algorithm>
#include <mutex>
#include <unordered_map>

namespace veer::introspection {

size_t primitive_size(FieldKind kind) {
  switch (kind) {
    case FieldKind::Boolean:
    case FieldKind::Octet:
    case FieldKind::Uint8:
    case FieldKind::Char:
    case FieldKind::Int8:
      return 1;
    case FieldKind::Int16:
    case FieldKind::Uint16:
      return 2;
    case FieldKind::Int32:
    case FieldKind::Uint32:
    case FieldKind::Float32:
      return 4;
    case FieldKind::Int64:
    case FieldKind::Uint64:
    case FieldKind::Float64:
      return 8;
    case FieldKind::Nested:
    case FieldKind::String:
    case FieldKind::WString:
      return 0;
  }
  return 0;
}

const TypeDescription* nested_type(const FieldDescription& field) {
  return field.kind == FieldKind::Nested ? find_type(field.nested_type) : nullptr;
}

size_t min_element_size(const FieldDescription& field) {
  if (field.kind == FieldKind::String || field.kind == FieldKind::WString) {
    return 4;  // The length, even of an empty string.
  }
  if (field.kind == FieldKind::Nested) {
    const TypeDescription* nested = nested_type(field);
    return nested == nullptr ? 1 : min_serialized_size(*nested);
  }
  return primitive_size(field.kind);
}

size_t min_serialized_size(const TypeDescription& type) {
  static std::mutex mutex;
  static std::unordered_map<const TypeDescription*, size_t> cache;
  {
    std::lock_guard<std::mutex> lock(mutex);
    const auto found = cache.find(&type);
    if (found != cache.end()) {
      return found->second;
    }
  }
  size_t total = 0;
  for (const FieldDescription& field : type.fields) {
    switch (field.container) {
      case ContainerKind::None:
        total += min_element_size(field);
        break;
      case ContainerKind::Array:
        total += static_cast<size_t>(field.capacity) * min_element_size(field);
        break;
      case ContainerKind::BoundedSequence:
      case ContainerKind::UnboundedSequence:
        total += 4;  // The element count.
        break;
    }
  }
  total = std::max<size_t>(total, 1);
  std::lock_guard<std::mutex> lock(mutex);
  cache.emplace(&type, total);
  return total;
}

}  // namespace veer::introspection
