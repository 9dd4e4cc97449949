// Lower bounds of serialized sizes, used to reject impossible sequence lengths.
#pragma once

#include <cstddef>

#include "veer_interfaces/type_registry.hpp"

namespace veer::introspection {

// The size in bytes of one primitive of the given kind; 0 for Nested,
// String and WString.
size_t primitive_size(FieldKind kind);

// The fewest bytes one element of the field can take on the wire, at least 1.
size_t min_element_size(const FieldDescription& field);

// The fewest bytes a sample of the type can take on the wire, at least 1.
size_t min_serialized_size(const TypeDescription& type);

// The nested type of a field, or nullptr when it is not in the registry.
const TypeDescription* nested_type(const FieldDescription& field);

}  // namespace veer::introspection
