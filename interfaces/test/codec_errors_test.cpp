// The codec rejects bad input with a CodecError naming the field.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "veer_interfaces/dynamic_message.hpp"

namespace {

using veer::introspection::CodecError;
using veer::introspection::decode;
using veer::introspection::encode;
using veer::introspection::find_type;

const veer::introspection::TypeDescription& type(const char* name) {
  const auto* found = find_type(name);
  if (found == nullptr) {
    throw std::runtime_error(std::string("no type ") + name);
  }
  return *found;
}

// The message of the CodecError that encoding values throws, or "" if none.
std::string encode_error(const char* type_name, const char* values) {
  try {
    encode(type(type_name), YAML::Load(values));
  } catch (const CodecError& error) {
    return error.what();
  }
  return "";
}

std::string decode_error(const char* type_name, const std::vector<uint8_t>& bytes) {
  try {
    decode(type(type_name), bytes.data(), bytes.size());
  } catch (const CodecError& error) {
    return error.what();
  }
  return "";
}

TEST(CodecErrors, UnknownField) {
  EXPECT_EQ(encode_error("geometry_msgs/msg/Twist", "{linear: {w: 1}}"),
            "linear.w: unknown field of geometry_msgs/msg/Vector3");
  EXPECT_EQ(encode_error("geometry_msgs/msg/Twist", "{speed: 1}"),
            "speed: unknown field of geometry_msgs/msg/Twist");
}

TEST(CodecErrors, WrongType) {
  EXPECT_EQ(encode_error("geometry_msgs/msg/Twist", "{linear: {x: abc}}"),
            "linear.x: expected a number, got 'abc'");
  EXPECT_EQ(encode_error("geometry_msgs/msg/Twist", "{linear: 3}"),
            "linear: expected a map of the fields of geometry_msgs/msg/Vector3, got '3'");
  EXPECT_EQ(encode_error("std_msgs/msg/String", "{data: [a]}"),
            "data: expected a string, got a sequence");
  EXPECT_EQ(encode_error("nav_msgs/msg/Path", "{poses: [{pose: {position: {x: [1]}}}]}"),
            "poses[0].pose.position.x: expected a number, got a sequence");
  EXPECT_EQ(encode_error("visualization_msgs/msg/Marker", "{frame_locked: maybe}"),
            "frame_locked: expected a boolean, got 'maybe'");
  EXPECT_EQ(encode_error("visualization_msgs/msg/Marker", "{id: 1.5}"),
            "id: expected an integer (int32), got '1.5'");
  EXPECT_EQ(encode_error("sensor_msgs/msg/LaserScan", "{ranges: 1}"),
            "ranges: expected a sequence, got '1'");
}

TEST(CodecErrors, IntegerOutOfRange) {
  EXPECT_EQ(encode_error("visualization_msgs/msg/Marker", "{id: 2147483648}"),
            "id: 2147483648 is out of range for int32");
  EXPECT_EQ(encode_error("builtin_interfaces/msg/Time", "{nanosec: -1}"),
            "nanosec: -1 is out of range for uint32");
  EXPECT_EQ(encode_error("nav_msgs/msg/OccupancyGrid", "{data: [0, 100, -128, 128]}"),
            "data[3]: 128 is out of range for int8");
  EXPECT_EQ(encode_error("rcl_interfaces/msg/IntegerRange", "{step: 18446744073709551616}"),
            "step: expected an integer (uint64), got '18446744073709551616'");
  EXPECT_EQ(encode_error("rcl_interfaces/msg/IntegerRange", "{from_value: -9223372036854775808}"),
            "");
  EXPECT_EQ(encode_error("rcl_interfaces/msg/IntegerRange", "{from_value: -9223372036854775809}"),
            "from_value: -9223372036854775809 is out of range for int64");
}

TEST(CodecErrors, BoundsAndFixedLengths) {
  EXPECT_EQ(encode_error("rcl_interfaces/msg/ParameterDescriptor",
                         "{floating_point_range: [{from_value: 0}, {from_value: 1}]}"),
            "floating_point_range: 2 elements exceed the bound of 1");
  EXPECT_EQ(encode_error("geometry_msgs/msg/PoseWithCovariance", "{covariance: [1, 2, 3]}"),
            "covariance: expected 36 elements, got 3");
  const std::string long_name(257, 'n');
  EXPECT_EQ(encode_error("rmw_dds_common/msg/NodeEntitiesInfo",
                         ("{node_name: " + long_name + "}").c_str()),
            "node_name: string of 257 bytes is longer than its bound 256");
  EXPECT_EQ(encode_error("rmw_dds_common/msg/NodeEntitiesInfo",
                         ("{node_name: " + std::string(256, 'n') + "}").c_str()),
            "");
}

TEST(CodecErrors, TruncatedBytes) {
  const auto& twist = type("geometry_msgs/msg/Twist");
  std::vector<uint8_t> bytes = encode(twist, YAML::Load("{linear: {x: 1}}"));
  bytes.resize(bytes.size() - 1);
  EXPECT_EQ(decode_error("geometry_msgs/msg/Twist", bytes),
            "angular.z: truncated: a value needs 8 bytes, only 7 left");
  EXPECT_EQ(decode_error("geometry_msgs/msg/Twist", {0x00, 0x01}),
            "message: the sample has 2 bytes, fewer than the 4-byte encapsulation header");
  EXPECT_EQ(decode_error("geometry_msgs/msg/Twist", {0x00, 0x03, 0x00, 0x00}),
            "message: unsupported encapsulation 0 3, expected CDR_LE (0 1) or CDR_BE (0 0)");
  // Every prefix of a real sample is rejected, never read past.
  const auto& marker = type("visualization_msgs/msg/Marker");
  const std::vector<uint8_t> full = encode(
      marker, YAML::Load("{ns: a, points: [{x: 1}], text: hello, mesh_file: {data: [1, 2]}}"));
  for (size_t size = 0; size < full.size(); ++size) {
    const std::vector<uint8_t> prefix(full.begin(), full.begin() + size);
    EXPECT_THROW(decode(marker, prefix.data(), prefix.size()), CodecError) << size;
  }
  EXPECT_NO_THROW(decode(marker, full.data(), full.size()));
}

TEST(CodecErrors, SequenceLongerThanTheBytesLeft) {
  // LaserScan with ranges claiming 1000000 floats and 8 bytes after the count.
  const auto& scan = type("sensor_msgs/msg/LaserScan");
  std::vector<uint8_t> bytes = encode(scan, YAML::Load("{ranges: [1, 2]}"));
  // The ranges count sits after the header (8 + 4 + 1 aligned to 16) and 7 floats: at body
  // offset 44.
  const size_t count_offset = 4 + 44;
  ASSERT_EQ(bytes[count_offset], 2);
  bytes[count_offset] = 0x40;
  bytes[count_offset + 1] = 0x42;
  bytes[count_offset + 2] = 0x0f;
  EXPECT_EQ(decode_error("sensor_msgs/msg/LaserScan", bytes),
            "ranges: sequence length 1000000 needs at least 4000000 bytes, only 12 left");
}

TEST(CodecErrors, StringLongerThanTheBytesLeft) {
  std::vector<uint8_t> bytes = encode(type("std_msgs/msg/String"), YAML::Load("{data: abc}"));
  bytes[4] = 200;
  EXPECT_EQ(decode_error("std_msgs/msg/String", bytes),
            "data: truncated: the string needs 200 bytes, only 4 left");
}

TEST(CodecErrors, BooleanOtherThanZeroOrOne) {
  std::vector<uint8_t> bytes =
      encode(type("rcl_interfaces/msg/SetParametersResult"), YAML::Load("{}"));
  bytes[4] = 2;
  EXPECT_EQ(decode_error("rcl_interfaces/msg/SetParametersResult", bytes),
            "successful: boolean byte is 2, expected 0 or 1");
}

TEST(CodecErrors, ToYamlRejectsTheSameInput) {
  const std::vector<uint8_t> bytes = {0x00, 0x01, 0x00, 0x00, 0x01};
  EXPECT_THROW(
      veer::introspection::to_yaml(type("std_msgs/msg/String"), bytes.data(), bytes.size()),
      CodecError);
}

TEST(CodecErrors, AcceptedSpellings) {
  EXPECT_EQ(
      encode_error("visualization_msgs/msg/Marker", "{frame_locked: yes, id: 0x10, type: -3}"), "");
  EXPECT_EQ(encode_error("geometry_msgs/msg/Point", "{x: .nan, y: -.inf, z: 7}"), "");
  EXPECT_EQ(encode_error("rcl_interfaces/msg/ParameterValue", "{byte_array_value: [0, 255, a]}"),
            "");
  EXPECT_EQ(encode_error("rcl_interfaces/msg/ParameterValue", "{byte_array_value: [256]}"),
            "byte_array_value[0]: 256 is out of range for a byte");
}

}  // namespace
