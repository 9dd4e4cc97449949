#include "veer_runtime/detail/action_channel.hpp"

#include <fastdds/rtps/common/WriteParams.h>

#include <algorithm>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include "callback_fault.hpp"
#include "dds_endpoints.hpp"
#include "veer_runtime/detail/guid.hpp"
#include "veer_runtime/detail/serialized_type.hpp"
#include "veer_runtime/graph.hpp"
#include "veer_runtime/names.hpp"
#include "veer_runtime/node.hpp"

namespace veer::detail {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::GUID_t;
using eprosima::fastrtps::rtps::SampleIdentity;
using eprosima::fastrtps::rtps::WriteParams;

namespace {

// The channel servers of each process, by context and service name, for clients of the same
// process.
class LocalServers {
 public:
  static LocalServers& instance() {
    static LocalServers servers;
    return servers;
  }
  void add(const Context* context, const std::string& name,
           const std::shared_ptr<ChannelServer>& server) {
    std::lock_guard<std::mutex> lock(mutex_);
    servers_[{context, name}].push_back(server);
  }
  void remove(const Context* context, const std::string& name, const ChannelServer* server) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = servers_.find({context, name});
    if (it == servers_.end()) return;
    auto& list = it->second;
    list.erase(std::remove_if(list.begin(), list.end(),
                              [server](const std::weak_ptr<ChannelServer>& w) {
                                auto s = w.lock();
                                return s == nullptr || s.get() == server;
                              }),
               list.end());
    if (list.empty()) servers_.erase(it);
  }
  std::shared_ptr<ChannelServer> find(const Context* context, const std::string& name) const {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = servers_.find({context, name});
    if (it == servers_.end()) return nullptr;
    for (const auto& w : it->second) {
      if (auto s = w.lock()) return s;
    }
    return nullptr;
  }

 private:
  mutable std::mutex mutex_;
  std::map<std::pair<const Context*, std::string>, std::vector<std::weak_ptr<ChannelServer>>>
      servers_;
};

}  // namespace

// ---------------------------------------------------------------- server

class ChannelServer::RequestListener : public dds::DataReaderListener {
 public:
  explicit RequestListener(ChannelServer& s) : s_(s) {}
  void on_data_available(dds::DataReader*) override {
    if (s_.drain_scheduled_.exchange(true)) return;
    std::weak_ptr<ChannelServer> weak = s_.weak_from_this();
    s_.context_->executor().post([weak] {
      if (auto self = weak.lock()) self->drain();
    });
  }

 private:
  ChannelServer& s_;
};

class ChannelServer::ReplyListener : public dds::DataWriterListener {
 public:
  explicit ReplyListener(ChannelServer& s) : s_(s) {}
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& st) override {
    const Gid g = to_gid(st.last_subscription_handle);
    {
      std::lock_guard<std::mutex> lock(s_.matched_mutex_);
      if (st.current_count_change > 0) {
        s_.matched_reply_readers_.insert(g);
      } else if (st.current_count_change < 0) {
        s_.matched_reply_readers_.erase(g);
      }
    }
    s_.matched_cv_.notify_all();
  }

 private:
  ChannelServer& s_;
};

ChannelServer::ChannelServer(Node& node, const std::string& service, const ServiceTypes& types,
                             Handler handler)
    : node_(node),
      context_(node.context_ptr()),
      name_(service),
      types_(types),
      handler_(std::move(handler)),
      node_fqn_(node.fqn()) {}

void ChannelServer::start() {
  LocalServers::instance().add(context_.get(), name_, shared_from_this());
  registered_ = true;
  if (!context_->dds_enabled()) return;
  reply_listener_ = std::make_unique<ReplyListener>(*this);
  request_listener_ = std::make_unique<RequestListener>(*this);
  writer_ =
      make_service_writer(*context_, names::service_reply_to_dds(name_), types_.response_dds_type,
                          types_.response_hash, types_.response_size, reply_listener_.get());
  reader_ =
      make_service_reader(*context_, names::service_request_to_dds(name_), types_.request_dds_type,
                          types_.request_hash, types_.request_size, request_listener_.get());
  reader_gid_ = to_gid(reader_->guid());
  writer_gid_ = to_gid(writer_->guid());
  context_->graph().add_endpoint(node_fqn_, reader_gid_, false);
  context_->graph().add_endpoint(node_fqn_, writer_gid_, true);
}

