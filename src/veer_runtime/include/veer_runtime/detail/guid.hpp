// Conversions between Fast DDS GUIDs and the 16-byte gids of ROS 2 Jazzy.
#pragma once

#include <fastdds/rtps/common/Guid.h>
#include <fastdds/rtps/common/InstanceHandle.h>

#include <cstring>

#include "veer_runtime/intra_process.hpp"

namespace veer::detail {

inline Gid to_gid(const eprosima::fastrtps::rtps::GUID_t& guid) {
  Gid g{};
  std::memcpy(g.data(), guid.guidPrefix.value, 12);
  std::memcpy(g.data() + 12, guid.entityId.value, 4);
  return g;
}

inline Gid to_gid(const eprosima::fastrtps::rtps::InstanceHandle_t& handle) {
  eprosima::fastrtps::rtps::GUID_t guid;
  eprosima::fastrtps::rtps::iHandle2GUID(guid, handle);
  return to_gid(guid);
}

inline eprosima::fastrtps::rtps::GUID_t to_guid(const Gid& g) {
  eprosima::fastrtps::rtps::GUID_t guid;
  std::memcpy(guid.guidPrefix.value, g.data(), 12);
  std::memcpy(guid.entityId.value, g.data() + 12, 4);
  return guid;
}

/// "01.0f.ab...": the form `ros2 topic info -v` prints.
inline std::string gid_to_string(const Gid& g) {
  static const char* hex = "0123456789abcdef";
  std::string s;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (i) s += '.';
    s += hex[g[i] >> 4];
    s += hex[g[i] & 0xf];
  }
  return s;
}

}  // namespace veer::detail
