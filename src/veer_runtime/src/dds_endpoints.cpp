#include "dds_endpoints.hpp"

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "veer_runtime/error.hpp"
#include "veer_runtime/qos.hpp"

namespace veer::detail {

namespace dds = eprosima::fastdds::dds;

dds::DataWriter* make_service_writer(Context& ctx, const std::string& topic,
                                     const std::string& type, const std::string& hash,
                                     uint32_t size, dds::DataWriterListener* listener) {
  dds::Topic* t = ctx.topic(topic, type, size);
  dds::DataWriterQos q = ctx.dds_publisher()->get_default_datawriter_qos();
  to_writer_qos(qos::services_default(), q);
  q.user_data().setValue(endpoint_user_data(hash));
  auto* w = ctx.dds_publisher()->create_datawriter(t, q, listener,
                                                   dds::StatusMask::publication_matched());
  if (w == nullptr) throw Error("cannot create the DDS writer of '" + topic + "'");
  return w;
}

dds::DataReader* make_service_reader(Context& ctx, const std::string& topic,
                                     const std::string& type, const std::string& hash,
                                     uint32_t size, dds::DataReaderListener* listener) {
  dds::Topic* t = ctx.topic(topic, type, size);
  dds::DataReaderQos q = ctx.dds_subscriber()->get_default_datareader_qos();
  to_reader_qos(qos::services_default(), q);
  q.user_data().setValue(endpoint_user_data(hash));
  auto* r = ctx.dds_subscriber()->create_datareader(
      t, q, listener, dds::StatusMask::data_available() << dds::StatusMask::subscription_matched());
  if (r == nullptr) throw Error("cannot create the DDS reader of '" + topic + "'");
  return r;
}

}  // namespace veer::detail
