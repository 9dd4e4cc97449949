// ParameterValue from YAML: the typing rules of rcl_yaml_param_parser.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>

#include "parameter_value_scalar.hpp"
#include "veer_runtime/parameter_value.hpp"

namespace veer {
namespace {

constexpr std::array<const char*, 11> kTrueWords = {"Y",    "y",    "yes", "Yes", "YES", "true",
                                                    "True", "TRUE", "on",  "On",  "ON"};
constexpr std::array<const char*, 11> kFalseWords = {"N",     "n",     "no",  "No",  "NO", "false",
                                                     "False", "FALSE", "off", "Off", "OFF"};
constexpr std::array<const char*, 3> kNanWords = {".nan", ".NaN", ".NAN"};
constexpr std::array<const char*, 3> kInfWords = {".inf", ".Inf", ".INF"};

template <size_t N>
bool is_one_of(const std::string& text, const std::array<const char*, N>& words) {
  return std::any_of(words.begin(), words.end(), [&](const char* word) { return text == word; });
}

// Reads 'text' whole as strtol(text, &end, 0) would: a sign, then 0x hex, 0 octal or decimal.
std::optional<int64_t> parse_integer(const std::string& text) {
  size_t i = 0;
  bool negative = false;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) {
    negative = text[i] == '-';
    ++i;
  }
  int base = 10;
  if (text.size() - i >= 2 && text[i] == '0' && (text[i + 1] == 'x' || text[i + 1] == 'X')) {
    base = 16;
    i += 2;
  } else if (text.size() - i >= 2 && text[i] == '0') {
    base = 8;
    i += 1;
  }
  if (i == text.size()) return std::nullopt;
  uint64_t magnitude = 0;
  const char* first = text.data() + i;
  const char* last = text.data() + text.size();
  const auto [end, error] = std::from_chars(first, last, magnitude, base);
  if (error != std::errc() || end != last) return std::nullopt;
  const uint64_t limit = static_cast<uint64_t>(std::numeric_limits<int64_t>::max());
  if (!negative && magnitude > limit) return std::nullopt;
  if (negative && magnitude > limit + 1) return std::nullopt;
  if (negative) return static_cast<int64_t>(0 - magnitude);
  return static_cast<int64_t>(magnitude);
}

// Reads 'text' whole as strtod would, plus the YAML spellings of infinity and not-a-number.
std::optional<double> parse_double(const std::string& text) {
  size_t i = 0;
  bool negative = false;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) {
    negative = text[i] == '-';
    ++i;
  }
  const std::string rest = text.substr(i);
  if (rest.empty() || rest[0] == '+' || rest[0] == '-') return std::nullopt;
  double value = 0;
  if (is_one_of(rest, kInfWords)) {
    value = std::numeric_limits<double>::infinity();
  } else if (is_one_of(text, kNanWords)) {
    value = std::numeric_limits<double>::quiet_NaN();
  } else {
    const bool hex = rest.size() > 2 && rest[0] == '0' && (rest[1] == 'x' || rest[1] == 'X');
    const char* first = rest.data() + (hex ? 2 : 0);
    const char* last = rest.data() + rest.size();
    const auto format = hex ? std::chars_format::hex : std::chars_format::general;
    const auto [end, error] = std::from_chars(first, last, value, format);
    if (error != std::errc() || end != last) return std::nullopt;
  }
  return negative ? -value : value;
}

int line_of(const YAML::Node& node) {
  const int line = node.Mark().line;
  return line >= 0 ? line + 1 : 0;
}

bool is_quoted_or_string_tagged(const YAML::Node& node) {
  return node.Tag() == "!" || node.Tag() == "tag:yaml.org,2002:str" || node.Tag() == "!!str";
}

ParameterValue scalar_value(const YAML::Node& node) {
  if (is_quoted_or_string_tagged(node)) return ParameterValue(node.Scalar());
  return detail::type_plain_scalar(node.Scalar());
}

