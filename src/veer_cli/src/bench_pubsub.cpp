#include "bench_pubsub.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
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
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fstream>
#include <geometry_msgs/msg/twist.hpp>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <sensor_msgs/msg/laser_scan.hpp>
#include <sstream>
#include <thread>
#include <vector>

#include "veer_runtime/error.hpp"
#include "veer_runtime/node.hpp"

namespace veer::cli {
namespace {

namespace dds = eprosima::fastdds::dds;
using geometry_msgs::msg::Twist;
using sensor_msgs::msg::LaserScan;

int64_t now_ns() { return Clock::steady_now().ns; }

/// Latency: reliable, keep last 1000, sent at 1 kHz. Throughput: best effort, keep last 1000,
/// sent back to back in bursts of kWindow messages with a 1 ms pause after each (so that
/// socket buffers drain); what arrives is counted, so the rate and the loss are both seen.
/// A reliable burst would measure Fast DDS's heartbeat period (3 s) more than the transport.
QoS bench_qos(const std::string& phase) {
  return phase == "throughput" ? QoS{}.best_effort().keep_last(1000)
                               : QoS{}.reliable().keep_last(1000);
}
constexpr int kWindow = 100;

// ------------------------------------------------------------ messages carrying a send time
// A negative sequence number marks a warm-up message, which receivers skip.
void stamp(Twist& m, int64_t t, int seq) {
  m.linear().x(static_cast<double>(t));
  m.angular().z(seq);
}
int64_t sent_at(const Twist& m) { return static_cast<int64_t>(m.linear().x()); }
bool is_warmup(const Twist& m) { return m.angular().z() < 0; }

LaserScan make_scan(int ranges) {
  LaserScan s;
  s.header().frame_id("laser");
  s.angle_min(-3.14159f);
  s.angle_max(3.14159f);
  s.angle_increment(6.28318f / ranges);
  s.range_min(0.5f);
  s.range_max(35.0f);
  s.ranges(std::vector<float>(ranges, 3.0f));
  return s;
}
void stamp(LaserScan& m, int64_t t, int seq) {
  m.header().stamp().sec(static_cast<int32_t>(t / 1000000000));
  m.header().stamp().nanosec(static_cast<uint32_t>(t % 1000000000));
  m.time_increment(seq < 0 ? -1.0f : 0.0f);
}
bool is_warmup(const LaserScan& m) { return m.time_increment() < 0; }
int64_t sent_at(const LaserScan& m) {
  return static_cast<int64_t>(m.header().stamp().sec()) * 1000000000 + m.header().stamp().nanosec();
}

// ------------------------------------------------------------ what a receiver collects
struct Samples {
  std::mutex mutex;
  std::vector<int64_t> latencies;
  int64_t first{0}, last{0};
  std::atomic<int> count{0};
  void add(int64_t sent) {
    const int64_t t = now_ns();
    std::lock_guard<std::mutex> lock(mutex);
    latencies.push_back(t - sent);
    if (first == 0) first = t;
    last = t;
    ++count;
  }
};

struct Result {
  std::string impl, transport, type, phase;
  int sent{0}, received{0};
  double median_us{0}, p99_us{0}, rate_hz{0}, mbps{0};
};

double percentile(std::vector<int64_t> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1)));
  return static_cast<double>(v[i]) / 1000.0;
}

// ------------------------------------------------------------ plain Fast DDS pair
/// The plain pair uses the same transports as Veer (configure_transports) and nothing else of
/// Veer's runtime.
dds::DomainParticipant* plain_participant() {
  auto* f = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos q = f->get_default_participant_qos();
  const auto opts = ContextOptions::from_environment();
  configure_transports(opts, q);
  auto* p = f->create_participant(opts.domain_id, q);
  if (p == nullptr) throw Error("cannot create the plain Fast DDS participant");
  return p;
}

template <class T>
class PlainReader : public dds::DataReaderListener {
 public:
  PlainReader(dds::DomainParticipant* p, dds::Topic* topic, Samples& s, const std::string& phase)
      : samples_(s) {
    sub_ = p->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    dds::DataReaderQos q = sub_->get_default_datareader_qos();
    to_reader_qos(bench_qos(phase), q);
    reader_ = sub_->create_datareader(topic, q, this);
  }
  void on_data_available(dds::DataReader* r) override {
    T msg;
    dds::SampleInfo info;
    while (r->take_next_sample(&msg, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data && !is_warmup(msg)) samples_.add(sent_at(msg));
    }
  }

