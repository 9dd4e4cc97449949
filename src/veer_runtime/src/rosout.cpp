#include "veer_runtime/rosout.hpp"

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <rcl_interfaces/msg/log.hpp>

#include "veer_runtime/context.hpp"
#include "veer_runtime/detail/guid.hpp"
#include "veer_runtime/detail/serialized_type.hpp"
#include "veer_runtime/detail/typed.hpp"
#include "veer_runtime/names.hpp"

namespace veer {

namespace dds = eprosima::fastdds::dds;
using Log = rcl_interfaces::msg::Log;

void RosoutWriter::start(Context& context) {
  std::lock_guard<std::mutex> lock(mutex_);
  dds::Topic* topic = context.topic(names::topic_to_dds("/rosout"), MessageTraits<Log>::dds_name,
                                    detail::max_size_hint<Log>());
  dds::DataWriterQos wqos = context.dds_publisher()->get_default_datawriter_qos();
  to_writer_qos(qos::rosout(), wqos);
  wqos.user_data().setValue(endpoint_user_data(MessageTraits<Log>::type_hash));
  writer_ =
      context.dds_publisher()->create_datawriter(topic, wqos, nullptr, dds::StatusMask::none());
  if (writer_ != nullptr) gid_ = detail::to_gid(writer_->guid());
  publisher_ = context.dds_publisher();
}

void RosoutWriter::stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (writer_ != nullptr && publisher_ != nullptr) publisher_->delete_datawriter(writer_);
  writer_ = nullptr;
}

void RosoutWriter::write(Time stamp, uint8_t level, const std::string& name, const std::string& msg,
                         const std::string& file, const std::string& function, uint32_t line) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (writer_ == nullptr) return;
  Log log;
  log.stamp().sec(stamp.sec());
  log.stamp().nanosec(stamp.nanosec());
  log.level(level);
  log.name(name);
  log.msg(msg);
  log.file(file);
  log.function(function);
  log.line(line);
  detail::OutgoingSample sample;
  sample.typed = &log;
  sample.typed_support = &detail::type_support<Log>();
  writer_->write(&sample);
}

}  // namespace veer
