// The ROS graph as ROS 2 tools see it: this process announces its nodes and their endpoints on
// ros_discovery_info (rmw_dds_common/ParticipantEntitiesInfo, reliable, transient local, keep
// last 1, republished on every change), and learns the rest of the graph from DDS discovery
// and the other participants' ros_discovery_info.
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "veer_runtime/intra_process.hpp"
#include "veer_runtime/qos.hpp"

namespace eprosima::fastdds::dds {
class DomainParticipantListener;
class DataWriter;
class DataReader;
}  // namespace eprosima::fastdds::dds

namespace rmw_dds_common::msg {
class ParticipantEntitiesInfo;
}

namespace veer {

class Context;

/// One discovered (or local) DDS endpoint.
struct EndpointInfo {
  std::string dds_topic;  // "rt/chatter"
  std::string dds_type;   // "std_msgs::msg::dds_::String_"
  Gid gid{};
  Gid participant_gid{};
  bool is_writer{false};
  QoS qos;
  std::string type_hash;  // from USER_DATA "typehash=...;" or ""
};

/// One node as ros_discovery_info describes it.
struct NodeInfo {
  std::string ns;
  std::string name;
  Gid participant_gid{};
  std::vector<Gid> readers;
  std::vector<Gid> writers;
  std::string fqn() const;
};

class Graph {
 public:
  Graph();
  ~Graph();
  Graph(const Graph&) = delete;
  Graph& operator=(const Graph&) = delete;

  /// The listener to install on the participant (discovery callbacks).
  eprosima::fastdds::dds::DomainParticipantListener* listener();
  /// Creates the ros_discovery_info writer and reader; called once the participant exists.
  void start(Context& context);
  /// Deletes the DDS entities; called before the participant goes.
  void stop();

  // Local nodes and endpoints; each change republishes ros_discovery_info.
  void add_node(const std::string& ns, const std::string& name);
  void remove_node(const std::string& ns, const std::string& name);
  void add_endpoint(const std::string& node_fqn, const Gid& gid, bool is_writer);
  void remove_endpoint(const std::string& node_fqn, const Gid& gid);

  // What is known of the whole graph (this process included).
  std::vector<EndpointInfo> endpoints() const;
  std::vector<NodeInfo> nodes() const;
  /// The node owning endpoint `gid`, or nullptr-like empty NodeInfo with name "".
  NodeInfo node_of(const Gid& gid) const;
  /// Writers / readers on a DDS topic.
  std::size_t count(const std::string& dds_topic, bool writers) const;
  /// Waits until `pred()` holds (re-evaluated on every graph change) or `timeout` passes.
  bool wait_for(const std::function<bool()>& pred, std::chrono::milliseconds timeout) const;

  // Called by the discovery listener.
  void on_endpoint(const EndpointInfo& info, bool removed);
  void on_participant_removed(const Gid& participant_gid);
  void on_discovery_info(const NodeInfo* nodes, std::size_t count, const Gid& participant_gid);

 private:
  std::shared_ptr<rmw_dds_common::msg::ParticipantEntitiesInfo> snapshot_locked() const;
  void publish(const std::shared_ptr<rmw_dds_common::msg::ParticipantEntitiesInfo>& msg);
  class Listener;
  class DiscoveryReaderListener;

  mutable std::mutex mutex_;
  std::mutex publish_mutex_;
  mutable std::condition_variable changed_;
  Context* context_{nullptr};
  std::unique_ptr<Listener> listener_;
  std::unique_ptr<DiscoveryReaderListener> reader_listener_;
  eprosima::fastdds::dds::DataWriter* writer_{nullptr};
  eprosima::fastdds::dds::DataReader* reader_{nullptr};
  std::map<std::string, NodeInfo> local_nodes_;        // by fqn
  std::map<Gid, EndpointInfo> endpoints_;              // by endpoint gid
  std::map<Gid, std::vector<NodeInfo>> remote_nodes_;  // by participant gid
};

}  // namespace veer
