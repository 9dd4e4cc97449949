// ParameterValue: type names, typed getters, conversions and text forms.
#include "veer_runtime/parameter_value.hpp"

#include <algorithm>
#include <cctype>
#include <iterator>
#include <limits>

#include "parameter_value_scalar.hpp"

namespace veer {
namespace {

constexpr ParameterType kArrayTypes[] = {ParameterType::ByteArray, ParameterType::BoolArray,
                                         ParameterType::IntegerArray, ParameterType::DoubleArray,
                                         ParameterType::StringArray};

bool is_array(ParameterType type) {
  return std::find(std::begin(kArrayTypes), std::end(kArrayTypes), type) != std::end(kArrayTypes);
}

bool array_is_empty(const ParameterValue& value) {
  return std::visit(
      [](const auto& held) {
        using Held = std::decay_t<decltype(held)>;
        if constexpr (std::is_same_v<Held, std::monostate> || std::is_same_v<Held, bool> ||
                      std::is_same_v<Held, int64_t> || std::is_same_v<Held, double> ||
                      std::is_same_v<Held, std::string>) {
          return false;
        } else {
          return held.empty();
        }
      },
      value.variant());
}

ParameterValue empty_array_of(ParameterType type) {
  switch (type) {
    case ParameterType::ByteArray:
      return ParameterValue(std::vector<uint8_t>{});
    case ParameterType::BoolArray:
      return ParameterValue(std::vector<bool>{});
    case ParameterType::IntegerArray:
      return ParameterValue(std::vector<int64_t>{});
    case ParameterType::DoubleArray:
      return ParameterValue(std::vector<double>{});
    default:
      return ParameterValue(std::vector<std::string>{});
  }
}

// A string prints plain when YAML would read it back as the same string, else double-quoted.
bool prints_plain(const std::string& text) {
  if (text.empty() || text == "~" || text == "null" || text == "Null" || text == "NULL") {
    return false;
  }
  const char first = text.front();
  if (!(std::isalnum(static_cast<unsigned char>(first)) || first == '_' || first == '/' ||
        first == '.')) {
    return false;
  }
  if (text.back() == ' ') return false;
  for (char c : text) {
    const bool safe = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' ||
                      c == '/' || c == '-' || c == '+' || c == ' ';
    if (!safe) return false;
  }
  return detail::type_plain_scalar(text).type() == ParameterType::String;
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        out += c;
    }
  }
  return out + "\"";
}

std::string string_to_yaml(const std::string& text) {
  return prints_plain(text) ? text : quoted(text);
}

template <class Element, class Format>
std::string list_to_yaml(const std::vector<Element>& values, Format format) {
  std::string out = "[";
  for (size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ", ";
    out += format(values[i]);
  }
  return out + "]";
}

}  // namespace

const char* to_string(ParameterType type) {
  switch (type) {
    case ParameterType::NotSet:
      return "not set";
    case ParameterType::Bool:
      return "bool";
    case ParameterType::Integer:
      return "integer";
    case ParameterType::Double:
      return "double";
    case ParameterType::String:
      return "string";
    case ParameterType::ByteArray:
      return "byte_array";
    case ParameterType::BoolArray:
      return "bool_array";
    case ParameterType::IntegerArray:
      return "integer_array";
    case ParameterType::DoubleArray:
      return "double_array";
    case ParameterType::StringArray:
      return "string_array";
  }
  return "unknown";
}

ParameterValue::ParameterValue(const std::vector<int>& value)
    : value_(std::vector<int64_t>(value.begin(), value.end())) {}

namespace {

template <class T>
const T& held_or_throw(const ParameterValue& value, ParameterType expected) {
  if (value.type() != expected) {
    throw Error(std::string("expected ") + to_string(expected) + ", got " + value.describe());
  }
  return std::get<T>(value.variant());
}

}  // namespace

