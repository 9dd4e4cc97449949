// The exact bytes of docs/ros2-interop.md, section 3, from fastddsgen's
// serializer and from the registry codec.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "geometry_msgs/msg/twist.hpp"
#include "geometry_msgs/msg/twist_stamped.hpp"
#include "rcl_interfaces/msg/parameter_value.hpp"
#include "type_check.hpp"

namespace {

using veer::introspection::encode;
using veer::introspection::find_type;

std::vector<uint8_t> le_double(double value) {
  std::vector<uint8_t> bytes(8);
  std::memcpy(bytes.data(), &value, 8);
  return bytes;
}

void append(std::vector<uint8_t>& out, const std::vector<uint8_t>& more) {
  out.insert(out.end(), more.begin(), more.end());
}

geometry_msgs::msg::Twist twist_one_to_six() {
  geometry_msgs::msg::Twist twist;
  twist.linear().x(1.0);
  twist.linear().y(2.0);
  twist.linear().z(3.0);
  twist.angular().x(4.0);
  twist.angular().y(5.0);
  twist.angular().z(6.0);
  return twist;
}

TEST(WireFormat, TwistIs52Bytes) {
  std::vector<uint8_t> expected = {0x00, 0x01, 0x00, 0x00};
  for (double v = 1.0; v <= 6.0; v += 1.0) {
    append(expected, le_double(v));
  }
  const std::vector<uint8_t> bytes = veer::testing::serialize(twist_one_to_six());
  EXPECT_EQ(bytes.size(), 52u);
  EXPECT_EQ(bytes, expected);
  EXPECT_EQ(encode(*find_type("geometry_msgs/msg/Twist"),
                   YAML::Load("{linear: {x: 1, y: 2, z: 3}, angular: {x: 4, y: 5, z: 6}}")),
            expected);
}

TEST(WireFormat, TwistStampedIs76BytesWithTheDocumentedOffsets) {
  geometry_msgs::msg::TwistStamped message;
  message.header().stamp().sec(10);
  message.header().stamp().nanosec(20);
  message.header().frame_id("odom");
  message.twist(twist_one_to_six());

  // Offsets are relative to the first byte after the 4-byte header.
  std::vector<uint8_t> expected = {0x00, 0x01, 0x00, 0x00};
  append(expected, {10, 0, 0, 0});            // sec @0
  append(expected, {20, 0, 0, 0});            // nanosec @4
  append(expected, {5, 0, 0, 0});             // length 5 @8
  append(expected, {'o', 'd', 'o', 'm', 0});  // "odom\0" @12
  append(expected, {0, 0, 0, 0, 0, 0, 0});    // padding to 24
  for (double v = 1.0; v <= 6.0; v += 1.0) {  // six doubles @24
    append(expected, le_double(v));
  }
  ASSERT_EQ(expected.size(), 76u);

  EXPECT_EQ(veer::testing::serialize(message), expected);
  EXPECT_EQ(
      encode(*find_type("geometry_msgs/msg/TwistStamped"),
             YAML::Load("{header: {stamp: {sec: 10, nanosec: 20}, frame_id: odom},"
                        " twist: {linear: {x: 1, y: 2, z: 3}, angular: {x: 4, y: 5, z: 6}}}")),
      expected);
}

// No type here has exactly "uint8 5; double 1.0". ParameterValue starts with
// "uint8 type; bool bool_value; int64 integer_value": the int64 after two
// single bytes shows the same 8-byte alignment from the body origin.
TEST(WireFormat, EightByteValueAfterOneByteIsAlignedToEight) {
  rcl_interfaces::msg::ParameterValue value;
  value.type(5);
  value.integer_value(1);
  const std::vector<uint8_t> bytes = veer::testing::serialize(value);
  const std::vector<uint8_t> start = {0x00, 0x01, 0x00, 0x00, 0x05, 0x00, 0x00, 0x00, 0x00, 0x00,
                                      0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00};
  ASSERT_GE(bytes.size(), start.size());
  EXPECT_EQ(std::vector<uint8_t>(bytes.begin(), bytes.begin() + start.size()), start);
  EXPECT_EQ(encode(*find_type("rcl_interfaces/msg/ParameterValue"),
                   YAML::Load("{type: 5, integer_value: 1}")),
            bytes);
}

TEST(WireFormat, EmptyMessageIsOneByte) {
  const std::vector<uint8_t> expected = {0x00, 0x01, 0x00, 0x00, 0x00};
  EXPECT_EQ(encode(*find_type("std_msgs/msg/Empty"), YAML::Load("{}")), expected);
}

TEST(WireFormat, EmptyStringIsLengthOneAndNul) {
  const std::vector<uint8_t> expected = {0x00, 0x01, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x00};
  EXPECT_EQ(encode(*find_type("std_msgs/msg/String"), YAML::Load("{data: ''}")), expected);
}

TEST(WireFormat, GidIsSixteenRawBytes) {
  const auto bytes =
      encode(*find_type("rmw_dds_common/msg/Gid"),
             YAML::Load("{data: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 0, 1, 193]}"));
  const std::vector<uint8_t> expected = {0x00, 0x01, 0x00, 0x00, 1,  2,  3, 4, 5, 6,
                                         7,    8,    9,    10,   11, 12, 0, 0, 1, 193};
  EXPECT_EQ(bytes, expected);
}

}  // namespace
