// Publishers. A typed Publisher<T> hands each message to the subscriptions of its own process
// without serializing it, and writes it to DDS only when a reader of another process (or a
// generic reader) is matched, or when it is transient local (so late joiners get it).
#pragma once

#include <chrono>
#include <deque>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <veer_interfaces/message_traits.hpp>

#include "veer_runtime/context.hpp"
#include "veer_runtime/detail/typed.hpp"
#include "veer_runtime/intra_process.hpp"
#include "veer_runtime/qos.hpp"

namespace eprosima::fastdds::dds {
class DataWriter;
class TopicDataType;
}  // namespace eprosima::fastdds::dds

namespace veer {

class Node;

class PublisherBase {
 public:
  /// `topic` is the fully qualified ROS name; `intra` marks a typed publisher.
  PublisherBase(Node& node, const std::string& topic, const std::string& dds_type,
                const std::string& type_hash, const QoS& qos, uint32_t max_size_hint, bool intra);
  virtual ~PublisherBase();
  PublisherBase(const PublisherBase&) = delete;
  PublisherBase& operator=(const PublisherBase&) = delete;

  const std::string& topic() const { return topic_; }
  const std::string& dds_type() const { return dds_type_; }
  const QoS& qos() const { return qos_; }
  Gid gid() const { return gid_; }
  /// Matched subscriptions: of this process (intra-process) plus all others over DDS.
  std::size_t subscription_count() const;
  /// Matched DDS readers that are not intra-process subscriptions of this process.
  std::size_t remote_subscription_count() const;

  /// Waits until every matched reliable reader acknowledged what was written; false on timeout.
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout);

  /// Gives a new transient-local subscription of this process the cached messages.
  void replay_to(const std::shared_ptr<class SubscriptionBase>& sub);

 protected:
  /// Delivers `msg` intra-process and, if needed, writes `typed` (or `raw`) to DDS.
  void publish_erased(const std::shared_ptr<const void>& msg, const void* typed,
                      eprosima::fastdds::dds::TopicDataType* support);
  void publish_raw(const std::vector<uint8_t>& cdr);
  bool has_intra_subscriptions() const;

 private:
  class Listener;
  bool dds_write_needed() const;

  std::shared_ptr<Context> context_;
  std::string topic_;
  std::string dds_type_;
  QoS qos_;
  bool intra_;
  Gid gid_{};
  std::string node_fqn_;
  std::unique_ptr<Listener> listener_;
  eprosima::fastdds::dds::DataWriter* writer_{nullptr};
  mutable std::mutex matched_mutex_;
  std::set<Gid> matched_readers_;
  std::mutex cache_mutex_;
  std::deque<std::shared_ptr<const void>> tl_cache_;  // transient-local replay, intra only
};

template <class T>
class Publisher : public PublisherBase {
 public:
  using SharedPtr = std::shared_ptr<Publisher<T>>;
  Publisher(Node& node, const std::string& topic, const QoS& qos)
      : PublisherBase(node, topic, MessageTraits<T>::dds_name, MessageTraits<T>::type_hash, qos,
                      detail::max_size_hint<T>(), true) {}

  void publish(const T& msg) {
    if (!has_intra_subscriptions() && qos().durability != Durability::TransientLocal) {
      publish_erased(nullptr, &msg, &detail::type_support<T>());
      return;
    }
    publish(std::make_shared<const T>(msg));
  }
  void publish(std::shared_ptr<const T> msg) {
    publish_erased(msg, msg.get(), &detail::type_support<T>());
  }
  void publish(std::unique_ptr<T> msg) { publish(std::shared_ptr<const T>(std::move(msg))); }
};

/// A publisher of CDR bytes for any type by name (used by `veer topic pub`).
class GenericPublisher : public PublisherBase {
 public:
  using SharedPtr = std::shared_ptr<GenericPublisher>;
  GenericPublisher(Node& node, const std::string& topic, const std::string& dds_type,
                   const std::string& type_hash, const QoS& qos)
      : PublisherBase(node, topic, dds_type, type_hash, qos, 4096, false) {}
  /// `cdr` starts with the 4-byte encapsulation header.
  void publish(const std::vector<uint8_t>& cdr) { publish_raw(cdr); }
};

}  // namespace veer
