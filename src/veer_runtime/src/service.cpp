#include "veer_runtime/service.hpp"

#include "callback_fault.hpp"
#include "dds_endpoints.hpp"

#include <fastdds/rtps/common/WriteParams.h>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "veer_runtime/detail/guid.hpp"
#include "veer_runtime/detail/serialized_type.hpp"
#include "veer_runtime/graph.hpp"
#include "veer_runtime/names.hpp"
#include "veer_runtime/node.hpp"

namespace veer {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::GUID_t;
using eprosima::fastrtps::rtps::SampleIdentity;
using eprosima::fastrtps::rtps::WriteParams;

using detail::from_int64;
using detail::is_reader_guid;
using detail::to_int64;

// ---------------------------------------------------------------- server

class ServiceBase::RequestListener : public dds::DataReaderListener {
 public:
  explicit RequestListener(ServiceBase& s) : s_(s) {}
  void on_data_available(dds::DataReader*) override {
    if (s_.drain_scheduled_.exchange(true)) return;
    std::weak_ptr<ServiceBase> weak = s_.weak_from_this();
    s_.context_->executor().post([weak] {
      if (auto self = weak.lock()) self->drain();
    });
  }

 private:
  ServiceBase& s_;
};

class ServiceBase::ReplyListener : public dds::DataWriterListener {
 public:
  explicit ReplyListener(ServiceBase& s) : s_(s) {}
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& st) override {
    const Gid g = detail::to_gid(st.last_subscription_handle);
    {
      std::lock_guard<std::mutex> lock(s_.matched_mutex_);
      if (st.current_count_change > 0)
        s_.matched_reply_readers_.insert(g);
      else if (st.current_count_change < 0)
        s_.matched_reply_readers_.erase(g);
    }
    s_.matched_cv_.notify_all();
  }

 private:
  ServiceBase& s_;
};

ServiceBase::ServiceBase(Node& node, const std::string& service, const ServiceTypes& types)
    : node_(node),
      context_(node.context_ptr()),
      name_(node.resolve_name(service)),
      types_(types),
      node_fqn_(node.fqn()) {}

void ServiceBase::start() {
  if (!context_->dds_enabled()) return;
  reply_listener_ = std::make_unique<ReplyListener>(*this);
  request_listener_ = std::make_unique<RequestListener>(*this);
  writer_ = detail::make_service_writer(*context_, names::service_reply_to_dds(name_),
                                        types_.response_dds_type, types_.response_hash,
                                        types_.response_size, reply_listener_.get());
  reader_ = detail::make_service_reader(*context_, names::service_request_to_dds(name_),
                                        types_.request_dds_type, types_.request_hash,
                                        types_.request_size, request_listener_.get());
  reader_gid_ = detail::to_gid(reader_->guid());
  writer_gid_ = detail::to_gid(writer_->guid());
  context_->graph().add_endpoint(node_fqn_, reader_gid_, false);
  context_->graph().add_endpoint(node_fqn_, writer_gid_, true);
}

ServiceBase::~ServiceBase() {
  if (reader_ != nullptr) {
    context_->graph().remove_endpoint(node_fqn_, reader_gid_);
    context_->graph().remove_endpoint(node_fqn_, writer_gid_);
    reader_->set_listener(nullptr);
    writer_->set_listener(nullptr);
    context_->dds_subscriber()->delete_datareader(reader_);
    context_->dds_publisher()->delete_datawriter(writer_);
  }
}

void ServiceBase::drain() {
  drain_scheduled_.store(false);
  detail::IncomingSample sample;
  dds::SampleInfo info;
  while (reader_->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    RequestId id;
    id.writer_gid = detail::to_gid(info.sample_identity.writer_guid());
    id.sequence = to_int64(info.sample_identity.sequence_number());
    const GUID_t& related = info.related_sample_identity.writer_guid();
    if (related != GUID_t::unknown() && is_reader_guid(related)) {
      id.reply_reader_gid = detail::to_gid(related);
    }
    bool replied = false;
    bool ok = true;
    try {
      ok = handle(sample.bytes, id, [&](const void* typed, dds::TopicDataType* support) {
        send_reply(id, typed, support);
        replied = true;
      });
    } catch (...) {
      // No reply: the client's call times out, as with a server that went away.
      detail::report_callback_fault(&node_.logger(), "the service '" + name_ + "'",
                                    std::current_exception());
      continue;
    }
    if (!ok) {
      VEER_WARN(node_.logger(), "service '" << name_ << "' dropped a malformed request");
    }
  }
}

