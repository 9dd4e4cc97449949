// Intra-process delivery: publishers hand shared messages straight to the subscriptions of the
// same process; DDS carries them only to other processes. A subscription's DDS reader drops
// samples written by this process's typed writers, so nothing arrives twice.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace veer {

class SubscriptionBase;
class PublisherBase;

using Gid = std::array<uint8_t, 16>;

class IntraProcess {
 public:
  void add_subscription(const std::string& topic, const std::shared_ptr<SubscriptionBase>& sub);
  void remove_subscription(const std::string& topic, const SubscriptionBase* sub);
  /// The live subscriptions of `topic` in this process.
  std::vector<std::shared_ptr<SubscriptionBase>> subscriptions(const std::string& topic) const;

  void add_publisher(const std::string& topic, PublisherBase* pub);
  void remove_publisher(const std::string& topic, const PublisherBase* pub);
  std::vector<PublisherBase*> publishers(const std::string& topic) const;

  /// DDS writers and readers whose samples move intra-process inside this process.
  void add_writer(const Gid& gid);
  void remove_writer(const Gid& gid);
  bool is_intra_writer(const Gid& gid) const;
  void add_reader(const Gid& gid);
  void remove_reader(const Gid& gid);
  bool is_intra_reader(const Gid& gid) const;

  /// Guards publisher lifetimes while a publisher replays its transient-local cache.
  std::recursive_mutex& publishers_mutex() const { return publishers_mutex_; }

 private:
  mutable std::mutex mutex_;
  mutable std::recursive_mutex publishers_mutex_;
  std::map<std::string, std::vector<std::weak_ptr<SubscriptionBase>>> subscriptions_;
  std::map<std::string, std::vector<PublisherBase*>> publishers_;
  std::set<Gid> writers_;
  std::set<Gid> readers_;
};

}  // namespace veer