 private:
  Samples& samples_;
  dds::Subscriber* sub_{nullptr};
  dds::DataReader* reader_{nullptr};
};

struct PlainWriter : public dds::DataWriterListener {
  PlainWriter(dds::DomainParticipant* p, dds::Topic* topic, const std::string& phase) {
    pub = p->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    dds::DataWriterQos q = pub->get_default_datawriter_qos();
    to_writer_qos(bench_qos(phase), q);
    q.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(5, 0);
    writer = pub->create_datawriter(topic, q, this);
  }
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& s) override {
    matched = s.current_count;
  }
  dds::Publisher* pub{nullptr};
  dds::DataWriter* writer{nullptr};
  std::atomic<int> matched{0};
};

template <class T>
dds::Topic* plain_topic(dds::DomainParticipant* p) {
  dds::TypeSupport ts(new typename MessageTraits<T>::PubSubType());
  ts.register_type(p);
  return p->create_topic("rt/veer_bench", ts.get_type_name(), dds::TOPIC_QOS_DEFAULT);
}

// ------------------------------------------------------------ the sending loop
template <class T, class Publish, class Ack>
void send_all(T msg, int count, bool paced, const Publish& publish, const Ack& acknowledged) {
  auto next = std::chrono::steady_clock::now();
  for (int i = 0; i < count; ++i) {
    if (paced) {
      next += std::chrono::milliseconds(1);
      std::this_thread::sleep_until(next);
    }
    stamp(msg, now_ns(), i);
    publish(msg);
    if (!paced && (i + 1) % kWindow == 0) {
      acknowledged();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
}

/// Sends warm-up messages and waits for their acknowledgment, so that discovery and the first
/// reliable handshakes are over before anything is measured.
template <class T, class Publish, class Ack>
void warm_up(T msg, const Publish& publish, const Ack& acknowledged) {
  for (int i = 0; i < 50; ++i) {
    stamp(msg, now_ns(), -1);
    publish(msg);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  acknowledged();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
}

bool wait_for(const std::function<bool()>& pred, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!pred()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

/// Waits until `count` arrived or nothing arrived for 5 s.
void wait_received(Samples& s, int count) {
  int last = -1;
  auto idle_since = std::chrono::steady_clock::now();
  while (s.count.load() < count) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    const int c = s.count.load();
    if (c != last) {
      last = c;
      idle_since = std::chrono::steady_clock::now();
    } else if (std::chrono::steady_clock::now() - idle_since > std::chrono::seconds(5)) {
      break;
    }
  }
}

template <class T>
std::size_t payload_bytes(const T& msg) {
  return detail::serialize(msg).size();
}

Result summarize(const std::string& impl, const std::string& transport, const std::string& type,
                 const std::string& phase, int sent, Samples& s, std::size_t bytes) {
  std::lock_guard<std::mutex> lock(s.mutex);
  Result r{impl, transport, type, phase, sent, static_cast<int>(s.latencies.size())};
  r.median_us = percentile(s.latencies, 0.5);
  r.p99_us = percentile(s.latencies, 0.99);
  if (s.last > s.first && r.received > 1) {
    r.rate_hz = (r.received - 1) / (static_cast<double>(s.last - s.first) * 1e-9);
    r.mbps = r.rate_hz * static_cast<double>(bytes) / 1e6;
  }
  return r;
}

// ------------------------------------------------------------ one measurement in one process
template <class T>
Result measure_in_process(const std::string& impl, const std::string& type, const T& proto,
                          const std::string& phase, int count) {
  Samples samples;
  const bool paced = phase == "latency";
  if (impl == "veer") {
    auto ctx = Context::create();
    NodeOptions a, b;
    a.name = "bench_pub";
    b.name = "bench_sub";
    a.parameter_services = b.parameter_services = false;
    Node pn(ctx, a), sn(ctx, b);
    auto pub = pn.create_publisher<T>("/veer_bench", bench_qos(phase));
    auto sub = sn.create_subscription<T>("/veer_bench", bench_qos(phase), [&](const T& m) {
      if (!is_warmup(m)) samples.add(sent_at(m));
    });
    std::thread spin([&] { ctx->executor().spin(); });
    // Best effort intra-process: nothing to wait for between bursts (the queue holds 1000).
    auto publish = [&](const T& m) { pub->publish(m); };
    auto ack = [] {};
    warm_up(proto, publish, ack);
    send_all(proto, count, paced, publish, ack);
    wait_received(samples, count);
    ctx->executor().shutdown();
    spin.join();
  } else {
    auto* p = plain_participant();
    auto* topic = plain_topic<T>(p);
    PlainReader<T> reader(p, topic, samples, phase);
    PlainWriter writer(p, topic, phase);
    wait_for([&] { return writer.matched.load() > 0; }, std::chrono::seconds(20));
    auto publish = [&](const T& m) { writer.writer->write(const_cast<T*>(&m)); };
    auto ack = [&] {
      writer.writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(10, 0));
    };
    warm_up(proto, publish, ack);
    send_all(proto, count, paced, publish, ack);
    wait_received(samples, count);
    p->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(p);
  }
  return summarize(impl, "intra-process", type, phase, count, samples, payload_bytes(proto));
}

// ------------------------------------------------------------ across two processes
std::string self_exe() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) throw Error("cannot find the veer executable");
  buf[n] = 0;
  return buf;
}

