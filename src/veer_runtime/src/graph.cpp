#include "veer_runtime/graph.hpp"

#include <algorithm>
#include <cstring>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <rmw_dds_common/msg/participant_entities_info.hpp>

#include "veer_runtime/context.hpp"
#include "veer_runtime/detail/guid.hpp"
#include "veer_runtime/detail/serialized_type.hpp"
#include "veer_runtime/detail/typed.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/names.hpp"

namespace veer {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
using eprosima::fastrtps::rtps::ReaderDiscoveryInfo;
using eprosima::fastrtps::rtps::WriterDiscoveryInfo;
using PEInfo = rmw_dds_common::msg::ParticipantEntitiesInfo;

namespace {

const char* kDiscoveryTopic = "ros_discovery_info";

Gid participant_of(const Gid& endpoint) {
  Gid g = endpoint;
  const uint8_t participant_entity[4] = {0x00, 0x00, 0x01, 0xc1};
  std::memcpy(g.data() + 12, participant_entity, 4);
  return g;
}

std::string type_hash_from_user_data(const std::vector<eprosima::fastrtps::rtps::octet>& ud) {
  const std::string s(ud.begin(), ud.end());
  const std::string key = "typehash=";
  const auto pos = s.find(key);
  if (pos == std::string::npos) return "";
  const auto end = s.find(';', pos);
  return s.substr(pos + key.size(),
                  end == std::string::npos ? std::string::npos : end - pos - key.size());
}

template <class DdsQos>
QoS from_proxy_qos(const DdsQos& q) {
  QoS out;
  out.reliability = q.m_reliability.kind == dds::RELIABLE_RELIABILITY_QOS ? Reliability::Reliable
                                                                          : Reliability::BestEffort;
  out.durability = q.m_durability.kind == dds::VOLATILE_DURABILITY_QOS ? Durability::Volatile
                                                                       : Durability::TransientLocal;
  out.depth = 0;  // not announced in discovery
  return out;
}

/// The graph's view of a discovered writer or reader (WriterProxyData / ReaderProxyData).
template <class ProxyData>
EndpointInfo endpoint_from(const ProxyData& data, bool is_writer) {
  EndpointInfo e;
  e.dds_topic = data.topicName().to_string();
  e.dds_type = data.typeName().to_string();
  e.gid = detail::to_gid(data.guid());
  e.participant_gid = participant_of(e.gid);
  e.is_writer = is_writer;
  e.qos = from_proxy_qos(data.m_qos);
  e.type_hash = type_hash_from_user_data(data.m_qos.m_userData.getValue());
  return e;
}

}  // namespace

std::string NodeInfo::fqn() const { return names::node_fqn(ns, name); }

class Graph::Listener : public dds::DomainParticipantListener {
 public:
  explicit Listener(Graph& g) : graph_(g) {}

  void on_participant_discovery(dds::DomainParticipant*, ParticipantDiscoveryInfo&& info) override {
    if (info.status == ParticipantDiscoveryInfo::REMOVED_PARTICIPANT ||
        info.status == ParticipantDiscoveryInfo::DROPPED_PARTICIPANT) {
      graph_.on_participant_removed(detail::to_gid(info.info.m_guid));
    }
  }

  void on_publisher_discovery(dds::DomainParticipant*, WriterDiscoveryInfo&& info) override {
    graph_.on_endpoint(endpoint_from(info.info, true),
                       info.status == WriterDiscoveryInfo::REMOVED_WRITER);
  }

  void on_subscriber_discovery(dds::DomainParticipant*, ReaderDiscoveryInfo&& info) override {
    graph_.on_endpoint(endpoint_from(info.info, false),
                       info.status == ReaderDiscoveryInfo::REMOVED_READER);
  }

