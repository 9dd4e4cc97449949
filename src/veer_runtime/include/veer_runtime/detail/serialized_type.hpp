// The one DDS TopicDataType Veer registers per ROS type name. It carries either a typed sample
// (serialized by fastddsgen's PubSubType straight into the DDS payload) or raw CDR bytes, and
// always takes raw bytes on receive, so that a reader can drop samples of its own process before
// paying for deserialization and so that generic endpoints (`veer topic echo`) need no C++ type.
#pragma once

#include <cstdint>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <string>
#include <vector>

namespace veer::detail {

/// What a writer hands to DataWriter::write.
struct OutgoingSample {
  const void* typed{nullptr};                                     // a generated message object
  eprosima::fastdds::dds::TopicDataType* typed_support{nullptr};  // its PubSubType
  const uint8_t* raw{nullptr};                                    // or CDR bytes with header
  std::size_t raw_size{0};
};

/// What a reader takes: the CDR bytes of one sample, encapsulation header included.
struct IncomingSample {
  std::vector<uint8_t> bytes;
};

class SerializedType : public eprosima::fastdds::dds::TopicDataType {
 public:
  /// `dds_type_name` as on the wire; `max_size_hint` seeds the payload pool.
  SerializedType(const std::string& dds_type_name, uint32_t max_size_hint);

  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override;
  void deleteData(void* data) override;
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle,
              bool force_md5) override;
};

}  // namespace veer::detail
