// Quality of service, in the terms of ROS 2's rmw profiles, and the profiles Veer uses.
//
// Each topic's QoS comes from one place: the profile constants below. The DDS mapping is in
// qos.cpp (to_writer_qos / to_reader_qos) and follows rmw_fastrtps.
#pragma once

#include <cstddef>
#include <string>

#include "veer_runtime/time.hpp"

namespace eprosima::fastdds::dds {
class DataWriterQos;
class DataReaderQos;
}  // namespace eprosima::fastdds::dds

namespace veer {

enum class History { KeepLast, KeepAll };
enum class Reliability { Reliable, BestEffort };
enum class Durability { Volatile, TransientLocal };

/// A QoS profile. Durations of zero mean "infinite" (the rmw default).
struct QoS {
  History history{History::KeepLast};
  std::size_t depth{10};
  Reliability reliability{Reliability::Reliable};
  Durability durability{Durability::Volatile};
  Duration lifespan{};
  Duration deadline{};

  QoS& keep_last(std::size_t d) {
    history = History::KeepLast;
    depth = d;
    return *this;
  }
  QoS& keep_all() {
    history = History::KeepAll;
    return *this;
  }
  QoS& reliable() {
    reliability = Reliability::Reliable;
    return *this;
  }
  QoS& best_effort() {
    reliability = Reliability::BestEffort;
    return *this;
  }
  QoS& transient_local() {
    durability = Durability::TransientLocal;
    return *this;
  }
  QoS& durability_volatile() {
    durability = Durability::Volatile;
    return *this;
  }

  bool operator==(const QoS& o) const {
    return history == o.history && depth == o.depth && reliability == o.reliability &&
           durability == o.durability && lifespan == o.lifespan && deadline == o.deadline;
  }

  /// "reliable, volatile, keep_last 10" for logs and `veer topic info`.
  std::string to_string() const;

  /// True when a writer with `offered` QoS matches a reader with `requested` QoS under the
  /// DDS request-versus-offered rules for reliability and durability.
  static bool compatible(const QoS& offered, const QoS& requested);
};

/// The profiles of rmw/qos_profiles.h (Jazzy) and the conventions of tf2_ros, rcl and Nav2.
namespace qos {
/// rmw_qos_profile_default: reliable, volatile, keep last 10.
inline QoS default_profile() { return QoS{}; }
/// rmw_qos_profile_sensor_data: best effort, volatile, keep last 5.
inline QoS sensor_data() { return QoS{}.best_effort().keep_last(5); }
/// rmw_qos_profile_services_default: reliable, volatile, keep last 10.
inline QoS services_default() { return QoS{}; }
/// rmw_qos_profile_parameters: reliable, volatile, keep last 1000.
inline QoS parameters() { return QoS{}.keep_last(1000); }
/// rmw_qos_profile_parameter_events: reliable, volatile, keep last 1000.
inline QoS parameter_events() { return QoS{}.keep_last(1000); }
/// Latched topics such as /map and the costmaps: reliable, transient local, depth 1.
inline QoS map() { return QoS{}.transient_local().keep_last(1); }
/// tf2_ros DynamicBroadcasterQoS: reliable, volatile, depth 100.
inline QoS tf() { return QoS{}.keep_last(100); }
/// tf2_ros StaticBroadcasterQoS: reliable, transient local, depth 1.
inline QoS tf_static() { return QoS{}.transient_local().keep_last(1); }
/// /clock as rclcpp's ClockQoS: best effort, volatile, depth 1.
inline QoS clock() { return QoS{}.best_effort().keep_last(1); }
/// /rosout as rcl: reliable, transient local, depth 1000, lifespan 10 s.
inline QoS rosout() {
  QoS q = QoS{}.transient_local().keep_last(1000);
  q.lifespan = Duration::from_seconds(10.0);
  return q;
}
/// ros_discovery_info writer: reliable, transient local, keep last 1.
inline QoS discovery_info() { return QoS{}.transient_local().keep_last(1); }
}  // namespace qos

/// Fills DDS QoS as rmw_fastrtps does: history, reliability, durability, lifespan, deadline;
/// data sharing off; preallocated-with-realloc history memory.
void to_writer_qos(const QoS& q, eprosima::fastdds::dds::DataWriterQos& out);
void to_reader_qos(const QoS& q, eprosima::fastdds::dds::DataReaderQos& out);

}  // namespace veer
