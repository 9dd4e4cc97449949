// to_yaml prints messages as `ros2 topic echo` does. The expected texts were
// produced with PyYAML 6 from the values rclpy would hold, the way
// rosidl_runtime_py's message_to_yaml prints them.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "veer_interfaces/dynamic_message.hpp"

namespace {

using veer::introspection::encode;
using veer::introspection::find_type;
using veer::introspection::YamlOptions;

// Encodes values of a type and prints them back with to_yaml.
std::string echo(const char* type_name, const std::string& values,
                 const YamlOptions& options = {}) {
  const auto* type = find_type(type_name);
  EXPECT_NE(type, nullptr) << type_name;
  const std::vector<uint8_t> bytes = encode(*type, YAML::Load(values));
  return veer::introspection::to_yaml(*type, bytes.data(), bytes.size(), options);
}

std::string echo_string(const std::string& data) {
  YAML::Node values;
  values["data"] = data;
  const auto* type = find_type("std_msgs/msg/String");
  const std::vector<uint8_t> bytes = encode(*type, values);
  return veer::introspection::to_yaml(*type, bytes.data(), bytes.size());
}

const char* const kScan =
    "{header: {frame_id: laser}, angle_min: -1.5707963267948966, angle_max: 1.5707963267948966,"
    " angle_increment: 0.01, scan_time: 0.1, range_min: 0.05, range_max: 30,"
    " ranges: [1.0, 0.1, .inf, .nan]}";

const char* const kPath =
    "{header: {stamp: {sec: 1, nanosec: 2}, frame_id: map},"
    " poses: [{header: {stamp: {sec: 3, nanosec: 4}}, pose: {position: {x: 1, y: 2}}}]}";

TEST(YamlOutput, Twist) {
  EXPECT_EQ(echo("geometry_msgs/msg/Twist", "{linear: {x: 1, y: -0.5}, angular: {z: 0.1}}"),
            "linear:\n  x: 1.0\n  y: -0.5\n  z: 0.0\nangular:\n  x: 0.0\n  y: 0.0\n  z: 0.1\n");
}

TEST(YamlOutput, SequenceOfMessagesInsideAMapping) {
  EXPECT_EQ(
      echo("tf2_msgs/msg/TFMessage",
           "{transforms: [{header: {stamp: {sec: 1, nanosec: 2}, frame_id: odom},"
           " child_frame_id: base_link, transform: {translation: {x: 1, y: 2, z: 3}}}]}"),
      "transforms:\n- header:\n    stamp:\n      sec: 1\n      nanosec: 2\n    frame_id: odom\n"
      "  child_frame_id: base_link\n  transform:\n    translation:\n      x: 1.0\n      y: 2.0\n"
      "      z: 3.0\n    rotation:\n      x: 0.0\n      y: 0.0\n      z: 0.0\n      w: 1.0\n");
}

TEST(YamlOutput, Float32ValuesPrintAsTheirDoubleValue) {
  EXPECT_EQ(echo("sensor_msgs/msg/LaserScan", kScan),
            "header:\n  stamp:\n    sec: 0\n    nanosec: 0\n  frame_id: laser\n"
            "angle_min: -1.5707963705062866\nangle_max: 1.5707963705062866\n"
            "angle_increment: 0.009999999776482582\ntime_increment: 0.0\n"
            "scan_time: 0.10000000149011612\nrange_min: 0.05000000074505806\nrange_max: 30.0\n"
            "ranges:\n- 1.0\n- 0.10000000149011612\n- .inf\n- .nan\nintensities: []\n");
}

TEST(YamlOutput, FlowStyleOnlyChangesSequences) {
  YamlOptions flow;
  flow.flow_style = true;
  EXPECT_EQ(echo("sensor_msgs/msg/LaserScan", kScan, flow),
            "header:\n  stamp:\n    sec: 0\n    nanosec: 0\n  frame_id: laser\n"
            "angle_min: -1.5707963705062866\nangle_max: 1.5707963705062866\n"
            "angle_increment: 0.009999999776482582\ntime_increment: 0.0\n"
            "scan_time: 0.10000000149011612\nrange_min: 0.05000000074505806\nrange_max: 30.0\n"
            "ranges: [1.0, 0.10000000149011612, .inf, .nan]\nintensities: []\n");
  EXPECT_EQ(
      echo("nav_msgs/msg/Path", kPath, flow),
      "header:\n  stamp:\n    sec: 1\n    nanosec: 2\n  frame_id: map\n"
      "poses: [{header: {stamp: {sec: 3, nanosec: 4}, frame_id: ''}, pose: {position: {x: 1.0,"
      " y: 2.0, z: 0.0}, orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}}}]\n");
}

TEST(YamlOutput, BlockSequenceOfMessages) {
  EXPECT_EQ(
      echo("nav_msgs/msg/Path", kPath),
      "header:\n  stamp:\n    sec: 1\n    nanosec: 2\n  frame_id: map\nposes:\n- header:\n"
      "    stamp:\n      sec: 3\n      nanosec: 4\n    frame_id: ''\n  pose:\n    position:\n"
      "      x: 1.0\n      y: 2.0\n      z: 0.0\n    orientation:\n      x: 0.0\n      y: 0.0\n"
      "      z: 0.0\n      w: 1.0\n");
}

TEST(YamlOutput, StringsAreQuotedAsPyYamlQuotesThem) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "data: ''\n"},
      {"true", "data: 'true'\n"},
      {"1.5", "data: '1.5'\n"},
      {"a: b", "data: 'a: b'\n"},
      {"odom", "data: odom\n"},
      {"it's", "data: it's\n"},
      {"- x", "data: '- x'\n"},
      {"#c", "data: '#c'\n"},
      {"tab\there", "data: \"tab\\there\"\n"},
      {"h\xc3\xa9llo", "data: h\xc3\xa9llo\n"},
      {"line1\nline2", "data: 'line1\n\n  line2'\n"},
      {"null", "data: 'null'\n"},
      {"2024-01-01", "data: '2024-01-01'\n"},
      {" lead", "data: ' lead'\n"},
      {"0x1F", "data: '0x1F'\n"},
      {"1e5", "data: 1e5\n"},
      {"0777", "data: '0777'\n"},
      {"~", "data: '~'\n"},
      {"<<", "data: '<<'\n"},
      {"ok: ", "data: 'ok: '\n"},
      {"a,b", "data: a,b\n"},
      {"[x]", "data: '[x]'\n"},
      {"x:y", "data: x:y\n"},
      {"@at", "data: '@at'\n"},
      {"No", "data: 'No'\n"},
      {"...", "data: '...'\n"},
      {"-", "data: '-'\n"},
      {"-1", "data: '-1'\n"},
      {".5", "data: '.5'\n"},
      {"1_000", "data: '1_000'\n"},
      {std::string("\xc3\xa9\0", 3), "data: \"\xc3\xa9\\0\"\n"},
  };
  for (const auto& [text, expected] : cases) {
    EXPECT_EQ(echo_string(text), expected) << text;
  }
}