 private:
  Graph& graph_;
};

class Graph::DiscoveryReaderListener : public dds::DataReaderListener {
 public:
  explicit DiscoveryReaderListener(Graph& g) : graph_(g) {}
  void on_data_available(dds::DataReader* reader) override {
    detail::IncomingSample sample;
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      PEInfo msg;
      if (!detail::deserialize(sample.bytes, msg)) continue;
      Gid participant{};
      std::copy(msg.gid().data().begin(), msg.gid().data().end(), participant.begin());
      std::vector<NodeInfo> nodes;
      for (const auto& n : msg.node_entities_info_seq()) {
        NodeInfo ni;
        ni.ns = n.node_namespace().to_string();
        ni.name = n.node_name().to_string();
        ni.participant_gid = participant;
        for (const auto& r : n.reader_gid_seq()) {
          Gid g{};
          std::copy(r.data().begin(), r.data().end(), g.begin());
          ni.readers.push_back(g);
        }
        for (const auto& w : n.writer_gid_seq()) {
          Gid g{};
          std::copy(w.data().begin(), w.data().end(), g.begin());
          ni.writers.push_back(g);
        }
        nodes.push_back(std::move(ni));
      }
      graph_.on_discovery_info(nodes.data(), nodes.size(), participant);
    }
  }

 private:
  Graph& graph_;
};

Graph::Graph()
    : listener_(std::make_unique<Listener>(*this)),
      reader_listener_(std::make_unique<DiscoveryReaderListener>(*this)) {}

Graph::~Graph() { stop(); }

dds::DomainParticipantListener* Graph::listener() { return listener_.get(); }

void Graph::start(Context& context) {
  context_ = &context;
  dds::Topic* topic = context.topic(kDiscoveryTopic, MessageTraits<PEInfo>::dds_name,
                                    detail::max_size_hint<PEInfo>());
  dds::DataWriterQos wqos = context.dds_publisher()->get_default_datawriter_qos();
  to_writer_qos(qos::discovery_info(), wqos);
  wqos.user_data().setValue(endpoint_user_data(MessageTraits<PEInfo>::type_hash));
  writer_ =
      context.dds_publisher()->create_datawriter(topic, wqos, nullptr, dds::StatusMask::none());
  dds::DataReaderQos rqos = context.dds_subscriber()->get_default_datareader_qos();
  QoS rq = qos::discovery_info();
  rq.keep_all();
  to_reader_qos(rq, rqos);
  rqos.user_data().setValue(endpoint_user_data(MessageTraits<PEInfo>::type_hash));
  reader_ = context.dds_subscriber()->create_datareader(topic, rqos, reader_listener_.get(),
                                                        dds::StatusMask::data_available());
  if (writer_ == nullptr || reader_ == nullptr) {
    throw Error("cannot create the ros_discovery_info writer and reader");
  }
  std::shared_ptr<PEInfo> msg;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    msg = snapshot_locked();
  }
  publish(msg);
}

void Graph::stop() {
  // Not under mutex_: deleting the reader waits for its listener, which takes mutex_.
  std::lock_guard<std::mutex> plock(publish_mutex_);
  if (context_ == nullptr) return;
  if (reader_ != nullptr) {
    reader_->set_listener(nullptr);
    context_->dds_subscriber()->delete_datareader(reader_);
    reader_ = nullptr;
  }
  if (writer_ != nullptr) {
    context_->dds_publisher()->delete_datawriter(writer_);
    writer_ = nullptr;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  context_ = nullptr;
}

std::shared_ptr<PEInfo> Graph::snapshot_locked() const {
  if (writer_ == nullptr || context_ == nullptr) return nullptr;
  auto msg = std::make_shared<PEInfo>();
  const auto pg = context_->participant_gid();
  std::copy(pg.begin(), pg.end(), msg->gid().data().begin());
  for (const auto& [fqn, n] : local_nodes_) {
    rmw_dds_common::msg::NodeEntitiesInfo ni;
    ni.node_namespace(n.ns);
    ni.node_name(n.name);
    for (const auto& r : n.readers) {
      rmw_dds_common::msg::Gid g;
      std::copy(r.begin(), r.end(), g.data().begin());
      ni.reader_gid_seq().push_back(g);
    }
    for (const auto& w : n.writers) {
      rmw_dds_common::msg::Gid g;
      std::copy(w.begin(), w.end(), g.data().begin());
      ni.writer_gid_seq().push_back(g);
    }
    msg->node_entities_info_seq().push_back(ni);
  }
  return msg;
}

void Graph::publish(const std::shared_ptr<PEInfo>& msg) {
  // Written outside mutex_: the write may deliver synchronously to this process's own reader,
  // whose listener takes mutex_. publish_mutex_ keeps snapshots in order.
  if (!msg) return;
  std::lock_guard<std::mutex> lock(publish_mutex_);
  detail::OutgoingSample sample;
  sample.typed = msg.get();
  sample.typed_support = &detail::type_support<PEInfo>();
  if (writer_ != nullptr) writer_->write(&sample);
}

void Graph::add_node(const std::string& ns, const std::string& name) {
  std::shared_ptr<PEInfo> msg;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    NodeInfo n;
    n.ns = names::normalize_namespace(ns);
    n.name = name;
    local_nodes_[n.fqn()] = n;
    msg = snapshot_locked();
    changed_.notify_all();
  }
  publish(msg);
}

