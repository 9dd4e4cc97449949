// Decoding of an XCDR1 sample into YAML nodes, driven by a type description.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>

#include "cdr_reader.hpp"
#include "field_path.hpp"
#include "veer_interfaces/type_registry.hpp"

namespace veer::introspection {

// Reads one sample field by field. Numbers and booleans become scalars with
// the text Python prints for them, octets and chars their integer value,
// strings their UTF-8 text, containers sequences and nested messages maps.
class MessageDecoder {
 public:
  MessageDecoder(const uint8_t* data, size_t size);

  // Decodes the whole sample; bytes left over after the last field (padding
  // added by some writers) are ignored.
  YAML::Node decode(const TypeDescription& type);

 private:
  YAML::Node message(const TypeDescription& type);
  YAML::Node field(const FieldDescription& field);
  YAML::Node element(const FieldDescription& field);

  FieldPath path_;
  CdrReader reader_;
};

}  // namespace veer::introspection
