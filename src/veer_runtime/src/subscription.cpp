#include "veer_runtime/subscription.hpp"

#include "callback_fault.hpp"

#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "veer_runtime/delivery_stats.hpp"
#include "veer_runtime/detail/guid.hpp"
#include "veer_runtime/detail/serialized_type.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/graph.hpp"
#include "veer_runtime/node.hpp"
#include "veer_runtime/publisher.hpp"

namespace veer {

namespace dds = eprosima::fastdds::dds;

class SubscriptionBase::Listener : public dds::DataReaderListener {
 public:
  explicit Listener(SubscriptionBase& owner) : owner_(owner) {}
  void on_data_available(dds::DataReader*) override {
    owner_.schedule_dds_drain();
    DeliveryStats::instance().arrived();
  }
  void on_subscription_matched(dds::DataReader* reader,
                               const dds::SubscriptionMatchedStatus& s) override {
    owner_.matched_publishers_.store(s.current_count);
    if (s.current_count_change != 0 && reader != nullptr) {
      DeliveryStats::instance().reader_matched(detail::to_gid(reader->guid()),
                                               detail::to_gid(s.last_publication_handle),
                                               s.current_count_change > 0);
    }
  }

 private:
  SubscriptionBase& owner_;
};

void report_bad_sample(Node& node, const std::string& topic, const std::string& type) {
  VEER_WARN(node.logger(), "dropped a sample on '" << topic << "' that is not a valid " << type);
}

SubscriptionBase::SubscriptionBase(Node& node, const std::string& topic,
                                   const std::string& dds_type, const std::string& type_hash,
                                   const QoS& qos, uint32_t max_size_hint, bool intra)
    : node_(node),
      context_(node.context_ptr()),
      topic_(topic),
      dds_type_(dds_type),
      type_hash_(type_hash),
      qos_(qos),
      max_size_hint_(max_size_hint),
      intra_(intra),
      node_fqn_(node.fqn()) {}

void SubscriptionBase::start() {
  if (context_->dds_enabled()) {
    dds::Topic* t = context_->topic(names::topic_to_dds(topic_), dds_type_, max_size_hint_);
    dds::DataReaderQos rqos = context_->dds_subscriber()->get_default_datareader_qos();
    to_reader_qos(qos_, rqos);
    rqos.user_data().setValue(endpoint_user_data(type_hash_));
    listener_ = std::make_unique<Listener>(*this);
    reader_ = context_->dds_subscriber()->create_datareader(
        t, rqos, listener_.get(),
        dds::StatusMask::data_available() << dds::StatusMask::subscription_matched());
    if (reader_ == nullptr) {
      throw Error("cannot create a DDS reader for topic '" + topic_ + "' (" + dds_type_ + ")");
    }
    gid_ = detail::to_gid(reader_->guid());
    DeliveryStats::instance().add_reader(gid_, topic_, dds_type_, qos_);
    if (intra_) context_->intra_process().add_reader(gid_);
    context_->graph().add_endpoint(node_fqn_, gid_, false);
  }
  if (intra_) {
    auto self = shared_from_this();
    context_->intra_process().add_subscription(topic_, self);
    if (qos_.durability == Durability::TransientLocal) {
      std::lock_guard<std::recursive_mutex> lock(context_->intra_process().publishers_mutex());
      for (PublisherBase* p : context_->intra_process().publishers(topic_)) p->replay_to(self);
    }
  }
}

SubscriptionBase::~SubscriptionBase() {
  if (intra_) context_->intra_process().remove_subscription(topic_, this);
  if (reader_ != nullptr) {
    context_->graph().remove_endpoint(node_fqn_, gid_);
    reader_->set_listener(nullptr);
    DeliveryStats::instance().remove_reader(gid_);
    context_->dds_subscriber()->delete_datareader(reader_);
    if (intra_) context_->intra_process().remove_reader(gid_);
  }
}

std::size_t SubscriptionBase::publisher_count() const {
  // DDS matches this process's writers too, so the matched count covers both kinds.
  if (reader_ != nullptr) return static_cast<std::size_t>(std::max(0, matched_publishers_.load()));
  std::size_t n = 0;
  for (PublisherBase* p : context_->intra_process().publishers(topic_)) {
    if (p->dds_type() == dds_type_ && QoS::compatible(p->qos(), qos_)) ++n;
  }
  return n;
}

void SubscriptionBase::schedule_dds_drain() {
  if (dds_drain_scheduled_.exchange(true)) return;
  std::weak_ptr<SubscriptionBase> weak = weak_from_this();
  context_->executor().post([weak] {
    if (auto self = weak.lock()) self->drain_dds();
  });
}

void SubscriptionBase::drain_dds() {
  dds_drain_scheduled_.store(false);
  if (reader_ == nullptr) return;
  detail::IncomingSample sample;
  dds::SampleInfo info;
  while (reader_->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    MessageInfo mi;
    mi.publisher_gid = detail::to_gid(info.sample_identity.writer_guid());
    mi.source_timestamp = Time{info.source_timestamp.to_ns()};
    DeliveryStats::instance().taken(gid_, mi.publisher_gid,
                                    info.sample_identity.sequence_number().to64long());
    // Samples of this process's typed writers were already delivered intra-process.
    if (intra_ && context_->intra_process().is_intra_writer(mi.publisher_gid)) continue;
    try {
      handle_serialized(sample.bytes, mi);
    } catch (...) {
      detail::report_callback_fault(&node_.logger(), "the subscription on '" + topic_ + "'",
                                    std::current_exception());
    }
  }
}

void SubscriptionBase::deliver_intra(const std::shared_ptr<const void>& msg, const Gid& publisher) {
  {
    std::lock_guard<std::mutex> lock(intra_mutex_);
    intra_queue_.emplace_back(msg, publisher);
    if (qos_.history == History::KeepLast) {
      while (intra_queue_.size() > std::max<std::size_t>(1, qos_.depth)) intra_queue_.pop_front();
    }
    if (intra_drain_scheduled_) return;
    intra_drain_scheduled_ = true;
  }
  std::weak_ptr<SubscriptionBase> weak = weak_from_this();
  context_->executor().post([weak] {
    if (auto self = weak.lock()) self->drain_intra();
  });
}

void SubscriptionBase::drain_intra() {
  std::deque<std::pair<std::shared_ptr<const void>, Gid>> batch;
  {
    std::lock_guard<std::mutex> lock(intra_mutex_);
    batch.swap(intra_queue_);
    intra_drain_scheduled_ = false;
  }
  for (auto& [msg, gid] : batch) {
    MessageInfo mi;
    mi.publisher_gid = gid;
    mi.intra_process = true;
    try {
      handle_intra(msg, mi);
    } catch (...) {
      detail::report_callback_fault(&node_.logger(), "the subscription on '" + topic_ + "'",
                                    std::current_exception());
    }
  }
}

}  // namespace veer
