// How PyYAML writes a string scalar: plain, 'single-quoted' or "double-quoted".
#pragma once

#include <string>
#include <string_view>

namespace veer::introspection {

// Writes a str value the way PyYAML's emitter does with allow_unicode=True
// and an unlimited width: plain when the text needs no quotes and would not
// read back as another type (a number, a boolean, null, a date), else single
// quotes, else double quotes with escapes. flow is true inside a flow
// collection; indent is the column continuation lines of a multi-line
// single-quoted scalar start at.
std::string format_string_scalar(std::string_view text, bool flow, int indent);

}  // namespace veer::introspection