ParameterValue element_value(const YAML::Node& element) {
  if (element.IsMap()) {
    throw ParameterValueError(line_of(element), "a map inside a sequence is not a parameter value");
  }
  if (element.IsSequence()) {
    throw ParameterValueError(line_of(element),
                              "a sequence inside a sequence is not a parameter value");
  }
  if (!element.IsScalar()) {
    throw ParameterValueError(line_of(element), "a sequence element has no value");
  }
  return scalar_value(element);
}

template <class T>
std::vector<T> collect(const std::vector<ParameterValue>& values) {
  std::vector<T> out;
  out.reserve(values.size());
  for (const ParameterValue& value : values) {
    if constexpr (std::is_same_v<T, double>) {
      out.push_back(value.type() == ParameterType::Integer ? static_cast<double>(value.as_integer())
                                                           : value.as_double());
    } else {
      out.push_back(value.get<T>());
    }
  }
  return out;
}

ParameterValue sequence_value(const YAML::Node& sequence) {
  std::vector<ParameterValue> elements;
  ParameterType element_type = ParameterType::NotSet;
  for (const YAML::Node& element : sequence) {
    ParameterValue value = element_value(element);
    const ParameterType type = value.type();
    const bool numeric_mix =
        (element_type == ParameterType::Integer && type == ParameterType::Double) ||
        (element_type == ParameterType::Double && type == ParameterType::Integer);
    if (element_type == ParameterType::NotSet || numeric_mix) {
      if (element_type != ParameterType::Double) element_type = type;
    } else if (type != element_type) {
      throw ParameterValueError(
          line_of(element), std::string("a sequence mixes ") + to_string(element_type) + " and " +
                                to_string(type) + " values; a parameter array holds one type");
    }
    elements.push_back(std::move(value));
  }
  switch (element_type) {
    case ParameterType::Bool:
      return ParameterValue(collect<bool>(elements));
    case ParameterType::Integer:
      return ParameterValue(collect<int64_t>(elements));
    case ParameterType::Double:
      return ParameterValue(collect<double>(elements));
    case ParameterType::String:
      return ParameterValue(collect<std::string>(elements));
    default:
      return ParameterValue(std::vector<std::string>{});
  }
}

}  // namespace

namespace detail {

ParameterValue type_plain_scalar(const std::string& text) {
  if (is_one_of(text, kTrueWords)) return ParameterValue(true);
  if (is_one_of(text, kFalseWords)) return ParameterValue(false);
  if (const auto integer = parse_integer(text)) return ParameterValue(*integer);
  if (const auto real = parse_double(text)) return ParameterValue(*real);
  return ParameterValue(text);
}

std::string format_double(double value, bool yaml_style) {
  if (std::isnan(value)) return yaml_style ? ".nan" : "nan";
  if (std::isinf(value)) {
    if (yaml_style) return value > 0 ? ".inf" : "-.inf";
    return value > 0 ? "inf" : "-inf";
  }
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  std::string text(buffer.data(), result.ptr);
  if (yaml_style && text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

}  // namespace detail

ParameterValue ParameterValue::from_yaml(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) {
    throw ParameterValueError(line_of(node), "has no value (write '' for an empty string)");
  }
  if (node.IsMap()) throw ParameterValueError(line_of(node), "a map is not a parameter value");
  if (node.IsSequence()) return sequence_value(node);
  return scalar_value(node);
}

ParameterValue ParameterValue::parse(const std::string& text) {
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ParameterValueError(0, "cannot read '" + text + "' as a YAML value: " + e.msg);
  }
  if (!node.IsDefined() || node.IsNull()) return ParameterValue(text);
  if (node.IsMap()) {
    throw ParameterValueError(0, "'" + text + "' is a map, which is not a parameter value");
  }
  try {
    return from_yaml(node);
  } catch (const ParameterValueError& e) {
    throw ParameterValueError(0, "'" + text + "': " + e.reason());
  }
}

}  // namespace veer
