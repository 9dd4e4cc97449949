// Per-type helpers over the fastddsgen type support named by veer::MessageTraits.
#pragma once

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <vector>
#include <veer_interfaces/message_traits.hpp>

namespace veer::detail {

/// The one PubSubType instance of T in this process.
template <class T>
typename MessageTraits<T>::PubSubType& type_support() {
  static typename MessageTraits<T>::PubSubType instance;
  return instance;
}

template <class T>
uint32_t max_size_hint() {
  return type_support<T>().m_typeSize;
}

/// Deserializes CDR `bytes` (encapsulation header included) into `out`; false on bad data.
template <class T>
bool deserialize(const std::vector<uint8_t>& bytes, T& out) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload;
  payload.data = const_cast<uint8_t*>(bytes.data());
  payload.length = static_cast<uint32_t>(bytes.size());
  payload.max_size = payload.length;
  bool ok = false;
  try {
    ok = type_support<T>().deserialize(&payload, &out);
  } catch (...) {
    ok = false;
  }
  payload.data = nullptr;  // not owned
  return ok;
}

/// Serializes `msg` to CDR bytes with the encapsulation header.
template <class T>
std::vector<uint8_t> serialize(const T& msg) {
  auto& ts = type_support<T>();
  const uint32_t size = ts.getSerializedSizeProvider(const_cast<T*>(&msg))();
  eprosima::fastrtps::rtps::SerializedPayload_t payload(size);
  ts.serialize(const_cast<T*>(&msg), &payload);
  return std::vector<uint8_t>(payload.data, payload.data + payload.length);
}

}  // namespace veer::detail
