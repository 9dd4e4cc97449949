// Checks shared by the generated per-type tests (all_types_test.cpp).
#pragma once

#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "veer_interfaces/dynamic_message.hpp"
#include "veer_interfaces/message_traits.hpp"
#include "veer_interfaces/type_registry.hpp"

namespace veer::testing {

// The bytes fastddsgen's PubSubType writes for a message, header included.
template <class T>
std::vector<uint8_t> serialize(const T& message) {
  typename MessageTraits<T>::PubSubType type;
  T copy = message;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&copy)());
  EXPECT_TRUE(type.serialize(&copy, &payload));
  return std::vector<uint8_t>(payload.data, payload.data + payload.length);
}

// A message read back by fastddsgen's PubSubType.
template <class T>
T deserialize(const std::vector<uint8_t>& bytes) {
  typename MessageTraits<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<uint32_t>(bytes.size());
  T message;
  EXPECT_TRUE(type.deserialize(&payload, &message));
  return message;
}

// The registry entry of a generated type, checked against its traits.
template <class T>
const introspection::TypeDescription& description() {
  const introspection::TypeDescription* type = introspection::find_type(MessageTraits<T>::ros_name);
  EXPECT_NE(type, nullptr) << MessageTraits<T>::ros_name;
  if (type == nullptr) {
    throw std::runtime_error("type not in the registry");
  }
  EXPECT_EQ(type->dds_name, MessageTraits<T>::dds_name);
  EXPECT_EQ(type->type_hash, MessageTraits<T>::type_hash);
  EXPECT_EQ(introspection::find_type(MessageTraits<T>::dds_name), type);
  return *type;
}

// Serializing and deserializing with fastddsgen gives the same message;
// differs_from_default is false only for messages without fields.
template <class T>
void check_round_trip(const T& sample, bool differs_from_default) {
  static_assert(is_message_v<T>);
  const std::vector<uint8_t> bytes = serialize(sample);
  ASSERT_GE(bytes.size(), 5u);
  EXPECT_EQ(bytes[0], 0x00);
  EXPECT_EQ(bytes[1], 0x01);
  EXPECT_TRUE(deserialize<T>(bytes) == sample);
  if (differs_from_default) {
    EXPECT_FALSE(deserialize<T>(bytes) == T()) << "the sample should differ from the default";
  }
}

// The registry codec writes the bytes fastddsgen writes for the same values,
// decode reads them back to the same values, and to_yaml can print them.
template <class T>
void check_codec(const T& sample, const char* yaml) {
  const introspection::TypeDescription& type = description<T>();
  const std::vector<uint8_t> expected = serialize(sample);
  EXPECT_EQ(introspection::encode(type, YAML::Load(yaml)), expected) << yaml;
  const YAML::Node decoded = introspection::decode(type, expected.data(), expected.size());
  EXPECT_EQ(introspection::encode(type, decoded), expected);
  EXPECT_FALSE(introspection::to_yaml(type, expected.data(), expected.size()).empty());
}

// Encoding no values gives fastddsgen's default-constructed message, whose
// constructor applies the same @default values.
template <class T>
void check_defaults() {
  const introspection::TypeDescription& type = description<T>();
  EXPECT_EQ(introspection::encode(type, YAML::Node()), serialize(T()));
  EXPECT_EQ(introspection::encode(type, YAML::Load("{}")), serialize(T()));
}

}  // namespace veer::testing
