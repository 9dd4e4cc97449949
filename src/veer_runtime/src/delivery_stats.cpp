#include "veer_runtime/delivery_stats.hpp"

#include <algorithm>

namespace veer {

DeliveryStats& DeliveryStats::instance() {
  static DeliveryStats stats;
  return stats;
}

void DeliveryStats::enable() {
  std::lock_guard<std::mutex> lock(mutex_);
  enabled_ = true;
}

void DeliveryStats::add_writer(const Gid& writer, const std::string& topic,
                               const std::string& type, const QoS& qos) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  Writer& w = writers_[writer];
  w.topic = topic;
  w.type = type;
  w.qos = qos;
}

void DeliveryStats::remove_writer(const Gid& writer) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  writers_.erase(writer);
}

void DeliveryStats::writer_matched(const Gid& writer, const Gid& reader, bool matched) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  // A match may be reported before add_writer (Fast DDS matches on its own threads).
  auto it = writers_.try_emplace(writer).first;
  if (matched) {
    it->second.matched.emplace(reader, it->second.sent);
  } else {
    it->second.matched.erase(reader);
  }
}

void DeliveryStats::written(const Gid& writer, bool ok) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = writers_.find(writer);
  if (it == writers_.end()) return;
  if (ok) {
    ++it->second.sent;
  } else {
    ++it->second.failed;
  }
}

void DeliveryStats::add_reader(const Gid& reader, const std::string& topic,
                               const std::string& type, const QoS& qos) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  Reader& r = readers_[reader];
  r.topic = topic;
  r.type = type;
  r.qos = qos;
}

void DeliveryStats::remove_reader(const Gid& reader) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  readers_.erase(reader);
}

void DeliveryStats::reader_matched(const Gid& reader, const Gid& writer, bool matched) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = readers_.try_emplace(reader).first;
  if (matched) {
    it->second.matched.insert(writer);
  } else {
    it->second.matched.erase(writer);
  }
}

void DeliveryStats::taken(const Gid& reader, const Gid& writer, uint64_t sequence_number) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  auto r = readers_.find(reader);
  auto w = writers_.find(writer);
  if (r == readers_.end() || w == writers_.end()) return;
  auto m = w->second.matched.find(reader);
  // Sequence numbers start at 1: the first sample after the match is `sent at match + 1`.
  if (m == w->second.matched.end() || sequence_number <= m->second) return;
  ++r->second.taken[writer];
  uint64_t& newest = r->second.newest[writer];
  newest = std::max(newest, sequence_number);
}

uint64_t DeliveryStats::pending(const Writer& w, uint64_t matched_at, const Reader& r,
                                const Gid& writer) {
  const auto t = r.taken.find(writer);
  const uint64_t got = t == r.taken.end() ? 0 : t->second;
  if (r.qos.history == History::KeepLast && r.qos.depth == 1) {
    const auto n = r.newest.find(writer);
    const uint64_t newest = n == r.newest.end() ? matched_at : std::max(matched_at, n->second);
    return w.sent > newest ? 1 : 0;
  }
  const uint64_t expected = w.sent - matched_at;
  return expected > got ? expected - got : 0;
}

void DeliveryStats::arrived() {
  if (!enabled_) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++arrivals_;
  }
  arrived_.notify_all();
}

uint64_t DeliveryStats::arrivals() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return arrivals_;
}

bool DeliveryStats::discovery_complete() const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [wg, w] : writers_) {
    for (const auto& [rg, r] : readers_) {
      if (r.topic != w.topic || r.type != w.type || !QoS::compatible(w.qos, r.qos)) continue;
      if (w.matched.count(rg) == 0 || r.matched.count(wg) == 0) return false;
    }
  }
  return true;
}

uint64_t DeliveryStats::in_flight() const {
  std::lock_guard<std::mutex> lock(mutex_);
  uint64_t n = 0;
  for (const auto& [wg, w] : writers_) {
    for (const auto& [rg, at] : w.matched) {
      auto r = readers_.find(rg);
      if (r == readers_.end()) continue;
      n += pending(w, at, r->second, wg);
    }
  }
  return n;
}

void DeliveryStats::wait_for_arrival(uint64_t seen, std::chrono::microseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  arrived_.wait_for(lock, timeout, [&] { return arrivals_ > seen; });
}

std::vector<DeliveryStats::TopicCount> DeliveryStats::per_topic() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::map<std::string, TopicCount> by_topic;
  for (const auto& [wg, w] : writers_) {
    if (w.topic.empty()) continue;  // Matched after it was removed.
    TopicCount& c = by_topic[w.topic];
    c.topic = w.topic;
    c.reliable = c.reliable || w.qos.reliability == Reliability::Reliable;
    c.failed_writes += w.failed;
    for (const auto& [rg, at] : w.matched) {
      auto r = readers_.find(rg);
      if (r == readers_.end()) continue;
      const auto t = r->second.taken.find(wg);
      const uint64_t got = t == r->second.taken.end() ? 0 : t->second;
      // Written to this reader: what it took and what it is still to take.
      c.written += got + pending(w, at, r->second, wg);
      c.taken += got;
    }
  }
  std::vector<TopicCount> out;
  for (auto& [name, c] : by_topic) out.push_back(c);
  return out;
}

}  // namespace veer
