// The value of one parameter, typed as rcl_interfaces/ParameterValue.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "veer_runtime/error.hpp"

namespace YAML {
class Node;
}

namespace veer {

/// The type of a parameter, with the numbers of rcl_interfaces/ParameterType.
enum class ParameterType : uint8_t {
  NotSet = 0,
  Bool = 1,
  Integer = 2,
  Double = 3,
  String = 4,
  ByteArray = 5,
  BoolArray = 6,
  IntegerArray = 7,
  DoubleArray = 8,
  StringArray = 9,
};

/// The name rclcpp gives the type: "bool", "integer", "double_array", "not set", ...
const char* to_string(ParameterType type);

/// Maps a C++ type to its parameter type; defined only for the types a parameter can hold.
template <class T>
struct ParameterTypeOf {};
template <>
struct ParameterTypeOf<bool> {
  static constexpr ParameterType value = ParameterType::Bool;
};
template <>
struct ParameterTypeOf<int> {
  static constexpr ParameterType value = ParameterType::Integer;
};
template <>
struct ParameterTypeOf<int64_t> {
  static constexpr ParameterType value = ParameterType::Integer;
};
template <>
struct ParameterTypeOf<double> {
  static constexpr ParameterType value = ParameterType::Double;
};
template <>
struct ParameterTypeOf<std::string> {
  static constexpr ParameterType value = ParameterType::String;
};
template <>
struct ParameterTypeOf<std::vector<uint8_t>> {
  static constexpr ParameterType value = ParameterType::ByteArray;
};
template <>
struct ParameterTypeOf<std::vector<bool>> {
  static constexpr ParameterType value = ParameterType::BoolArray;
};
template <>
struct ParameterTypeOf<std::vector<int64_t>> {
  static constexpr ParameterType value = ParameterType::IntegerArray;
};
template <>
struct ParameterTypeOf<std::vector<double>> {
  static constexpr ParameterType value = ParameterType::DoubleArray;
};
template <>
struct ParameterTypeOf<std::vector<std::string>> {
  static constexpr ParameterType value = ParameterType::StringArray;
};

/// Raised when YAML text or a YAML node is not a parameter value.
/// 'line()' is the 1-based line of the offending node, or 0 when it is not known.
class ParameterValueError : public Error {
 public:
  ParameterValueError(int line, const std::string& reason)
      : Error(reason), line_(line), reason_(reason) {}
  int line() const { return line_; }
  const std::string& reason() const { return reason_; }

 private:
  int line_;
  std::string reason_;
};

/// A parameter value: nothing, a scalar, or a homogeneous array, as in ROS 2.
class ParameterValue {
 public:
  using Variant = std::variant<std::monostate, bool, int64_t, double, std::string,
                               std::vector<uint8_t>, std::vector<bool>, std::vector<int64_t>,
                               std::vector<double>, std::vector<std::string>>;

  ParameterValue() = default;
  explicit ParameterValue(bool value) : value_(value) {}
  explicit ParameterValue(int value) : value_(static_cast<int64_t>(value)) {}
  explicit ParameterValue(int64_t value) : value_(value) {}
  explicit ParameterValue(double value) : value_(value) {}
  explicit ParameterValue(const char* value) : value_(std::string(value)) {}
  explicit ParameterValue(std::string value) : value_(std::move(value)) {}
  explicit ParameterValue(std::vector<uint8_t> value) : value_(std::move(value)) {}
  explicit ParameterValue(std::vector<bool> value) : value_(std::move(value)) {}
  explicit ParameterValue(const std::vector<int>& value);
  explicit ParameterValue(std::vector<int64_t> value) : value_(std::move(value)) {}
  explicit ParameterValue(std::vector<double> value) : value_(std::move(value)) {}
  explicit ParameterValue(std::vector<std::string> value) : value_(std::move(value)) {}

  ParameterType type() const { return static_cast<ParameterType>(value_.index()); }
  const Variant& variant() const { return value_; }

  /// The typed getters throw veer::Error naming the expected and the actual type.
  bool as_bool() const;
  int64_t as_integer() const;
  double as_double() const;
  const std::string& as_string() const;
  const std::vector<uint8_t>& as_byte_array() const;
  const std::vector<bool>& as_bool_array() const;
  const std::vector<int64_t>& as_integer_array() const;
  const std::vector<double>& as_double_array() const;
  const std::vector<std::string>& as_string_array() const;

  /// The value as 'T', one of the types of ParameterTypeOf; an 'int' must fit.
  template <class T>
  T get() const;

  /// The value converted to 'target' when nothing is lost: the same type, an integer to a
  /// double, an integer array to a double array or (values 0..255) a byte array, an empty
  /// array to any array type. Empty when no such conversion exists.
  std::optional<ParameterValue> converted_to(ParameterType target) const;

  /// YAML text of the value, in flow style, that 'parse' reads back to an equal value:
  /// "true", "5", "10.0", ".inf", "chatter", "'5'", "[1.0, 2.5]". Byte arrays print as
  /// integer lists; an unset value prints as "null". This is what `veer param get` shows.
  std::string to_yaml_string() const;

  /// The type and the value for messages: "string 'fast'", "integer 5", "double_array [1.0]".
  std::string describe() const;

  /// Types a YAML node by the rules of ROS 2 parameter files: unquoted true/false (and the
  /// other YAML 1.1 spellings rcl accepts) are Bool, integers (decimal, 0x hex, 0 octal) are
  /// Integer, floats including .inf and .nan are Double, anything else and every quoted
  /// scalar is String. A sequence must be homogeneous, except that integers and doubles
  /// mix into a DoubleArray; an empty sequence is an empty StringArray. A map, a nested
  /// sequence and a null (a key with no value) throw ParameterValueError.
  static ParameterValue from_yaml(const YAML::Node& node);

  /// Types command-line text ('rate_hz:=5' gives "5") by the same rules, read as one YAML
  /// scalar or flow sequence. Empty text and YAML null words give a String of the text.
  /// Throws ParameterValueError for malformed YAML or a map.
  static ParameterValue parse(const std::string& text);

  bool operator==(const ParameterValue& other) const { return value_ == other.value_; }
  bool operator!=(const ParameterValue& other) const { return !(*this == other); }

 private:
  int narrow_to_int() const;

  Variant value_{};
};

template <class T>
T ParameterValue::get() const {
  if constexpr (std::is_same_v<T, bool>) {
    return as_bool();
  } else if constexpr (std::is_same_v<T, int>) {
    return narrow_to_int();
  } else if constexpr (std::is_same_v<T, int64_t>) {
    return as_integer();
  } else if constexpr (std::is_same_v<T, double>) {
    return as_double();
  } else if constexpr (std::is_same_v<T, std::string>) {
    return as_string();
  } else if constexpr (std::is_same_v<T, std::vector<uint8_t>>) {
    return as_byte_array();
  } else if constexpr (std::is_same_v<T, std::vector<bool>>) {
    return as_bool_array();
  } else if constexpr (std::is_same_v<T, std::vector<int64_t>>) {
    return as_integer_array();
  } else if constexpr (std::is_same_v<T, std::vector<double>>) {
    return as_double_array();
  } else {
    static_assert(std::is_same_v<T, std::vector<std::string>>, "not a parameter type");
    return as_string_array();
  }
}

}  // namespace veer
