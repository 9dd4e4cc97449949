// Private helper of Parameters: the range rules of rclcpp.
#pragma once

#include <optional>
#include <string>

#include "veer_runtime/parameters.hpp"

namespace veer::detail {

/// Empty when 'value' satisfies the ranges of 'descriptor', else why not:
/// "3.5 is out of range [0, 2]". Array elements are checked one by one.
std::optional<std::string> range_violation(const ParameterDescriptor& descriptor,
                                           const ParameterValue& value);

}  // namespace veer::detail
