// The process-wide runtime: one DDS DomainParticipant shared by every component of the process
// (as one rcl context in ROS 2 Jazzy), its executor, the intra-process registry, the ROS graph
// (ros_discovery_info) and /rosout.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "veer_runtime/clock.hpp"
#include "veer_runtime/executor.hpp"
#include "veer_runtime/qos.hpp"

namespace eprosima::fastdds::dds {
class DomainParticipant;
class DomainParticipantQos;
class Publisher;
class Subscriber;
class Topic;
}  // namespace eprosima::fastdds::dds
namespace eprosima::fastrtps::rtps {
struct GUID_t;
}

namespace veer {

class Graph;
class IntraProcess;
class RosoutWriter;

enum class DiscoveryRange { Off, Localhost, Subnet, SystemDefault };

/// How the process joins DDS. from_environment() reads the variables ROS 2 reads.
struct ContextOptions {
  /// ROS_DOMAIN_ID; 0 when unset or empty.
  int domain_id{0};
  /// ROS_AUTOMATIC_DISCOVERY_RANGE (ROS_LOCALHOST_ONLY=1 forces Localhost).
  DiscoveryRange discovery_range{DiscoveryRange::Subnet};
  /// ROS_STATIC_PEERS, ';'-separated addresses.
  std::vector<std::string> static_peers;
  /// VEER_SHARED_MEMORY=1 adds the shared-memory transport (not towards ROS 2 Jazzy: see
  /// docs/ros2.md); UDPv4 only by default.
  bool shared_memory{false};
  /// False runs without DDS at all: intra-process delivery only (fast lockstep runs).
  bool dds_enabled{true};
  /// The enclave announced in the participant USER_DATA ("enclave=/;").
  std::string enclave{"/"};
  /// A user's FASTRTPS_DEFAULT_PROFILES_FILE: its transports are kept rather than replaced.
  std::string profiles_file;

  /// Reads the environment; throws veer::Error naming the variable on a bad value.
  static ContextOptions from_environment();
  /// Parses ROS_DOMAIN_ID's value; throws veer::Error when not an integer in [0, 232].
  static int parse_domain_id(const std::string& text);
  static DiscoveryRange parse_discovery_range(const std::string& text);
};

class Context : public std::enable_shared_from_this<Context> {
 public:
  /// Creates the participant; throws veer::Error when DDS refuses.
  static std::shared_ptr<Context> create(const ContextOptions& options);
  static std::shared_ptr<Context> create() { return create(ContextOptions::from_environment()); }
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  const ContextOptions& options() const { return options_; }
  Executor& executor() { return executor_; }
  const std::shared_ptr<TimeSource>& time_source() const { return time_source_; }
  IntraProcess& intra_process() { return *intra_; }
  Graph& graph() { return *graph_; }
  RosoutWriter& rosout() { return *rosout_; }
  bool dds_enabled() const { return participant_ != nullptr; }

  /// DDS access for endpoints. Each returns nullptr when DDS is disabled.
  eprosima::fastdds::dds::DomainParticipant* participant() const { return participant_; }
  eprosima::fastdds::dds::Publisher* dds_publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* dds_subscriber() const { return subscriber_; }
  /// Finds or creates the DDS topic `dds_topic` of type `dds_type`, registering the type once.
  /// Throws veer::Error when the topic exists with another type.
  eprosima::fastdds::dds::Topic* topic(const std::string& dds_topic, const std::string& dds_type,
                                       uint32_t max_size_hint);
  /// The participant's GUID as the 16-byte Jazzy gid.
  std::vector<uint8_t> participant_gid() const;
  /// True when the GUID belongs to this process's participant.
  bool is_own_guid(const eprosima::fastrtps::rtps::GUID_t& guid) const;

 private:
  explicit Context(const ContextOptions& options);
  void create_participant();

  ContextOptions options_;
  Executor executor_;
  std::shared_ptr<TimeSource> time_source_;
  eprosima::fastdds::dds::DomainParticipant* participant_{nullptr};
  eprosima::fastdds::dds::Publisher* publisher_{nullptr};
  eprosima::fastdds::dds::Subscriber* subscriber_{nullptr};
  std::mutex topics_mutex_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::map<std::string, uint32_t> registered_types_;
  std::unique_ptr<IntraProcess> intra_;
  std::unique_ptr<Graph> graph_;
  std::unique_ptr<RosoutWriter> rosout_;
};

/// Sets the transports and discovery locators of `options` on `qos`, as ROS 2 Jazzy's
/// rmw_fastrtps does for the discovery range: UDPv4 only (plus shared memory by option);
/// LOCALHOST and OFF listen on 127.0.0.1 only, LOCALHOST finds peers by unicast to participant
/// ids 0 to 31; static peers are added as initial peers. Throws veer::Error on a bad peer.
void configure_transports(const ContextOptions& options,
                          eprosima::fastdds::dds::DomainParticipantQos& qos);

/// Fast DDS's own delivery between participants of one process, without the transports
/// (its INTRAPROCESS_FULL, the default). Off, their samples go over UDPv4 (loopback) as
/// between processes; call before the participants are created.
void set_fastdds_intraprocess(bool enabled);

/// Encodes "key=value;" USER_DATA as rmw does for endpoints (no NUL).
std::vector<uint8_t> endpoint_user_data(const std::string& type_hash);

}  // namespace veer
