// The range rules of rclcpp's declare_parameter and set_parameters.
#include "parameters_range.hpp"

#include <cmath>
#include <limits>

#include "parameter_value_scalar.hpp"

namespace veer::detail {
namespace {

std::string range_text(const IntegerRange& range) {
  std::string text = "[" + std::to_string(range.from) + ", " + std::to_string(range.to) + "]";
  if (range.step != 0) text += " with step " + std::to_string(range.step);
  return text;
}

std::string range_text(const FloatingPointRange& range) {
  std::string text =
      "[" + format_double(range.from, false) + ", " + format_double(range.to, false) + "]";
  if (range.step != 0) text += " with step " + format_double(range.step, false);
  return text;
}

bool in_range(int64_t value, const IntegerRange& range) {
  if (value == range.from || value == range.to) return true;
  if (value < range.from || value > range.to) return false;
  if (range.step == 0) return true;
  const uint64_t offset = static_cast<uint64_t>(value) - static_cast<uint64_t>(range.from);
  return offset % range.step == 0;
}

// Equality within 100 ulp of the magnitude, as rclcpp compares range bounds and steps.
bool nearly_equal(double a, double b) {
  return std::abs(a - b) <= std::numeric_limits<double>::epsilon() * std::abs(a + b) * 100;
}

bool in_range(double value, const FloatingPointRange& range) {
  if (nearly_equal(value, range.from) || nearly_equal(value, range.to)) return true;
  if (!(value >= range.from && value <= range.to)) return false;
  if (range.step == 0) return true;
  const double steps = std::round((value - range.from) / range.step);
  return nearly_equal(value, range.from + steps * range.step);
}

template <class Element, class Range, class Format>
std::optional<std::string> check_all(const std::vector<Element>& values, const Range& range,
                                     Format format) {
  for (size_t i = 0; i < values.size(); ++i) {
    if (!in_range(values[i], range)) {
      return format(values[i]) + " at index " + std::to_string(i) + " is out of range " +
             range_text(range);
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> range_violation(const ParameterDescriptor& descriptor,
                                           const ParameterValue& value) {
  const auto integer_text = [](int64_t v) { return std::to_string(v); };
  const auto double_text = [](double v) { return format_double(v, false); };
  if (descriptor.integer_range) {
    const IntegerRange& range = *descriptor.integer_range;
    if (value.type() == ParameterType::Integer && !in_range(value.as_integer(), range)) {
      return integer_text(value.as_integer()) + " is out of range " + range_text(range);
    }
    if (value.type() == ParameterType::IntegerArray) {
      return check_all(value.as_integer_array(), range, integer_text);
    }
  }
  if (descriptor.floating_point_range) {
    const FloatingPointRange& range = *descriptor.floating_point_range;
    if (value.type() == ParameterType::Double && !in_range(value.as_double(), range)) {
      return double_text(value.as_double()) + " is out of range " + range_text(range);
    }
    if (value.type() == ParameterType::DoubleArray) {
      return check_all(value.as_double_array(), range, double_text);
    }
  }
  return std::nullopt;
}

}  // namespace veer::detail
