#include "veer_runtime/qos.hpp"

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace veer {
namespace {

namespace dds = eprosima::fastdds::dds;

eprosima::fastrtps::Duration_t to_dds_duration(Duration d) {
  if (d.ns <= 0) return eprosima::fastrtps::c_TimeInfinite;
  return eprosima::fastrtps::Duration_t(static_cast<int32_t>(d.ns / 1000000000),
                                        static_cast<uint32_t>(d.ns % 1000000000));
}

template <class DdsQos>
void fill_common(const QoS& q, DdsQos& out) {
  out.history().kind =
      q.history == History::KeepLast ? dds::KEEP_LAST_HISTORY_QOS : dds::KEEP_ALL_HISTORY_QOS;
  out.history().depth = static_cast<int32_t>(q.depth == 0 ? 1 : q.depth);
  out.reliability().kind = q.reliability == Reliability::Reliable
                               ? dds::RELIABLE_RELIABILITY_QOS
                               : dds::BEST_EFFORT_RELIABILITY_QOS;
  out.durability().kind = q.durability == Durability::TransientLocal
                              ? dds::TRANSIENT_LOCAL_DURABILITY_QOS
                              : dds::VOLATILE_DURABILITY_QOS;
  out.lifespan().duration = to_dds_duration(q.lifespan);
  out.deadline().period = to_dds_duration(q.deadline);
  out.data_sharing().off();
  out.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
}

}  // namespace

std::string QoS::to_string() const {
  std::string s = reliability == Reliability::Reliable ? "reliable" : "best_effort";
  s += durability == Durability::TransientLocal ? ", transient_local" : ", volatile";
  s += history == History::KeepLast ? ", keep_last " + std::to_string(depth) : ", keep_all";
  if (lifespan.ns > 0) s += ", lifespan " + std::to_string(lifespan.seconds()) + " s";
  return s;
}

bool QoS::compatible(const QoS& offered, const QoS& requested) {
  if (offered.reliability == Reliability::BestEffort &&
      requested.reliability == Reliability::Reliable) {
    return false;
  }
  if (offered.durability == Durability::Volatile &&
      requested.durability == Durability::TransientLocal) {
    return false;
  }
  return true;
}

void to_writer_qos(const QoS& q, dds::DataWriterQos& out) {
  fill_common(q, out);
  out.publish_mode().kind = dds::SYNCHRONOUS_PUBLISH_MODE;
  if (q.reliability == Reliability::Reliable) {
    // A reliable writer blocks at most this long when its history is full (rmw uses 100 ms).
    out.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(0, 100000000);
  }
}

void to_reader_qos(const QoS& q, dds::DataReaderQos& out) { fill_common(q, out); }

}  // namespace veer