ChannelServer::~ChannelServer() {
  if (registered_) LocalServers::instance().remove(context_.get(), name_, this);
  if (reader_ != nullptr) {
    context_->graph().remove_endpoint(node_fqn_, reader_gid_);
    context_->graph().remove_endpoint(node_fqn_, writer_gid_);
    reader_->set_listener(nullptr);
    writer_->set_listener(nullptr);
    context_->dds_subscriber()->delete_datareader(reader_);
    context_->dds_publisher()->delete_datawriter(writer_);
  }
}

void ChannelServer::drain() {
  drain_scheduled_.store(false);
  IncomingSample sample;
  dds::SampleInfo info;
  while (reader_->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    ReplyTarget target;
    target.dds.writer_gid = to_gid(info.sample_identity.writer_guid());
    target.dds.sequence = to_int64(info.sample_identity.sequence_number());
    const GUID_t& related = info.related_sample_identity.writer_guid();
    if (related != GUID_t::unknown() && is_reader_guid(related)) {
      target.dds.reply_reader_gid = to_gid(related);
    }
    try {
      handler_(sample.bytes, target);
    } catch (...) {
      // No reply: the client's call times out, as with a server that went away.
      report_callback_fault(&node_.logger(), "the action service '" + name_ + "'",
                            std::current_exception());
    }
  }
}

void ChannelServer::request_intra(const std::vector<uint8_t>& request, ReplyHandler on_reply) {
  std::weak_ptr<ChannelServer> weak = weak_from_this();
  context_->executor().post([weak, request, on_reply = std::move(on_reply)]() {
    auto self = weak.lock();
    if (!self) return;
    ReplyTarget target;
    target.intra = on_reply;
    try {
      self->handler_(request, target);
    } catch (...) {
      report_callback_fault(&self->node_.logger(), "the action service '" + self->name_ + "'",
                            std::current_exception());
    }
  });
}

void ChannelServer::reply(const ReplyTarget& target, const std::vector<uint8_t>& response) {
  if (target.intra) {
    context_->executor().post([handler = target.intra, response] { handler(response); });
    return;
  }
  if (writer_ == nullptr) return;
  // The client's reply reader may not be matched yet when its request arrives (discovery
  // races); wait a little for it as rmw_fastrtps does, or the volatile reply would be lost.
  if (target.dds.reply_reader_gid != Gid{}) {
    std::unique_lock<std::mutex> lock(matched_mutex_);
    matched_cv_.wait_for(lock, std::chrono::seconds(2), [&] {
      return matched_reply_readers_.count(target.dds.reply_reader_gid) > 0;
    });
  }
  WriteParams params;
  SampleIdentity related;
  related.writer_guid(to_guid(target.dds.writer_gid));
  related.sequence_number(from_int64(target.dds.sequence));
  params.related_sample_identity(related);
  OutgoingSample sample;
  sample.raw = response.data();
  sample.raw_size = response.size();
  if (!writer_->write(&sample, params)) {
    VEER_WARN(node_.logger(), "action service '" << name_ << "' could not send a reply");
  }
}

// ---------------------------------------------------------------- client

class ChannelClient::RequestWriterListener : public dds::DataWriterListener {
 public:
  explicit RequestWriterListener(ChannelClient& c) : c_(c) {}
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& st) override {
    std::lock_guard<std::mutex> lock(c_.mutex_);
    c_.matched_request_readers_ = st.current_count;
  }

 private:
  ChannelClient& c_;
};

