// Conversions between scalar values and their YAML text.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace veer::introspection {

// A double as Python's repr() and PyYAML print it: the shortest text that
// reads back to the same value, "1.0" for integral values, exponent form
// outside 1e-4 <= |x| < 1e16 ("1.0e-05", "1.5e+20"), and ".nan", ".inf",
// "-.inf".
std::string format_float(double value);

// An integer read from YAML text: decimal, 0x hex, 0o or leading-0 octal,
// 0b binary, with an optional sign and "_" separators (YAML 1.1, as
// ros2 topic pub reads it).
struct ParsedInteger {
  bool negative;
  uint64_t magnitude;
};
std::optional<ParsedInteger> parse_integer(std::string_view text);

// A floating point number read from YAML text, ".nan", ".inf" and "-.inf"
// (and "nan", "inf") included.
std::optional<double> parse_float(std::string_view text);

// A YAML 1.1 boolean word: true/false, yes/no, on/off in lower, title or
// upper case.
std::optional<bool> parse_bool(std::string_view text);

// UTF-8 text to UTF-16 code units and back; invalid UTF-8 becomes U+FFFD.
std::u16string utf8_to_utf16(std::string_view text);
std::string utf16_to_utf8(std::u16string_view text);

// The code points of UTF-8 text; invalid bytes become U+FFFD.
std::u32string utf8_to_code_points(std::string_view text);
// One code point as UTF-8.
std::string code_point_to_utf8(char32_t code_point);

}  // namespace veer::introspection
