// Counts of what this process's DDS writers wrote and its DDS readers took, per writer and
// reader pair: the lockstep barrier of a run whose components sit in several participants of
// one process (nothing is in flight once every reader took every sample written to it), and
// the proof that no sample was lost on the way (written against taken, per topic).
//
// Off by default (it costs a lock per sample); enable() before the endpoints are created.
// Only DDS traffic is counted: intra-process hand-overs of one participant cannot be lost.
// A pair counts the samples written after the writer matched the reader, so a late joiner's
// transient-local history is not counted twice (the reader sees the writer's sequence
// numbers).
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "veer_runtime/intra_process.hpp"
#include "veer_runtime/qos.hpp"

namespace veer {

class DeliveryStats {
 public:
  static DeliveryStats& instance();

  void enable();
  bool enabled() const { return enabled_; }

  // Called by the publisher and subscription wrappers.
  void add_writer(const Gid& writer, const std::string& topic, const std::string& type,
                  const QoS& qos);
  void remove_writer(const Gid& writer);
  void writer_matched(const Gid& writer, const Gid& reader, bool matched);
  void written(const Gid& writer, bool ok);
  void add_reader(const Gid& reader, const std::string& topic, const std::string& type,
                  const QoS& qos);
  void remove_reader(const Gid& reader);
  void reader_matched(const Gid& reader, const Gid& writer, bool matched);
  void taken(const Gid& reader, const Gid& writer, uint64_t sequence_number);
  /// A reader was told of new data (on Fast DDS's thread, before the executor takes it).
  void arrived();

  /// True when every writer and reader of this process on one topic, of one type and of
  /// compatible QoS have matched each other (both sides).
  bool discovery_complete() const;
  /// Samples written to readers of this process and not taken yet (matched pairs).
  uint64_t in_flight() const;
  /// Data arrivals so far; wait_for_arrival() waits until there were more than `seen` or
  /// `timeout` passed.
  uint64_t arrivals() const;
  void wait_for_arrival(uint64_t seen, std::chrono::microseconds timeout);

  struct TopicCount {
    std::string topic;
    bool reliable{false};
    uint64_t written{0};        ///< Samples written to the readers of this process (per pair).
    uint64_t taken{0};          ///< Of those, the samples the readers took.
    uint64_t failed_writes{0};  ///< write() calls that failed (a full reliable history).
  };
  /// Per topic, sorted by name, over the endpoints that exist now.
  std::vector<TopicCount> per_topic() const;

 private:
  struct Writer {
    std::string topic, type;
    QoS qos;
    uint64_t sent{0};
    uint64_t failed{0};
    std::map<Gid, uint64_t> matched;  // reader -> `sent` when it matched
  };
  struct Reader {
    std::string topic, type;
    QoS qos;
    std::set<Gid> matched;          // writers
    std::map<Gid, uint64_t> taken;   // writer -> its samples newer than the match
    std::map<Gid, uint64_t> newest;  // writer -> the newest sequence number taken
  };
  // A reader of depth 1 (KEEP_LAST) keeps only the latest sample: what a newer one overwrote
  // before the take is neither in flight nor lost. Of the samples `w` wrote since the match,
  // those the reader `r` is still to take.
  static uint64_t pending(const Writer& w, uint64_t matched_at, const Reader& r, const Gid& writer);

  bool enabled_{false};
  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  uint64_t arrivals_{0};
  std::map<Gid, Writer> writers_;
  std::map<Gid, Reader> readers_;
};

}  // namespace veer