template <class T>
Result measure_across(const std::string& impl, const std::string& type, const T& proto,
                      const std::string& phase, int count) {
  const std::string cmd = self_exe() + " bench pubsub --role sub --impl " + impl + " --type " +
                          type + " --phase " + phase + " --count " + std::to_string(count);
  FILE* child = popen(cmd.c_str(), "r");
  if (child == nullptr) throw Error("cannot start the subscriber process");
  const bool paced = phase == "latency";
  if (impl == "veer") {
    auto ctx = Context::create();
    NodeOptions a;
    a.name = "bench_pub";
    a.parameter_services = false;
    Node pn(ctx, a);
    auto pub = pn.create_publisher<T>("/veer_bench", bench_qos(phase));
    if (!wait_for([&] { return pub->remote_subscription_count() > 0; }, std::chrono::seconds(30))) {
      pclose(child);
      throw Error("the subscriber process did not match within 30 s");
    }
    auto publish = [&](const T& m) { pub->publish(m); };
    auto ack = [&] { pub->wait_for_acknowledgments(std::chrono::seconds(10)); };
    warm_up(proto, publish, ack);
    send_all(proto, count, paced, publish, ack);
    pub->wait_for_acknowledgments(std::chrono::seconds(10));
  } else {
    auto* p = plain_participant();
    auto* topic = plain_topic<T>(p);
    PlainWriter writer(p, topic, phase);
    if (!wait_for([&] { return writer.matched.load() > 0; }, std::chrono::seconds(30))) {
      pclose(child);
      throw Error("the subscriber process did not match within 30 s");
    }
    auto publish = [&](const T& m) { writer.writer->write(const_cast<T*>(&m)); };
    auto ack = [&] {
      writer.writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(10, 0));
    };
    warm_up(proto, publish, ack);
    send_all(proto, count, paced, publish, ack);
    writer.writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(10, 0));
    p->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(p);
  }
  // The child prints its latencies (ns) and first/last arrival times, one per line.
  Samples s;
  char line[128];
  int n = 0;
  while (fgets(line, sizeof(line), child) != nullptr) {
    long long a = 0, b = 0;
    if (std::sscanf(line, "span %lld %lld", &a, &b) == 2) {
      s.first = a;
      s.last = b;
    } else if (std::sscanf(line, "%lld", &a) == 1) {
      s.latencies.push_back(a);
      ++n;
    }
  }
  pclose(child);
  s.count = n;
  return summarize(impl, "inter-process", type, phase, count, s, payload_bytes(proto));
}

template <class T>
int run_subscriber(const std::string& impl, const std::string& phase, int count) {
  Samples samples;
  if (impl == "veer") {
    auto ctx = Context::create();
    NodeOptions b;
    b.name = "bench_sub";
    b.parameter_services = false;
    Node sn(ctx, b);
    auto sub = sn.create_subscription<T>("/veer_bench", bench_qos(phase), [&](const T& m) {
      if (!is_warmup(m)) samples.add(sent_at(m));
    });
    std::thread spin([&] { ctx->executor().spin(); });
    wait_for([&] { return samples.count.load() > 0; }, std::chrono::seconds(60));
    wait_received(samples, count);
    ctx->executor().shutdown();
    spin.join();
  } else {
    auto* p = plain_participant();
    auto* topic = plain_topic<T>(p);
    {
      PlainReader<T> reader(p, topic, samples, phase);
      wait_for([&] { return samples.count.load() > 0; }, std::chrono::seconds(60));
      wait_received(samples, count);
      p->delete_contained_entities();
    }
    dds::DomainParticipantFactory::get_instance()->delete_participant(p);
  }
  std::lock_guard<std::mutex> lock(samples.mutex);
  std::printf("span %lld %lld\n", static_cast<long long>(samples.first),
              static_cast<long long>(samples.last));
  for (auto l : samples.latencies) std::printf("%lld\n", static_cast<long long>(l));
  std::fflush(stdout);
  return 0;
}

