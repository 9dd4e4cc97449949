// A generic XCDR1 (plain CDR) codec driven by the type registry.
//
// It converts between the bytes of a DDS sample and YAML, the way the
// ROS 2 command line shows and takes messages, without any generated code:
// `veer topic echo` decodes what it receives and `veer topic pub` encodes
// what the user typed.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "veer_interfaces/type_registry.hpp"

namespace veer::introspection {

// Thrown for every input the codec rejects. The message starts with the path
// of the offending field, e.g. "linear.x: expected a number, got 'abc'" or
// "poses[2].header.frame_id: string needs 12 bytes, only 3 left".
class CodecError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// How to_yaml prints a message; the defaults give `ros2 topic echo` output.
struct YamlOptions {
  // Print everything on one line in flow style, as `--flow-style`.
  bool flow_style = false;
  // Print "<sequence type: T, length: N>" instead of arrays and sequences, as `--no-arr`.
  bool no_arr = false;
  // Print "<string length: <N>>" instead of strings, as `--no-str`.
  bool no_str = false;
  // Cut strings and sequences longer than this and append "...", as
  // `--truncate-length`; negative means no limit.
  int truncate_length = -1;
};

// Decodes one sample: data starts with the 4-byte encapsulation header
// (CDR_LE 00 01 or CDR_BE 00 00). The result is a map of the fields: numbers
// and booleans as scalars whose text is as Python prints them, strings as
// scalars, arrays and sequences as YAML sequences, nested messages as maps.
// Truncated or malformed input throws CodecError; it never reads past size.
YAML::Node decode(const TypeDescription& type, const uint8_t* data, size_t size);

// Decodes one sample and prints it as `ros2 topic echo` does (block style,
// floats in Python's shortest round-trip form). The text ends with a newline;
// the "---" line echo prints after each message is not part of it.
std::string to_yaml(const TypeDescription& type, const uint8_t* data, size_t size,
                    const YamlOptions& options = {});

// Encodes a (possibly partial) map of field values, as `ros2 topic pub`
// takes them: missing fields get their @default value or zero. An unknown
// field, a value of the wrong type, an integer out of range for its type, a
// string or sequence over its bound or a fixed array of the wrong length
// throws CodecError. The result is the header 00 01 00 00 followed by the
// little-endian XCDR1 body.
std::vector<uint8_t> encode(const TypeDescription& type, const YAML::Node& values);

}  // namespace veer::introspection
