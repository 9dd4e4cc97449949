#include "veer_runtime/publisher.hpp"

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "veer_runtime/delivery_stats.hpp"
#include "veer_runtime/detail/guid.hpp"
#include "veer_runtime/detail/serialized_type.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/graph.hpp"
#include "veer_runtime/node.hpp"
#include "veer_runtime/subscription.hpp"

namespace veer {

namespace dds = eprosima::fastdds::dds;

class PublisherBase::Listener : public dds::DataWriterListener {
 public:
  explicit Listener(PublisherBase& owner) : owner_(owner) {}
  void on_publication_matched(dds::DataWriter* writer,
                              const dds::PublicationMatchedStatus& s) override {
    const Gid reader = detail::to_gid(s.last_subscription_handle);
    if (s.current_count_change != 0 && writer != nullptr) {
      DeliveryStats::instance().writer_matched(detail::to_gid(writer->guid()), reader,
                                               s.current_count_change > 0);
    }
    std::lock_guard<std::mutex> lock(owner_.matched_mutex_);
    if (s.current_count_change > 0) {
      owner_.matched_readers_.insert(reader);
    } else if (s.current_count_change < 0) {
      owner_.matched_readers_.erase(reader);
    }
  }

 private:
  PublisherBase& owner_;
};

PublisherBase::PublisherBase(Node& node, const std::string& topic, const std::string& dds_type,
                             const std::string& type_hash, const QoS& qos, uint32_t max_size_hint,
                             bool intra)
    : context_(node.context_ptr()),
      topic_(topic),
      dds_type_(dds_type),
      qos_(qos),
      intra_(intra),
      node_fqn_(node.fqn()) {
  if (context_->dds_enabled()) {
    dds::Topic* t = context_->topic(names::topic_to_dds(topic_), dds_type_, max_size_hint);
    dds::DataWriterQos wqos = context_->dds_publisher()->get_default_datawriter_qos();
    to_writer_qos(qos_, wqos);
    wqos.user_data().setValue(endpoint_user_data(type_hash));
    listener_ = std::make_unique<Listener>(*this);
    writer_ = context_->dds_publisher()->create_datawriter(t, wqos, listener_.get(),
                                                           dds::StatusMask::publication_matched());
    if (writer_ == nullptr) {
      throw Error("cannot create a DDS writer for topic '" + topic_ + "' (" + dds_type_ + ")");
    }
    gid_ = detail::to_gid(writer_->guid());
    DeliveryStats::instance().add_writer(gid_, topic_, dds_type_, qos_);
    if (intra_) context_->intra_process().add_writer(gid_);
    context_->graph().add_endpoint(node_fqn_, gid_, true);
  }
  if (intra_) context_->intra_process().add_publisher(topic_, this);
}

PublisherBase::~PublisherBase() {
  if (intra_) context_->intra_process().remove_publisher(topic_, this);
  if (writer_ != nullptr) {
    context_->graph().remove_endpoint(node_fqn_, gid_);
    writer_->set_listener(nullptr);
    DeliveryStats::instance().remove_writer(gid_);
    context_->dds_publisher()->delete_datawriter(writer_);
    if (intra_) context_->intra_process().remove_writer(gid_);
  }
}

bool PublisherBase::has_intra_subscriptions() const {
  return intra_ && !context_->intra_process().subscriptions(topic_).empty();
}

std::size_t PublisherBase::remote_subscription_count() const {
  std::lock_guard<std::mutex> lock(matched_mutex_);
  std::size_t n = 0;
  for (const auto& g : matched_readers_) {
    if (!intra_ || !context_->intra_process().is_intra_reader(g)) ++n;
  }
  return n;
}

std::size_t PublisherBase::subscription_count() const {
  std::size_t n = remote_subscription_count();
  if (intra_) {
    for (const auto& s : context_->intra_process().subscriptions(topic_)) {
      if (s->dds_type() == dds_type_ && QoS::compatible(qos_, s->qos())) ++n;
    }
  }
  return n;
}

bool PublisherBase::dds_write_needed() const {
  if (writer_ == nullptr) return false;
  // Transient-local history must hold the data for readers that join later.
  if (qos_.durability == Durability::TransientLocal) return true;
  return remote_subscription_count() > 0;
}

void PublisherBase::publish_erased(const std::shared_ptr<const void>& msg, const void* typed,
                                   dds::TopicDataType* support) {
  if (msg) {
    for (const auto& s : context_->intra_process().subscriptions(topic_)) {
      if (s->dds_type() != dds_type_ || !QoS::compatible(qos_, s->qos())) continue;
      s->deliver_intra(msg, gid_);
    }
    if (qos_.durability == Durability::TransientLocal) {
      std::lock_guard<std::mutex> lock(cache_mutex_);
      tl_cache_.push_back(msg);
      const std::size_t depth = qos_.history == History::KeepLast ? qos_.depth : 1000;
      while (tl_cache_.size() > depth) tl_cache_.pop_front();
    }
  }
  if (dds_write_needed()) {
    detail::OutgoingSample sample;
    sample.typed = typed;
    sample.typed_support = support;
    // A reliable write fails only when the history stays full past max_blocking_time; the
    // sample is then dropped, as a best-effort one would be (DeliveryStats counts it).
    DeliveryStats::instance().written(gid_, writer_->write(&sample));
  }
}

void PublisherBase::publish_raw(const std::vector<uint8_t>& cdr) {
  if (writer_ == nullptr) return;
  if (cdr.size() < 4) throw Error("cannot publish on '" + topic_ + "': CDR data has no header");
  detail::OutgoingSample sample;
  sample.raw = cdr.data();
  sample.raw_size = cdr.size();
  DeliveryStats::instance().written(gid_, writer_->write(&sample));
}

bool PublisherBase::wait_for_acknowledgments(std::chrono::milliseconds timeout) {
  if (writer_ == nullptr) return true;
  const auto ms = timeout.count();
  return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
             static_cast<int32_t>(ms / 1000), static_cast<uint32_t>((ms % 1000) * 1000000))) ==
         ReturnCode_t::RETCODE_OK;
}

void PublisherBase::replay_to(const std::shared_ptr<SubscriptionBase>& sub) {
  if (sub->dds_type() != dds_type_ || !QoS::compatible(qos_, sub->qos())) return;
  std::lock_guard<std::mutex> lock(cache_mutex_);
  for (const auto& m : tl_cache_) sub->deliver_intra(m, gid_);
}

}  // namespace veer
