// The public entry points of the generic codec.
#include "veer_interfaces/dynamic_message.hpp"

#include "message_decoder.hpp"
#include "message_encoder.hpp"
#include "python_value.hpp"
#include "pyyaml_emitter.hpp"

namespace veer::introspection {

YAML::Node decode(const TypeDescription& type, const uint8_t* data, size_t size) {
  return MessageDecoder(data, size).decode(type);
}

std::string to_yaml(const TypeDescription& type, const uint8_t* data, size_t size,
                    const YamlOptions& options) {
  const PythonValue value = PythonValueReader(data, size, options).read(type);
  return PyYamlEmitter().emit(value, options.flow_style);
}

std::vector<uint8_t> encode(const TypeDescription& type, const YAML::Node& values) {
  return MessageEncoder().encode(type, values);
}

}  // namespace veer::introspection