TEST(YamlOutput, FloatsUsePythonRepr) {
  EXPECT_EQ(echo("geometry_msgs/msg/Point", "{x: 1e16, y: 1e-5, z: 123456789.123}"),
            "x: 1.0e+16\ny: 1.0e-05\nz: 123456789.123\n");
  EXPECT_EQ(echo("geometry_msgs/msg/Point", "{x: 0.0001, y: 1e15, z: -0.0}"),
            "x: 0.0001\ny: 1000000000000000.0\nz: -0.0\n");
  EXPECT_EQ(echo("geometry_msgs/msg/Point", "{x: 1.5e300, y: 5e-324, z: -.inf}"),
            "x: 1.5e+300\ny: 5.0e-324\nz: -.inf\n");
}

TEST(YamlOutput, BytesPrintAsCharactersAndEmptySequencesAsBrackets) {
  EXPECT_EQ(
      echo("rcl_interfaces/msg/ParameterValue",
           "{byte_array_value: [1, 65], bool_array_value: [true], string_array_value: [x, '']}"),
      "type: 0\nbool_value: false\ninteger_value: 0\ndouble_value: 0.0\nstring_value: ''\n"
      "byte_array_value:\n- \"\\x01\"\n- A\nbool_array_value:\n- true\n"
      "integer_array_value: []\ndouble_array_value: []\nstring_array_value:\n- x\n- ''\n");
}

