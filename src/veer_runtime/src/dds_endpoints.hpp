// The DDS side of request/reply endpoints in the rmw_fastrtps form, shared by services and by
// the services of actions: writers and readers with the services QoS and the type hash in
// their USER_DATA, and the conversions of RTPS sequence numbers and reader GUIDs.
#pragma once

#include <fastdds/rtps/common/Guid.h>
#include <fastdds/rtps/common/SequenceNumber.h>

#include <cstdint>
#include <string>

#include "veer_runtime/context.hpp"

namespace eprosima::fastdds::dds {
class DataWriter;
class DataWriterListener;
class DataReader;
class DataReaderListener;
}  // namespace eprosima::fastdds::dds

namespace veer::detail {

inline int64_t to_int64(const eprosima::fastrtps::rtps::SequenceNumber_t& s) {
  return (static_cast<int64_t>(s.high) << 32) | static_cast<int64_t>(s.low);
}

inline eprosima::fastrtps::rtps::SequenceNumber_t from_int64(int64_t v) {
  eprosima::fastrtps::rtps::SequenceNumber_t s;
  s.high = static_cast<int32_t>(v >> 32);
  s.low = static_cast<uint32_t>(v & 0xffffffff);
  return s;
}

/// rmw marks reader entity ids with bit 0x04 of the last byte.
inline bool is_reader_guid(const eprosima::fastrtps::rtps::GUID_t& g) {
  return (g.entityId.value[3] & 0x04) != 0;
}

/// A writer of `topic` with the services QoS, listening for publication matches; throws
/// veer::Error naming the topic when DDS refuses it.
eprosima::fastdds::dds::DataWriter* make_service_writer(
    Context& ctx, const std::string& topic, const std::string& type, const std::string& hash,
    uint32_t size, eprosima::fastdds::dds::DataWriterListener* listener);

/// A reader of `topic` with the services QoS, listening for data and subscription matches;
/// throws veer::Error naming the topic when DDS refuses it.
eprosima::fastdds::dds::DataReader* make_service_reader(
    Context& ctx, const std::string& topic, const std::string& type, const std::string& hash,
    uint32_t size, eprosima::fastdds::dds::DataReaderListener* listener);

}  // namespace veer::detail
