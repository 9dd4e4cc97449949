// Private helpers of ParameterValue: typing of plain YAML scalars and number text.
#pragma once

#include <string>

#include "veer_runtime/parameter_value.hpp"

namespace veer::detail {

/// Types an unquoted YAML scalar as rcl_yaml_param_parser does: Bool, Integer, Double or
/// String. 'text' is the scalar as YAML delivers it, without quotes.
ParameterValue type_plain_scalar(const std::string& text);

/// The shortest text that reads back to 'value'. With 'yaml_style' the text always shows a
/// double ("10.0", ".inf", "-.inf", ".nan"); without it, integral values print bare ("2").
std::string format_double(double value, bool yaml_style);

}  // namespace veer::detail
