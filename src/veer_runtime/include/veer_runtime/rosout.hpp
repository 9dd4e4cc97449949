// The process's /rosout writer (rcl_interfaces/Log, reliable, transient local, depth 1000,
// lifespan 10 s, as rcl creates it).
#pragma once

#include <mutex>
#include <string>

#include "veer_runtime/intra_process.hpp"
#include "veer_runtime/time.hpp"

namespace eprosima::fastdds::dds {
class DataWriter;
class Publisher;
}  // namespace eprosima::fastdds::dds

namespace veer {

class Context;

class RosoutWriter {
 public:
  void start(Context& context);
  void stop();
  void write(Time stamp, uint8_t level, const std::string& name, const std::string& msg,
             const std::string& file, const std::string& function, uint32_t line);
  /// The writer's gid (every node lists it as one of its writers), zero without DDS.
  Gid gid() const { return gid_; }

 private:
  std::mutex mutex_;
  eprosima::fastdds::dds::DataWriter* writer_{nullptr};
  eprosima::fastdds::dds::Publisher* publisher_{nullptr};
  Gid gid_{};
};

}  // namespace veer
