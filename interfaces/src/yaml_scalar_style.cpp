#include "yaml_scalar_style.hpp"

#include <cstdio>
#include <regex>

#include "scalar_text.hpp"

namespace veer::introspection {
namespace {

bool is_break(char32_t c) { return c == U'\n' || c == 0x85 || c == 0x2028 || c == 0x2029; }

bool is_whitespace_or_end(const std::u32string& s, size_t index) {
  if (index >= s.size()) {
    return true;
  }
  const char32_t c = s[index];
  return c == 0 || c == U' ' || c == U'\t' || c == U'\r' || is_break(c);
}

bool is_printable_unicode(char32_t c) {
  return c == 0x85 || (c >= 0xA0 && c <= 0xD7FF) || (c >= 0xE000 && c <= 0xFFFD) ||
         (c >= 0x10000 && c < 0x10FFFF);
}

// What PyYAML's analyze_scalar finds out about a text.
struct Analysis {
  bool allow_flow_plain = true;
  bool allow_block_plain = true;
  bool allow_single_quoted = true;
};

Analysis analyze(const std::u32string& s) {
  Analysis result;
  if (s.empty()) {
    result.allow_flow_plain = false;
    return result;
  }
  bool block_indicators = false, flow_indicators = false, line_breaks = false;
  bool special_characters = false, leading_space = false, leading_break = false;
  bool trailing_space = false, trailing_break = false, break_space = false, space_break = false;
  const auto starts_with = [&s](std::u32string_view prefix) {
    return s.size() >= prefix.size() && std::u32string_view(s).substr(0, prefix.size()) == prefix;
  };
  if (starts_with(U"---") || starts_with(U"...")) {
    block_indicators = flow_indicators = true;
  }
  bool preceded_by_whitespace = true;
  bool previous_space = false, previous_break = false;
  for (size_t index = 0; index < s.size(); ++index) {
    const char32_t c = s[index];
    const bool followed_by_whitespace = is_whitespace_or_end(s, index + 1);
    if (index == 0) {
      if (std::u32string_view(U"#,[]{}&*!|>'\"%@`").find(c) != std::u32string_view::npos) {
        flow_indicators = block_indicators = true;
      }
      if (c == U'?' || c == U':') {
        flow_indicators = true;
        block_indicators = block_indicators || followed_by_whitespace;
      }
      if (c == U'-' && followed_by_whitespace) {
        flow_indicators = block_indicators = true;
      }
    } else {
      if (std::u32string_view(U",?[]{}").find(c) != std::u32string_view::npos) {
        flow_indicators = true;
      }
      if (c == U':') {
        flow_indicators = true;
        block_indicators = block_indicators || followed_by_whitespace;
      }
      if (c == U'#' && preceded_by_whitespace) {
        flow_indicators = block_indicators = true;
      }
    }
    line_breaks = line_breaks || is_break(c);
    if (!(c == U'\n' || (c >= 0x20 && c <= 0x7E))) {
      if (!is_printable_unicode(c) || c == 0xFEFF) {
        special_characters = true;
      }
    }
    if (c == U' ') {
      leading_space = leading_space || index == 0;
      trailing_space = trailing_space || index == s.size() - 1;
      break_space = break_space || previous_break;
      previous_space = true;
      previous_break = false;
    } else if (is_break(c)) {
      leading_break = leading_break || index == 0;
      trailing_break = trailing_break || index == s.size() - 1;
      space_break = space_break || previous_space;
      previous_space = false;
      previous_break = true;
    } else {
      previous_space = previous_break = false;
    }
    preceded_by_whitespace = c == 0 || c == U' ' || c == U'\t' || c == U'\r' || is_break(c);
  }
  if (leading_space || leading_break || trailing_space || trailing_break) {
    result.allow_flow_plain = result.allow_block_plain = false;
  }
  if (break_space) {
    result.allow_flow_plain = result.allow_block_plain = result.allow_single_quoted = false;
  }
  if (space_break || special_characters) {
    result.allow_flow_plain = result.allow_block_plain = result.allow_single_quoted = false;
  }
  if (line_breaks) {
    result.allow_flow_plain = result.allow_block_plain = false;
  }
  if (flow_indicators) {
    result.allow_flow_plain = false;
  }
  if (block_indicators) {
    result.allow_block_plain = false;
  }
  return result;
}

// Whether PyYAML's resolver would read the plain text as something other
// than a str: a boolean, an integer, a float, null, a timestamp, a merge key
// or one of its other implicit tags.
bool resolves_to_other_type(const std::string& text) {
  static const std::regex kPatterns(
      // bool
      "(yes|Yes|YES|no|No|NO|true|True|TRUE|false|False|FALSE|on|On|ON|off|Off|OFF)"
      // float
      "|([-+]?([0-9][0-9_]*)\\.[0-9_]*([eE][-+][0-9]+)?|\\.[0-9][0-9_]*([eE][-+][0-9]+)?"
      "|[-+]?[0-9][0-9_]*(:[0-5]?[0-9])+\\.[0-9_]*|[-+]?\\.(inf|Inf|INF)|\\.(nan|NaN|NAN))"
      // int
      "|([-+]?0b[0-1_]+|[-+]?0[0-7_]+|[-+]?(0|[1-9][0-9_]*)|[-+]?0x[0-9a-fA-F_]+"
      "|[-+]?[1-9][0-9_]*(:[0-5]?[0-9])+)"
      // null, merge, value, yaml
      "|(~|null|Null|NULL|)|<<|=|!|&|\\*"
      // timestamp
      "|([0-9][0-9][0-9][0-9]-[0-9][0-9]-[0-9][0-9]"
      "|[0-9][0-9][0-9][0-9]-[0-9][0-9]?-[0-9][0-9]?([Tt]|[ \\t]+)[0-9][0-9]?:[0-9][0-9]:[0-9][0-9]"
      "(\\.[0-9]*)?([ \\t]*(Z|[-+][0-9][0-9]?(:[0-9][0-9])?))?)",
      std::regex::ECMAScript | std::regex::optimize);
  return std::regex_match(text, kPatterns);
}

std::string single_quoted(const std::u32string& s, int indent) {
  std::string out = "'";
  size_t i = 0;
  while (i < s.size()) {
    const char32_t c = s[i];
    if (is_break(c)) {
      // A run of line breaks: one more break when it starts with "\n", one
      // per break, then the indentation of the continuation line.
      if (c == U'\n') {
        out += '\n';
      }
      while (i < s.size() && is_break(s[i])) {
        out += s[i] == U'\n' ? std::string("\n") : code_point_to_utf8(s[i]);
        ++i;
      }
      out += std::string(static_cast<size_t>(indent), ' ');
      continue;
    }
    out += c == U'\'' ? std::string("''") : code_point_to_utf8(c);
    ++i;
  }
  return out + "'";
}

std::string double_quoted(const std::u32string& s) {
  std::string out = "\"";
  for (const char32_t c : s) {
    const char* escape = nullptr;
    switch (c) {
      case 0x00:
        escape = "\\0";
        break;
      case 0x07:
        escape = "\\a";
        break;
      case 0x08:
        escape = "\\b";
        break;
      case 0x09:
        escape = "\\t";
        break;
      case 0x0A:
        escape = "\\n";
        break;
      case 0x0B:
        escape = "\\v";
        break;
      case 0x0C:
        escape = "\\f";
        break;
      case 0x0D:
        escape = "\\r";
        break;
      case 0x1B:
        escape = "\\e";
        break;
      case U'"':
        escape = "\\\"";
        break;
      case U'\\':
        escape = "\\\\";
        break;
      case 0x85:
        escape = "\\N";
        break;
      case 0x2028:
        escape = "\\L";
        break;
      case 0x2029:
        escape = "\\P";
        break;
      default:
        break;
    }
    if (escape != nullptr) {
      out += escape;
      continue;
    }
    const bool printable = (c >= 0x20 && c <= 0x7E) || (c >= 0xA0 && c <= 0xD7FF) ||
                           (c >= 0xE000 && c <= 0xFFFD && c != 0xFEFF);
    if (printable) {
      out += code_point_to_utf8(c);
      continue;
    }
    char buffer[16];
    if (c <= 0xFF) {
      std::snprintf(buffer, sizeof(buffer), "\\x%02X", static_cast<unsigned>(c));
    } else if (c <= 0xFFFF) {
      std::snprintf(buffer, sizeof(buffer), "\\u%04X", static_cast<unsigned>(c));
    } else {
      std::snprintf(buffer, sizeof(buffer), "\\U%08X", static_cast<unsigned>(c));
    }
    out += buffer;
  }
  return out + "\"";
}

}  // namespace

std::string format_string_scalar(std::string_view text, bool flow, int indent) {
  const std::u32string code_points = utf8_to_code_points(text);
  // Invalid UTF-8 was replaced by U+FFFD; write the repaired text.
  std::string repaired;
  for (const char32_t c : code_points) {
    repaired += code_point_to_utf8(c);
  }
  const Analysis analysis = analyze(code_points);
  const bool plain_allowed = flow ? analysis.allow_flow_plain : analysis.allow_block_plain;
  if (plain_allowed && !resolves_to_other_type(repaired)) {
    return repaired;
  }
  if (analysis.allow_single_quoted) {
    return single_quoted(code_points, indent);
  }
  return double_quoted(code_points);
}

}  // namespace veer::introspection
