// Random and corrupted samples never escape the codec as anything but a
// CodecError, and never make it read past the buffer (run under ASan to see
// the latter).
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "veer_interfaces/dynamic_message.hpp"

namespace {

using veer::introspection::CodecError;

// Decodes and prints a sample; true if it was accepted, false if it was
// rejected with a CodecError. Any other exception fails the test.
bool accepted(const veer::introspection::TypeDescription& type, const std::vector<uint8_t>& bytes) {
  try {
    veer::introspection::decode(type, bytes.data(), bytes.size());
    veer::introspection::YamlOptions options;
    options.no_arr = bytes.size() % 2 == 0;
    veer::introspection::to_yaml(type, bytes.data(), bytes.size(), options);
    return true;
  } catch (const CodecError&) {
    return false;
  }
}

TEST(CodecRobustness, RandomBytesAreAcceptedOrRejectedCleanly) {
  std::mt19937 random(12345);
  for (const auto* type : veer::introspection::all_types()) {
    for (int round = 0; round < 100; ++round) {
      std::vector<uint8_t> bytes = {0x00, static_cast<uint8_t>(round % 2), 0x00, 0x00};
      const size_t length = random() % 96;
      for (size_t i = 0; i < length; ++i) {
        // Mostly small values, so lengths and counts are often plausible.
        bytes.push_back(static_cast<uint8_t>(random() % 4 == 0 ? random() : random() % 3));
      }
      EXPECT_NO_THROW(accepted(*type, bytes)) << type->ros_name;
    }
  }
}

TEST(CodecRobustness, CorruptedValidSamplesAreAcceptedOrRejectedCleanly) {
  std::mt19937 random(54321);
  const auto* marker = veer::introspection::find_type("visualization_msgs/msg/Marker");
  ASSERT_NE(marker, nullptr);
  const std::vector<uint8_t> valid = veer::introspection::encode(
      *marker, YAML::Load("{ns: a, points: [{x: 1}, {y: 2}], colors: [{r: 1}], text: hello,"
                          " texture: {format: png, data: [1, 2, 3]}, mesh_file: {data: [4]}}"));
  ASSERT_TRUE(accepted(*marker, valid));
  for (int round = 0; round < 2000; ++round) {
    std::vector<uint8_t> bytes = valid;
    const int flips = 1 + static_cast<int>(random() % 4);
    for (int i = 0; i < flips; ++i) {
      bytes[4 + random() % (bytes.size() - 4)] = static_cast<uint8_t>(random());
    }
    EXPECT_NO_THROW(accepted(*marker, bytes));
  }
}

}  // namespace
