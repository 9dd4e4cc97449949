#include "veer_runtime/detail/serialized_type.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstring>

namespace veer::detail {

using eprosima::fastrtps::rtps::SerializedPayload_t;

SerializedType::SerializedType(const std::string& dds_type_name, uint32_t max_size_hint) {
  setName(dds_type_name.c_str());
  m_typeSize = max_size_hint + 4;  // + encapsulation
  m_isGetKeyDefined = false;       // ROS 2 topics are unkeyed (NO_KEY)
  auto_fill_type_object(false);
  auto_fill_type_information(false);
}

bool SerializedType::serialize(void* data, SerializedPayload_t* payload) {
  auto* s = static_cast<OutgoingSample*>(data);
  if (s->typed != nullptr) {
    return s->typed_support->serialize(const_cast<void*>(s->typed), payload);
  }
  if (s->raw_size < 4 || payload->max_size < s->raw_size) return false;
  std::memcpy(payload->data, s->raw, s->raw_size);
  payload->length = static_cast<uint32_t>(s->raw_size);
  payload->encapsulation = (s->raw[1] & 0x01) ? CDR_LE : CDR_BE;
  return true;
}

bool SerializedType::deserialize(SerializedPayload_t* payload, void* data) {
  auto* s = static_cast<IncomingSample*>(data);
  s->bytes.assign(payload->data, payload->data + payload->length);
  return true;
}

std::function<uint32_t()> SerializedType::getSerializedSizeProvider(void* data) {
  auto* s = static_cast<OutgoingSample*>(data);
  if (s->typed != nullptr) {
    return s->typed_support->getSerializedSizeProvider(const_cast<void*>(s->typed));
  }
  const auto size = static_cast<uint32_t>(s->raw_size);
  return [size]() { return size; };
}

void* SerializedType::createData() { return new IncomingSample(); }

void SerializedType::deleteData(void* data) { delete static_cast<IncomingSample*>(data); }

bool SerializedType::getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) {
  return false;
}

}  // namespace veer::detail
