#include "veer_runtime/intra_process.hpp"

#include <algorithm>

namespace veer {

void IntraProcess::add_subscription(const std::string& topic,
                                    const std::shared_ptr<SubscriptionBase>& sub) {
  std::lock_guard<std::mutex> lock(mutex_);
  subscriptions_[topic].push_back(sub);
}

void IntraProcess::remove_subscription(const std::string& topic, const SubscriptionBase* sub) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = subscriptions_.find(topic);
  if (it == subscriptions_.end()) return;
  auto& v = it->second;
  v.erase(std::remove_if(v.begin(), v.end(),
                         [&](const std::weak_ptr<SubscriptionBase>& w) {
                           auto s = w.lock();
                           return !s || s.get() == sub;
                         }),
          v.end());
}

std::vector<std::shared_ptr<SubscriptionBase>> IntraProcess::subscriptions(
    const std::string& topic) const {
  std::vector<std::shared_ptr<SubscriptionBase>> out;
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = subscriptions_.find(topic);
  if (it == subscriptions_.end()) return out;
  for (const auto& w : it->second) {
    if (auto s = w.lock()) out.push_back(std::move(s));
  }
  return out;
}

void IntraProcess::add_publisher(const std::string& topic, PublisherBase* pub) {
  std::lock_guard<std::recursive_mutex> plock(publishers_mutex_);
  std::lock_guard<std::mutex> lock(mutex_);
  publishers_[topic].push_back(pub);
}

void IntraProcess::remove_publisher(const std::string& topic, const PublisherBase* pub) {
  std::lock_guard<std::recursive_mutex> plock(publishers_mutex_);
  std::lock_guard<std::mutex> lock(mutex_);
  auto& v = publishers_[topic];
  v.erase(std::remove(v.begin(), v.end(), pub), v.end());
}

std::vector<PublisherBase*> IntraProcess::publishers(const std::string& topic) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = publishers_.find(topic);
  return it == publishers_.end() ? std::vector<PublisherBase*>{} : it->second;
}

void IntraProcess::add_writer(const Gid& gid) {
  std::lock_guard<std::mutex> lock(mutex_);
  writers_.insert(gid);
}
void IntraProcess::remove_writer(const Gid& gid) {
  std::lock_guard<std::mutex> lock(mutex_);
  writers_.erase(gid);
}
bool IntraProcess::is_intra_writer(const Gid& gid) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return writers_.count(gid) > 0;
}
void IntraProcess::add_reader(const Gid& gid) {
  std::lock_guard<std::mutex> lock(mutex_);
  readers_.insert(gid);
}
void IntraProcess::remove_reader(const Gid& gid) {
  std::lock_guard<std::mutex> lock(mutex_);
  readers_.erase(gid);
}
bool IntraProcess::is_intra_reader(const Gid& gid) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return readers_.count(gid) > 0;
}

}  // namespace veer
