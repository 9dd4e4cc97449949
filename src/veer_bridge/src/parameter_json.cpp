#include "veer_bridge/parameter_json.hpp"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace veer_bridge {

using nlohmann::json;
using veer::ParameterType;
using veer::ParameterValue;

namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

int base64_digit(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

}  // namespace

std::string base64_encode(const std::vector<uint8_t>& bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t n = static_cast<uint32_t>(bytes[i]) << 16 |
                       (i + 1 < bytes.size() ? static_cast<uint32_t>(bytes[i + 1]) << 8 : 0) |
                       (i + 2 < bytes.size() ? static_cast<uint32_t>(bytes[i + 2]) : 0);
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[n & 63] : '=';
  }
  return out;
}

std::vector<uint8_t> base64_decode(const std::string& text) {
  if (text.size() % 4 != 0) {
    throw ProtocolError("base64 text of " + std::to_string(text.size()) +
                        " characters: the length must be a multiple of 4");
  }
  std::vector<uint8_t> out;
  out.reserve(text.size() / 4 * 3);
  for (std::size_t i = 0; i < text.size(); i += 4) {
    int d[4];
    int padding = 0;
    for (int k = 0; k < 4; ++k) {
      const char c = text[i + k];
      const bool last_group = i + 4 == text.size();
      if (c == '=' && last_group && k >= 2 && (k == 3 || text[i + 3] == '=')) {
        d[k] = 0;
        ++padding;
        continue;
      }
      d[k] = base64_digit(c);
      if (d[k] < 0 || padding > 0) {
        throw ProtocolError("base64 text has an invalid character at offset " +
                            std::to_string(i + k));
      }
    }
    const uint32_t n = static_cast<uint32_t>(d[0]) << 18 | static_cast<uint32_t>(d[1]) << 12 |
                       static_cast<uint32_t>(d[2]) << 6 | static_cast<uint32_t>(d[3]);
    out.push_back(static_cast<uint8_t>(n >> 16));
    if (padding < 2) out.push_back(static_cast<uint8_t>(n >> 8));
    if (padding < 1) out.push_back(static_cast<uint8_t>(n));
  }
  return out;
}

std::pair<std::string, std::string> split_parameter_name(const std::string& name) {
  const auto dot = name.find('.');
  if (name.empty() || name[0] != '/' || dot == std::string::npos || dot == 1 ||
      dot + 1 == name.size()) {
    throw ProtocolError("parameter name '" + name +
                        "' is not of the form /node.parameter (e.g. /dwa_controller.alpha)");
  }
  return {name.substr(0, dot), name.substr(dot + 1)};
}

ParameterJson to_parameter_json(const std::string& name, const ParameterValue& value) {
  ParameterJson p;
  p.name = name;
  switch (value.type()) {
    case ParameterType::NotSet:
      p.value = json();
      break;
    case ParameterType::Bool:
      p.value = value.as_bool();
      break;
    case ParameterType::Integer:
      p.value = value.as_integer();
      break;
    case ParameterType::Double:
      p.value = value.as_double();
      p.type = "float64";
      break;
    case ParameterType::String:
      p.value = value.as_string();
      break;
    case ParameterType::ByteArray:
      p.value = base64_encode(value.as_byte_array());
      p.type = "byte_array";
      break;
    case ParameterType::BoolArray:
      p.value = json(value.as_bool_array());
      break;
    case ParameterType::IntegerArray:
      p.value = json(value.as_integer_array());
      break;
    case ParameterType::DoubleArray:
      p.value = json(value.as_double_array());
      p.type = "float64_array";
      break;
    case ParameterType::StringArray:
      p.value = json(value.as_string_array());
      break;
  }
  return p;
}

ParameterValue from_parameter_json(const ParameterJson& parameter) {
  const std::string where = "parameter '" + parameter.name + "': ";
  const json& v = parameter.value;
  const std::string type = parameter.type.value_or("");
  if (!type.empty() && type != "byte_array" && type != "float64" && type != "float64_array") {
    throw ProtocolError(where + "unknown type '" + type +
                        "' (byte_array, float64 or float64_array)");
  }
  if (type == "byte_array") {
    if (!v.is_string()) throw ProtocolError(where + "a byte_array value must be a base64 string");
    try {
      return ParameterValue(base64_decode(v.get<std::string>()));
    } catch (const ProtocolError& e) {
      throw ProtocolError(where + e.what());
    }
  }
  if (type == "float64") {
    if (!v.is_number()) throw ProtocolError(where + "a float64 value must be a number");
    return ParameterValue(v.get<double>());
  }
  if (type == "float64_array") {
    if (!v.is_array()) throw ProtocolError(where + "a float64_array value must be an array");
    std::vector<double> out;
    for (const auto& e : v) {
      if (!e.is_number()) throw ProtocolError(where + "a float64_array holds numbers only");
      out.push_back(e.get<double>());
    }
    return ParameterValue(out);
  }
  if (v.is_null()) return ParameterValue();
  if (v.is_boolean()) return ParameterValue(v.get<bool>());
  if (v.is_number_integer()) {
    if (v.is_number_unsigned() && v.get<uint64_t>() > static_cast<uint64_t>(INT64_MAX)) {
      throw ProtocolError(where + "integer out of range of int64");
    }
    return ParameterValue(v.get<int64_t>());
  }
  if (v.is_number_float()) return ParameterValue(v.get<double>());
  if (v.is_string()) return ParameterValue(v.get<std::string>());
  if (v.is_array()) {
    if (v.empty()) return ParameterValue(std::vector<std::string>{});
    bool all_bool = true, all_int = true, all_number = true, all_string = true;
    for (const auto& e : v) {
      all_bool = all_bool && e.is_boolean();
      all_int = all_int && e.is_number_integer();
      all_number = all_number && e.is_number();
      all_string = all_string && e.is_string();
    }
    if (all_bool) return ParameterValue(v.get<std::vector<bool>>());
    if (all_int) return ParameterValue(v.get<std::vector<int64_t>>());
    if (all_number) return ParameterValue(v.get<std::vector<double>>());
    if (all_string) return ParameterValue(v.get<std::vector<std::string>>());
    throw ProtocolError(where + "an array value must hold booleans, numbers or strings, not a mix");
  }
  throw ProtocolError(where + "a value must be a boolean, number, string or array, not an object");
}

}  // namespace veer_bridge
