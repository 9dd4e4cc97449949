// Reading of one primitive as the text Python prints for it.
#pragma once

#include <string>

#include "cdr_reader.hpp"
#include "veer_interfaces/type_registry.hpp"

namespace veer::introspection {

// Reads a boolean, integer or floating point value of the given kind and
// returns its text: "true"/"false", decimal integers (octets and chars as
// their code 0 to 255), floats as format_float writes them. Not for Nested,
// String or WString.
std::string read_scalar_text(CdrReader& reader, FieldKind kind);

}  // namespace veer::introspection