void print(const Result& r) {
  std::printf("%-6s %-14s %-6s %-10s %7d/%-7d %10.1f %10.1f %12.0f %9.1f\n", r.impl.c_str(),
              r.transport.c_str(), r.type.c_str(), r.phase.c_str(), r.received, r.sent, r.median_us,
              r.p99_us, r.rate_hz, r.mbps);
  std::fflush(stdout);
}

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

/// The round-wise medians of several runs of one configuration.
Result combine(const std::vector<Result>& runs) {
  Result r = runs.front();
  std::vector<double> med, p99, rate, mbps;
  r.sent = r.received = 0;
  for (const auto& x : runs) {
    med.push_back(x.median_us);
    p99.push_back(x.p99_us);
    rate.push_back(x.rate_hz);
    mbps.push_back(x.mbps);
    r.sent += x.sent;
    r.received += x.received;
  }
  r.median_us = median_of(med);
  r.p99_us = median_of(p99);
  r.rate_hz = median_of(rate);
  r.mbps = median_of(mbps);
  return r;
}

}  // namespace

int run_pubsub_bench(const PubSubBenchOptions& o) {
  if (o.role == "sub") {
    if (o.type == "twist") return run_subscriber<Twist>(o.impl, o.phase, o.count);
    return run_subscriber<LaserScan>(o.impl, o.phase, o.count);
  }
  std::vector<Result> results;
  std::printf("%-6s %-14s %-6s %-10s %15s %10s %10s %12s %9s\n", "impl", "transport", "type",
              "phase", "received/sent", "median_us", "p99_us", "msgs_per_s", "MB_per_s");
  const Twist twist;
  const LaserScan scan = make_scan(o.scan_ranges);
  for (const std::string transport : {"intra-process", "inter-process"}) {
    for (const std::string type : {"twist", "scan"}) {
      for (const std::string phase : {"latency", "throughput"}) {
        const int count = phase == "latency" ? o.latency_count : o.throughput_count;
        std::map<std::string, std::vector<Result>> runs;
        // Rounds alternate the two implementations so that both see the same machine load.
        for (int round = 0; round < o.rounds; ++round) {
          for (const std::string impl : {"plain", "veer"}) {
            Result r;
            if (transport == "intra-process") {
              r = type == "twist" ? measure_in_process(impl, type, twist, phase, count)
                                  : measure_in_process(impl, type, scan, phase, count);
            } else {
              r = type == "twist" ? measure_across(impl, type, twist, phase, count)
                                  : measure_across(impl, type, scan, phase, count);
            }
            runs[impl].push_back(r);
          }
        }
        const Result plain = combine(runs["plain"]);
        const Result veer = combine(runs["veer"]);
        print(plain);
        print(veer);
        if (phase == "latency") {
          std::printf("%-6s %-14s %-6s %-10s %15s %10.2f %10.2f\n", "ratio", transport.c_str(),
                      type.c_str(), phase.c_str(), "veer/plain", veer.median_us / plain.median_us,
                      veer.p99_us / plain.p99_us);
        } else {
          std::printf("%-6s %-14s %-6s %-10s %15s %10s %10s %12.2f\n", "ratio", transport.c_str(),
                      type.c_str(), phase.c_str(), "veer/plain", "", "",
                      veer.rate_hz / plain.rate_hz);
        }
        std::fflush(stdout);
        results.push_back(plain);
        results.push_back(veer);
      }
    }
  }
  if (!o.out_json.empty()) {
    std::ofstream out(o.out_json);
    out << "[\n";
    for (std::size_t i = 0; i < results.size(); ++i) {
      const auto& r = results[i];
      out << "  {\"impl\": \"" << r.impl << "\", \"transport\": \"" << r.transport
          << "\", \"type\": \"" << r.type << "\", \"phase\": \"" << r.phase
          << "\", \"sent\": " << r.sent << ", \"received\": " << r.received
          << ", \"median_us\": " << r.median_us << ", \"p99_us\": " << r.p99_us
          << ", \"msgs_per_s\": " << r.rate_hz << ", \"mb_per_s\": " << r.mbps << "}"
          << (i + 1 < results.size() ? ",\n" : "\n");
    }
    out << "]\n";
  }
  return 0;
}

}  // namespace veer::cli