TEST(YamlOutput, EmptyMessage) { EXPECT_EQ(echo("std_msgs/msg/Empty", "{}"), "{}\n"); }

TEST(YamlOutput, NoArrAbbreviatesArraysAndSequences) {
  YamlOptions options;
  options.no_arr = true;
  const std::string laser = echo("sensor_msgs/msg/LaserScan", "{ranges: [1, 2, 3]}", options);
  EXPECT_NE(laser.find("ranges: '<sequence type: float, length: 3>'\n"
                       "intensities: '<sequence type: float, length: 0>'\n"),
            std::string::npos)
      << laser;
  const std::string pose = echo("geometry_msgs/msg/PoseWithCovariance", "{}", options);
  EXPECT_NE(pose.find("covariance: '<array type: double[36]>'\n"), std::string::npos) << pose;
  const std::string descriptor = echo("rcl_interfaces/msg/ParameterDescriptor", "{}", options);
  EXPECT_NE(descriptor.find("floating_point_range: '<sequence type: "
                            "rcl_interfaces/msg/FloatingPointRange[1], length: 0>'\n"),
            std::string::npos)
      << descriptor;
}

TEST(YamlOutput, NoStrAndTruncateLength) {
  YamlOptions no_str;
  no_str.no_str = true;
  EXPECT_EQ(echo("std_msgs/msg/String", "{data: odom}", no_str), "data: '<string length: <4>>'\n");
  YamlOptions truncate;
  truncate.truncate_length = 2;
  EXPECT_EQ(echo("std_msgs/msg/String", "{data: abcdef}", truncate), "data: ab...\n");
  const std::string laser = echo("sensor_msgs/msg/LaserScan", "{ranges: [1, 2, 3]}", truncate);
  EXPECT_NE(laser.find("ranges:\n- 1.0\n- 2.0\n- '...'\nintensities: []\n"), std::string::npos)
      << laser;
}

TEST(YamlOutput, BigEndianSamplesAreAccepted) {
  // TwistStamped {stamp 10 s / 20 ns, frame_id "odom", twist.linear.x 1.0} in CDR_BE.
  std::vector<uint8_t> bytes = {0x00, 0x00, 0x00, 0x00, 0,   0,   0, 10, 0, 0, 0, 20, 0, 0,
                                0,    5,    'o',  'd',  'o', 'm', 0, 0,  0, 0, 0, 0,  0, 0};
  const std::vector<uint8_t> one = {0x3f, 0xf0, 0, 0, 0, 0, 0, 0};
  bytes.insert(bytes.end(), one.begin(), one.end());
  bytes.insert(bytes.end(), 40, 0);
  const auto* type = find_type("geometry_msgs/msg/TwistStamped");
  EXPECT_EQ(veer::introspection::to_yaml(*type, bytes.data(), bytes.size()),
            "header:\n  stamp:\n    sec: 10\n    nanosec: 20\n  frame_id: odom\ntwist:\n  linear:\n"
            "    x: 1.0\n    y: 0.0\n    z: 0.0\n  angular:\n    x: 0.0\n    y: 0.0\n    z: 0.0\n");
}

TEST(YamlOutput, DecodeGivesNumbersAndStringsAsScalars) {
  const auto* type = find_type("geometry_msgs/msg/TwistStamped");
  const auto bytes =
      encode(*type, YAML::Load("{header: {frame_id: odom}, twist: {linear: {x: 2.5}}}"));
  const YAML::Node node = veer::introspection::decode(*type, bytes.data(), bytes.size());
  EXPECT_EQ(node["header"]["frame_id"].as<std::string>(), "odom");
  EXPECT_DOUBLE_EQ(node["twist"]["linear"]["x"].as<double>(), 2.5);
  EXPECT_EQ(node["header"]["stamp"]["sec"].as<int>(), 0);
}

}  // namespace