void ServiceBase::send_reply(const RequestId& id, const void* typed, dds::TopicDataType* support) {
  // The client's reply reader may not be matched yet when its request arrives (discovery
  // races); wait a little for it as rmw_fastrtps does, or the volatile reply would be lost.
  if (id.reply_reader_gid != Gid{}) {
    std::unique_lock<std::mutex> lock(matched_mutex_);
    matched_cv_.wait_for(lock, std::chrono::seconds(2),
                         [&] { return matched_reply_readers_.count(id.reply_reader_gid) > 0; });
  }
  WriteParams params;
  SampleIdentity related;
  related.writer_guid(detail::to_guid(id.writer_gid));
  related.sequence_number(from_int64(id.sequence));
  params.related_sample_identity(related);
  detail::OutgoingSample sample;
  sample.typed = typed;
  sample.typed_support = support;
  writer_->write(&sample, params);
}

// ---------------------------------------------------------------- client

class ClientBase::RequestWriterListener : public dds::DataWriterListener {
 public:
  explicit RequestWriterListener(ClientBase& c) : c_(c) {}
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& st) override {
    {
      std::lock_guard<std::mutex> lock(c_.mutex_);
      c_.matched_request_readers_ = st.current_count;
    }
    c_.cv_.notify_all();
  }

 private:
  ClientBase& c_;
};

class ClientBase::ReplyListener : public dds::DataReaderListener {
 public:
  explicit ReplyListener(ClientBase& c) : c_(c) {}
  void on_data_available(dds::DataReader*) override { c_.on_replies(); }
  void on_subscription_matched(dds::DataReader*,
                               const dds::SubscriptionMatchedStatus& st) override {
    {
      std::lock_guard<std::mutex> lock(c_.mutex_);
      c_.matched_reply_writers_ = st.current_count;
    }
    c_.cv_.notify_all();
  }

 private:
  ClientBase& c_;
};

ClientBase::ClientBase(Node& node, const std::string& service, const ServiceTypes& types)
    : context_(node.context_ptr()),
      name_(node.resolve_name(service)),
      types_(types),
      node_fqn_(node.fqn()) {
  if (!context_->dds_enabled()) throw Error("service client '" + name_ + "' needs DDS");
  writer_listener_ = std::make_unique<RequestWriterListener>(*this);
  reader_listener_ = std::make_unique<ReplyListener>(*this);
  reader_ = detail::make_service_reader(*context_, names::service_reply_to_dds(name_),
                                        types_.response_dds_type, types_.response_hash,
                                        types_.response_size, reader_listener_.get());
  writer_ = detail::make_service_writer(*context_, names::service_request_to_dds(name_),
                                        types_.request_dds_type, types_.request_hash,
                                        types_.request_size, writer_listener_.get());
  reader_gid_ = detail::to_gid(reader_->guid());
  writer_gid_ = detail::to_gid(writer_->guid());
  context_->graph().add_endpoint(node_fqn_, writer_gid_, true);
  context_->graph().add_endpoint(node_fqn_, reader_gid_, false);
}

ClientBase::~ClientBase() {
  context_->graph().remove_endpoint(node_fqn_, writer_gid_);
  context_->graph().remove_endpoint(node_fqn_, reader_gid_);
  reader_->set_listener(nullptr);
  writer_->set_listener(nullptr);
  context_->dds_subscriber()->delete_datareader(reader_);
  context_->dds_publisher()->delete_datawriter(writer_);
}

bool ClientBase::service_is_ready() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return matched_request_readers_ > 0 && matched_reply_writers_ > 0;
}

bool ClientBase::wait_for_service(std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(mutex_);
  return cv_.wait_for(lock, timeout,
                      [&] { return matched_request_readers_ > 0 && matched_reply_writers_ > 0; });
}

void ClientBase::send(const void* typed, dds::TopicDataType* support, ReplyHandler handler) {
  WriteParams params;
  SampleIdentity related;
  related.writer_guid(reader_->guid());  // tells the server which reader waits for the reply
  params.related_sample_identity(related);
  detail::OutgoingSample sample;
  sample.typed = typed;
  sample.typed_support = support;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!writer_->write(&sample, params)) {
    throw Error("cannot send a request to service '" + name_ + "'");
  }
  pending_[to_int64(params.sample_identity().sequence_number())] = std::move(handler);
}

void ClientBase::on_replies() {
  detail::IncomingSample sample;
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
    handler(sample.bytes);
  }
}

}  // namespace veer