bool ParameterValue::as_bool() const { return held_or_throw<bool>(*this, ParameterType::Bool); }
int64_t ParameterValue::as_integer() const {
  return held_or_throw<int64_t>(*this, ParameterType::Integer);
}
double ParameterValue::as_double() const {
  return held_or_throw<double>(*this, ParameterType::Double);
}
const std::string& ParameterValue::as_string() const {
  return held_or_throw<std::string>(*this, ParameterType::String);
}
const std::vector<uint8_t>& ParameterValue::as_byte_array() const {
  return held_or_throw<std::vector<uint8_t>>(*this, ParameterType::ByteArray);
}
const std::vector<bool>& ParameterValue::as_bool_array() const {
  return held_or_throw<std::vector<bool>>(*this, ParameterType::BoolArray);
}
const std::vector<int64_t>& ParameterValue::as_integer_array() const {
  return held_or_throw<std::vector<int64_t>>(*this, ParameterType::IntegerArray);
}
const std::vector<double>& ParameterValue::as_double_array() const {
  return held_or_throw<std::vector<double>>(*this, ParameterType::DoubleArray);
}
const std::vector<std::string>& ParameterValue::as_string_array() const {
  return held_or_throw<std::vector<std::string>>(*this, ParameterType::StringArray);
}

int ParameterValue::narrow_to_int() const {
  const int64_t value = as_integer();
  if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max()) {
    throw Error("integer " + std::to_string(value) + " does not fit in an int");
  }
  return static_cast<int>(value);
}

std::optional<ParameterValue> ParameterValue::converted_to(ParameterType target) const {
  const ParameterType own = type();
  if (own == target) return *this;
  if (own == ParameterType::Integer && target == ParameterType::Double) {
    return ParameterValue(static_cast<double>(std::get<int64_t>(value_)));
  }
  if (is_array(own) && is_array(target) && array_is_empty(*this)) return empty_array_of(target);
  if (own == ParameterType::IntegerArray && target == ParameterType::DoubleArray) {
    const auto& integers = std::get<std::vector<int64_t>>(value_);
    return ParameterValue(std::vector<double>(integers.begin(), integers.end()));
  }
  if (own == ParameterType::IntegerArray && target == ParameterType::ByteArray) {
    std::vector<uint8_t> bytes;
    for (int64_t integer : std::get<std::vector<int64_t>>(value_)) {
      if (integer < 0 || integer > 255) return std::nullopt;
      bytes.push_back(static_cast<uint8_t>(integer));
    }
    return ParameterValue(std::move(bytes));
  }
  return std::nullopt;
}

std::string ParameterValue::to_yaml_string() const {
  const auto bool_text = [](bool b) { return std::string(b ? "true" : "false"); };
  const auto integer_text = [](auto i) { return std::to_string(i); };
  const auto double_text = [](double d) { return detail::format_double(d, true); };
  switch (type()) {
    case ParameterType::NotSet:
      return "null";
    case ParameterType::Bool:
      return bool_text(std::get<bool>(value_));
    case ParameterType::Integer:
      return integer_text(std::get<int64_t>(value_));
    case ParameterType::Double:
      return double_text(std::get<double>(value_));
    case ParameterType::String:
      return string_to_yaml(std::get<std::string>(value_));
    case ParameterType::ByteArray:
      return list_to_yaml(std::get<std::vector<uint8_t>>(value_),
                          [](uint8_t b) { return std::to_string(static_cast<int>(b)); });
    case ParameterType::BoolArray:
      return list_to_yaml(std::get<std::vector<bool>>(value_), bool_text);
    case ParameterType::IntegerArray:
      return list_to_yaml(std::get<std::vector<int64_t>>(value_), integer_text);
    case ParameterType::DoubleArray:
      return list_to_yaml(std::get<std::vector<double>>(value_), double_text);
    case ParameterType::StringArray:
      return list_to_yaml(std::get<std::vector<std::string>>(value_), string_to_yaml);
  }
  return "";
}

std::string ParameterValue::describe() const {
  if (type() == ParameterType::NotSet) return "no value";
  if (type() == ParameterType::String) return "string '" + std::get<std::string>(value_) + "'";
  return std::string(to_string(type())) + " " + to_yaml_string();
}

}  // namespace veer