class ChannelClient::ReplyListener : public dds::DataReaderListener {
 public:
  explicit ReplyListener(ChannelClient& c) : c_(c) {}
  void on_data_available(dds::DataReader*) override { c_.on_replies(); }
  void on_subscription_matched(dds::DataReader*,
                               const dds::SubscriptionMatchedStatus& st) override {
    std::lock_guard<std::mutex> lock(c_.mutex_);
    c_.matched_reply_writers_ = st.current_count;
  }

 private:
  ChannelClient& c_;
};

ChannelClient::ChannelClient(Node& node, const std::string& service, const ServiceTypes& types)
    : context_(node.context_ptr()), name_(service), types_(types), node_fqn_(node.fqn()) {}

void ChannelClient::start() {
  if (!context_->dds_enabled()) return;
  writer_listener_ = std::make_unique<RequestWriterListener>(*this);
  reader_listener_ = std::make_unique<ReplyListener>(*this);
  reader_ =
      make_service_reader(*context_, names::service_reply_to_dds(name_), types_.response_dds_type,
                          types_.response_hash, types_.response_size, reader_listener_.get());
  writer_ =
      make_service_writer(*context_, names::service_request_to_dds(name_), types_.request_dds_type,
                          types_.request_hash, types_.request_size, writer_listener_.get());
  reader_gid_ = to_gid(reader_->guid());
  writer_gid_ = to_gid(writer_->guid());
  context_->graph().add_endpoint(node_fqn_, writer_gid_, true);
  context_->graph().add_endpoint(node_fqn_, reader_gid_, false);
}

ChannelClient::~ChannelClient() {
  if (reader_ == nullptr) return;
  context_->graph().remove_endpoint(node_fqn_, writer_gid_);
  context_->graph().remove_endpoint(node_fqn_, reader_gid_);
  reader_->set_listener(nullptr);
  writer_->set_listener(nullptr);
  context_->dds_subscriber()->delete_datareader(reader_);
  context_->dds_publisher()->delete_datawriter(writer_);
}

std::shared_ptr<ChannelServer> ChannelClient::local_server() const {
  return LocalServers::instance().find(context_.get(), name_);
}

bool ChannelClient::server_ready() const {
  if (local_server() != nullptr) return true;
  std::lock_guard<std::mutex> lock(mutex_);
  return matched_request_readers_ > 0 && matched_reply_writers_ > 0;
}

void ChannelClient::send(const std::vector<uint8_t>& request, ReplyHandler on_reply) {
  if (auto server = local_server()) {
    server->request_intra(request, std::move(on_reply));
    return;
  }
  if (writer_ == nullptr) {
    throw Error("action service '" + name_ + "' has no server in this process, and DDS is off");
  }
  WriteParams params;
  SampleIdentity related;
  related.writer_guid(reader_->guid());  // tells the server which reader waits for the reply
  params.related_sample_identity(related);
  OutgoingSample sample;
  sample.raw = request.data();
  sample.raw_size = request.size();
  std::lock_guard<std::mutex> lock(mutex_);
  if (!writer_->write(&sample, params)) {
    throw Error("cannot send a request to action service '" + name_ + "'");
  }
  pending_[to_int64(params.sample_identity().sequence_number())] = std::move(on_reply);
}

void ChannelClient::on_replies() {
  IncomingSample sample;
  dds::SampleInfo info;
  while (reader_->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    // Replies go to every client of the service; ours carry our request writer's GUID, or
    // (rmw_fastrtps servers) the GUID of our reply reader that the request named.
    const GUID_t& to = info.related_sample_identity.writer_guid();
    if (to != writer_->guid() && to != reader_->guid()) continue;
    ReplyHandler handler;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = pending_.find(to_int64(info.related_sample_identity.sequence_number()));
      if (it == pending_.end()) continue;
      handler = std::move(it->second);
      pending_.erase(it);
    }
    context_->executor().post(
        [handler = std::move(handler), bytes = std::move(sample.bytes)] { handler(bytes); });
    sample.bytes = {};
  }
}

}  // namespace veer::detail