void Graph::remove_node(const std::string& ns, const std::string& name) {
  std::shared_ptr<PEInfo> msg;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    local_nodes_.erase(names::node_fqn(ns, name));
    msg = snapshot_locked();
    changed_.notify_all();
  }
  publish(msg);
}

void Graph::add_endpoint(const std::string& node_fqn, const Gid& gid, bool is_writer) {
  std::shared_ptr<PEInfo> msg;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = local_nodes_.find(node_fqn);
    if (it == local_nodes_.end()) return;
    (is_writer ? it->second.writers : it->second.readers).push_back(gid);
    msg = snapshot_locked();
  }
  publish(msg);
}

void Graph::remove_endpoint(const std::string& node_fqn, const Gid& gid) {
  std::shared_ptr<PEInfo> msg;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = local_nodes_.find(node_fqn);
    if (it == local_nodes_.end()) return;
    for (auto* v : {&it->second.readers, &it->second.writers}) {
      v->erase(std::remove(v->begin(), v->end(), gid), v->end());
    }
    msg = snapshot_locked();
  }
  publish(msg);
}

void Graph::on_endpoint(const EndpointInfo& info, bool removed) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (removed) {
    endpoints_.erase(info.gid);
  } else {
    endpoints_[info.gid] = info;
  }
  changed_.notify_all();
}

void Graph::on_participant_removed(const Gid& participant_gid) {
  std::lock_guard<std::mutex> lock(mutex_);
  remote_nodes_.erase(participant_gid);
  for (auto it = endpoints_.begin(); it != endpoints_.end();) {
    if (it->second.participant_gid == participant_gid)
      it = endpoints_.erase(it);
    else
      ++it;
  }
  changed_.notify_all();
}

void Graph::on_discovery_info(const NodeInfo* nodes, std::size_t count,
                              const Gid& participant_gid) {
  std::lock_guard<std::mutex> lock(mutex_);
  remote_nodes_[participant_gid] = std::vector<NodeInfo>(nodes, nodes + count);
  changed_.notify_all();
}

std::vector<EndpointInfo> Graph::endpoints() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<EndpointInfo> out;
  for (const auto& [g, e] : endpoints_) out.push_back(e);
  return out;
}

std::vector<NodeInfo> Graph::nodes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<NodeInfo> out;
  Gid own{};
  if (context_ != nullptr) {
    const auto pg = context_->participant_gid();
    std::copy(pg.begin(), pg.end(), own.begin());
  }
  for (const auto& [fqn, n] : local_nodes_) {
    NodeInfo copy = n;
    copy.participant_gid = own;
    out.push_back(copy);
  }
  for (const auto& [p, ns] : remote_nodes_) {
    if (p == own) continue;
    out.insert(out.end(), ns.begin(), ns.end());
  }
  return out;
}

NodeInfo Graph::node_of(const Gid& gid) const {
  for (const auto& n : nodes()) {
    if (std::find(n.readers.begin(), n.readers.end(), gid) != n.readers.end() ||
        std::find(n.writers.begin(), n.writers.end(), gid) != n.writers.end()) {
      return n;
    }
  }
  return NodeInfo{};
}

std::size_t Graph::count(const std::string& dds_topic, bool writers) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::size_t n = 0;
  for (const auto& [g, e] : endpoints_) {
    if (e.dds_topic == dds_topic && e.is_writer == writers) ++n;
  }
  return n;
}

bool Graph::wait_for(const std::function<bool()>& pred, std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    lock.unlock();
    if (pred()) return true;
    lock.lock();
    if (changed_.wait_until(lock, std::min(deadline, std::chrono::steady_clock::now() +
                                                         std::chrono::milliseconds(50))) ==
            std::cv_status::timeout &&
        std::chrono::steady_clock::now() >= deadline) {
      lock.unlock();
      return pred();
    }
  }
}

}  // namespace veer
