// Parameters between the protocol's JSON form and Veer's ParameterValue. A parameter's name on
// the protocol is the node's full name, a dot and the parameter's name ("/dwa_controller.alpha"),
// as foxglove_bridge names them; a double that is whole keeps type "float64", a byte array is
// base64 with type "byte_array".
#pragma once

#include <string>
#include <utility>

#include "veer_bridge/protocol.hpp"
#include "veer_runtime/parameter_value.hpp"

namespace veer_bridge {

// "/dwa_controller.alpha" -> {"/dwa_controller", "alpha"}; throws ProtocolError naming `name`
// when it has no node part or no parameter part.
std::pair<std::string, std::string> split_parameter_name(const std::string& name);

// The protocol's form of `value` (empty when the value is not set).
ParameterJson to_parameter_json(const std::string& name, const veer::ParameterValue& value);

// The value a setParameters entry asks for; throws ProtocolError naming the parameter when
// the JSON is not one (an object, a mixed array, bad base64, a non-number float64).
veer::ParameterValue from_parameter_json(const ParameterJson& parameter);

std::string base64_encode(const std::vector<uint8_t>& bytes);
// Throws ProtocolError on a character outside the alphabet or a bad length.
std::vector<uint8_t> base64_decode(const std::string& text);

}  // namespace veer_bridge
