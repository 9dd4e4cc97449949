// Subscriptions. Callbacks run on the executor. A typed Subscription<T> receives messages of
// its own process intra-process (shared, never serialized) and those of other processes over
// DDS; a GenericSubscription receives CDR bytes of any type (used by `veer topic echo`).
#pragma once

#include <atomic>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <type_traits>
#include <vector>
#include <veer_interfaces/message_traits.hpp>

#include "veer_runtime/context.hpp"
#include "veer_runtime/detail/typed.hpp"
#include "veer_runtime/intra_process.hpp"
#include "veer_runtime/qos.hpp"

namespace eprosima::fastdds::dds {
class DataReader;
}

namespace veer {

class Node;

/// Where a message came from.
struct MessageInfo {
  Gid publisher_gid{};
  bool intra_process{false};
  Time source_timestamp{};
};

class SubscriptionBase : public std::enable_shared_from_this<SubscriptionBase> {
 public:
  SubscriptionBase(Node& node, const std::string& topic, const std::string& dds_type,
                   const std::string& type_hash, const QoS& qos, uint32_t max_size_hint,
                   bool intra);
  virtual ~SubscriptionBase();
  SubscriptionBase(const SubscriptionBase&) = delete;
  SubscriptionBase& operator=(const SubscriptionBase&) = delete;

  /// Creates the DDS reader and joins intra-process delivery. Node calls it after construction.
  void start();

  const std::string& topic() const { return topic_; }
  const std::string& dds_type() const { return dds_type_; }
  const QoS& qos() const { return qos_; }
  Gid gid() const { return gid_; }
  /// Matched publishers: this process's plus other processes'.
  std::size_t publisher_count() const;

  /// Intra-process: queue `msg` (dropping the oldest beyond depth) and schedule the callback.
  void deliver_intra(const std::shared_ptr<const void>& msg, const Gid& publisher);

 protected:
  virtual void handle_intra(const std::shared_ptr<const void>& msg, const MessageInfo& info) = 0;
  virtual void handle_serialized(const std::vector<uint8_t>& cdr, const MessageInfo& info) = 0;
  Node& node() { return node_; }

 private:
  class Listener;
  void schedule_dds_drain();
  void drain_dds();
  void drain_intra();

  Node& node_;
  std::shared_ptr<Context> context_;
  std::string topic_;
  std::string dds_type_;
  std::string type_hash_;
  QoS qos_;
  uint32_t max_size_hint_;
  bool intra_;
  Gid gid_{};
  std::string node_fqn_;
  std::unique_ptr<Listener> listener_;
  eprosima::fastdds::dds::DataReader* reader_{nullptr};
  std::atomic<bool> dds_drain_scheduled_{false};
  std::atomic<int> matched_publishers_{0};
  std::mutex intra_mutex_;
  std::deque<std::pair<std::shared_ptr<const void>, Gid>> intra_queue_;
  bool intra_drain_scheduled_{false};
};

template <class T>
class Subscription : public SubscriptionBase {
 public:
  using SharedPtr = std::shared_ptr<Subscription<T>>;
  using Callback = std::function<void(const std::shared_ptr<const T>&, const MessageInfo&)>;

  Subscription(Node& node, const std::string& topic, const QoS& qos, Callback callback)
      : SubscriptionBase(node, topic, MessageTraits<T>::dds_name, MessageTraits<T>::type_hash, qos,
                         detail::max_size_hint<T>(), true),
        callback_(std::move(callback)) {}

 protected:
  void handle_intra(const std::shared_ptr<const void>& msg, const MessageInfo& info) override {
    callback_(std::static_pointer_cast<const T>(msg), info);
  }
  void handle_serialized(const std::vector<uint8_t>& cdr, const MessageInfo& info) override;

 private:
  Callback callback_;
};

/// Reports a sample that could not be deserialized (defined in subscription.cpp).
void report_bad_sample(Node& node, const std::string& topic, const std::string& type);

template <class T>
void Subscription<T>::handle_serialized(const std::vector<uint8_t>& cdr, const MessageInfo& info) {
  auto msg = std::make_shared<T>();
  if (!detail::deserialize(cdr, *msg)) {
    report_bad_sample(node(), topic(), MessageTraits<T>::ros_name);
    return;
  }
  callback_(std::shared_ptr<const T>(std::move(msg)), info);
}

class GenericSubscription : public SubscriptionBase {
 public:
  using SharedPtr = std::shared_ptr<GenericSubscription>;
  using Callback = std::function<void(const std::vector<uint8_t>& cdr, const MessageInfo&)>;
  GenericSubscription(Node& node, const std::string& topic, const std::string& dds_type,
                      const std::string& type_hash, const QoS& qos, Callback callback)
      : SubscriptionBase(node, topic, dds_type, type_hash, qos, 4096, false),
        callback_(std::move(callback)) {}

 protected:
  void handle_intra(const std::shared_ptr<const void>&, const MessageInfo&) override {}
  void handle_serialized(const std::vector<uint8_t>& cdr, const MessageInfo& info) override {
    callback_(cdr, info);
  }

 private:
  Callback callback_;
};

}  // namespace veer
