// veer topic list | echo | pub | hz | info: the ros2 topic verbs on Veer's runtime.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <thread>
#include <veer_interfaces/dynamic_message.hpp>
#include <veer_interfaces/type_registry.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "veer_runtime/detail/guid.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/graph.hpp"

namespace veer::cli {
namespace {

std::string fq_topic(const std::string& t) { return names::expand(t, "_veer_cli", "/"); }

struct QosFlags {
  std::string reliability;  // "", reliable, best_effort
  std::string durability;   // "", volatile, transient_local
  int depth{-1};
};

void add_qos_flags(CLI::App* c, QosFlags& q) {
  c->add_option("--qos-reliability", q.reliability, "reliable or best_effort")
      ->check(CLI::IsMember({"reliable", "best_effort"}));
  c->add_option("--qos-durability", q.durability, "volatile or transient_local")
      ->check(CLI::IsMember({"volatile", "transient_local"}));
  c->add_option("--qos-depth", q.depth, "history depth")->check(CLI::PositiveNumber);
}

void apply_qos_flags(const QosFlags& f, QoS& q) {
  if (f.reliability == "reliable") q.reliable();
  if (f.reliability == "best_effort") q.best_effort();
  if (f.durability == "volatile") q.durability_volatile();
  if (f.durability == "transient_local") q.transient_local();
  if (f.depth > 0) q.keep_last(static_cast<std::size_t>(f.depth));
}

// ------------------------------------------------------------------ list
int topic_list(bool show_types, bool include_hidden, double wait_s) {
  auto s = CliSession::create();
  s.settle(wait_s);
  std::map<std::string, std::set<std::string>> topics;
  for (const auto& e : s.context->graph().endpoints()) {
    const std::string t = names::dds_to_topic(e.dds_topic);
    if (t.empty() || (!include_hidden && names::is_hidden(t))) continue;
    topics[t].insert(names::dds_to_ros_type(e.dds_type));
  }
  for (const auto& [t, types] : topics) {
    std::cout << t;
    if (show_types) {
      std::cout << " [";
      bool first = true;
      for (const auto& ty : types) {
        std::cout << (first ? "" : ", ") << ty;
        first = false;
      }
      std::cout << "]";
    }
    std::cout << "\n";
  }
  return 0;
}

// ------------------------------------------------------------------ echo
struct EchoOptions {
  std::string topic;
  std::string type;
  bool once{false};
  int count{0};
  double timeout_s{0};
  double discovery_s{5.0};
  bool no_arr{false};
  bool no_str{false};
  bool flow_style{false};
  int truncate_length{-1};
  QosFlags qos;
};

int topic_echo(const EchoOptions& o) {
  auto s = CliSession::create();
  const std::string topic = fq_topic(o.topic);
  const std::string type = o.type.empty() ? discover_topic_type(s, topic, o.discovery_s) : o.type;
  const auto& desc = find_message_type(type);
  // As ros2 topic echo: reliable only if every publisher is, transient local likewise.
  QoS q = qos::sensor_data();
  bool all_reliable = true, all_tl = true, any = false;
  for (const auto& e : s.context->graph().endpoints()) {
    if (e.dds_topic != names::topic_to_dds(topic) || !e.is_writer) continue;
    any = true;
    all_reliable = all_reliable && e.qos.reliability == Reliability::Reliable;
    all_tl = all_tl && e.qos.durability == Durability::TransientLocal;
  }
  if (any && all_reliable) q.reliable();
  if (any && all_tl) q.transient_local();
  apply_qos_flags(o.qos, q);
  introspection::YamlOptions yo;
  yo.no_arr = o.no_arr;
  yo.no_str = o.no_str;
  yo.flow_style = o.flow_style;
  yo.truncate_length = o.truncate_length;
  const int limit = o.once ? 1 : o.count;
  std::atomic<int> received{0};
  std::mutex out_mutex;
  auto sub = s.node->create_generic_subscription(
      topic, type, q, [&](const std::vector<uint8_t>& cdr, const MessageInfo&) {
        if (limit > 0 && received.load() >= limit) return;
        std::string text;
        try {
          text = introspection::to_yaml(desc, cdr.data(), cdr.size(), yo);
        } catch (const std::exception& e) {
          std::cerr << "veer: warning: cannot decode a message on " << topic << ": " << e.what()
                    << "\n";
          return;
        }
        std::lock_guard<std::mutex> lock(out_mutex);
        std::cout << text;
        if (!text.empty() && text.back() != '\n') std::cout << "\n";
        std::cout << "---" << std::endl;
        ++received;
      });
  Executor::install_signal_handlers();
  auto done = [&] { return limit > 0 && received.load() >= limit; };
  if (o.timeout_s > 0) {
    s.context->executor().spin_until(
        done, std::chrono::milliseconds(static_cast<int64_t>(o.timeout_s * 1000)));
    if (!done() && limit > 0) {
      throw Error("timed out after " + std::to_string(o.timeout_s).substr(0, 5) +
                  " s waiting for messages on '" + topic + "'");
    }
    return 0;
  }
  s.context->executor().spin_until(done, std::chrono::hours(24 * 365));
  return 0;
}

// ------------------------------------------------------------------ pub
struct PubOptions {
  std::string topic;
  std::string type;
  std::string values{"{}"};
  bool once{false};
  int times{0};
  double rate{1.0};
  int wait_matching{-1};
  double max_wait_s{5.0};
  QosFlags qos;
};

int topic_pub(const PubOptions& o) {
  const auto& desc = find_message_type(o.type);
  YAML::Node values;
  try {
    values = YAML::Load(o.values);
  } catch (const YAML::Exception& e) {
    throw Error("VALUES '" + o.values + "' is not valid YAML: " + e.msg);
  }
  if (values.IsNull()) values = YAML::Node(YAML::NodeType::Map);
  if (!values.IsMap()) throw Error("VALUES must be a YAML map such as \"{data: hello}\"");
  std::vector<uint8_t> cdr;
  try {
    cdr = introspection::encode(desc, values);
  } catch (const std::exception& e) {
    throw Error("VALUES do not fit " + o.type + ": " + e.what());
  }
  if (!(o.rate > 0) || !std::isfinite(o.rate)) throw Error("--rate must be a positive number");
  auto s = CliSession::create();
  QoS q = qos::default_profile();
  apply_qos_flags(o.qos, q);
  const std::string topic = fq_topic(o.topic);
  auto pub = s.node->create_generic_publisher(topic, o.type, q);
  const int times = o.once ? 1 : o.times;
  const int wait_for = o.wait_matching >= 0 ? o.wait_matching : (times > 0 ? 1 : 0);
  if (wait_for > 0) {
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::milliseconds(static_cast<int64_t>(o.max_wait_s * 1000));
    while (pub->subscription_count() < static_cast<std::size_t>(wait_for) &&
           std::chrono::steady_clock::now() < deadline && !Executor::interrupted()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (pub->subscription_count() < static_cast<std::size_t>(wait_for)) {
      std::cerr << "veer: warning: no subscription matched on '" << topic << "' within "
                << o.max_wait_s << " s; publishing anyway\n";
    }
  }
  Executor::install_signal_handlers();
  std::cout << "publisher: beginning loop" << std::endl;
  const auto period = std::chrono::duration<double>(1.0 / o.rate);
  auto next = std::chrono::steady_clock::now();
  for (int i = 1; times <= 0 || i <= times; ++i) {
    if (Executor::interrupted()) break;
    pub->publish(cdr);
    std::cout << "publishing #" << i << ": "
              << introspection::to_yaml(desc, cdr.data(), cdr.size(), {true, false, false, -1})
              << std::endl;
    if (times > 0 && i == times) break;
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    std::this_thread::sleep_until(next);
  }
  pub->wait_for_acknowledgments(std::chrono::seconds(2));
  return 0;
}

// ------------------------------------------------------------------ hz
int topic_hz(const std::string& topic_in, int window, int count, double discovery_s) {
  auto s = CliSession::create();
  const std::string topic = fq_topic(topic_in);
  const std::string type = discover_topic_type(s, topic, discovery_s);
  std::mutex m;
  std::deque<double> stamps;
  int total = 0;
  auto sub = s.node->create_generic_subscription(
      topic, type, qos::sensor_data(), [&](const std::vector<uint8_t>&, const MessageInfo&) {
        std::lock_guard<std::mutex> lock(m);
        stamps.push_back(Clock::steady_now().seconds());
        while (static_cast<int>(stamps.size()) > window + 1) stamps.pop_front();
        ++total;
      });
  Executor::install_signal_handlers();
  auto& ex = s.context->executor();
  int reports = 0;
  while (!Executor::interrupted() && (count <= 0 || reports < count)) {
    ex.spin_until([] { return false; }, std::chrono::seconds(1));
    std::lock_guard<std::mutex> lock(m);
    if (stamps.size() < 2) {
      std::cout << "no new messages" << std::endl;
      continue;
    }
    std::vector<double> d;
    for (std::size_t i = 1; i < stamps.size(); ++i) d.push_back(stamps[i] - stamps[i - 1]);
    double mean = 0;
    for (double x : d) mean += x;
    mean /= d.size();
    double var = 0;
    for (double x : d) var += (x - mean) * (x - mean);
    const double sd = std::sqrt(var / d.size());
    std::printf("average rate: %.3f\n\tmin: %.3fs max: %.3fs std dev: %.5fs window: %zu\n",
                1.0 / mean, *std::min_element(d.begin(), d.end()),
                *std::max_element(d.begin(), d.end()), sd, d.size() + 1);
    std::fflush(stdout);
    ++reports;
  }
  return 0;
}

// ------------------------------------------------------------------ info
int topic_info(const std::string& topic_in, bool verbose, double wait_s) {
  auto s = CliSession::create();
  const std::string topic = fq_topic(topic_in);
  const std::string dds = names::topic_to_dds(topic);
  s.context->graph().wait_for(
      [&] {
        return s.context->graph().count(dds, true) + s.context->graph().count(dds, false) > 0;
      },
      std::chrono::milliseconds(static_cast<int64_t>(wait_s * 1000)));
  s.settle(wait_s);
  std::vector<EndpointInfo> pubs, subs;
  std::set<std::string> types;
  for (const auto& e : s.context->graph().endpoints()) {
    if (e.dds_topic != dds) continue;
    (e.is_writer ? pubs : subs).push_back(e);
    types.insert(names::dds_to_ros_type(e.dds_type));
  }
  if (types.empty()) throw Error("unknown topic '" + topic + "'");
  std::cout << "Type: ";
  bool first = true;
  for (const auto& t : types) {
    std::cout << (first ? "" : "; ") << t;
    first = false;
  }
  std::cout << "\n\nPublisher count: " << pubs.size() << "\n\n";
  auto print = [&](const EndpointInfo& e) {
    const NodeInfo n = s.context->graph().node_of(e.gid);
    std::cout << "Node name: " << (n.name.empty() ? "_NODE_NAME_UNKNOWN_" : n.name) << "\n"
              << "Node namespace: " << (n.name.empty() ? "_NODE_NAMESPACE_UNKNOWN_" : n.ns) << "\n"
              << "Topic type: " << names::dds_to_ros_type(e.dds_type) << "\n"
              << "Topic type hash: " << (e.type_hash.empty() ? "INVALID" : e.type_hash) << "\n"
              << "Endpoint type: " << (e.is_writer ? "PUBLISHER" : "SUBSCRIPTION") << "\n"
              << "GID: " << detail::gid_to_string(e.gid) << "\n"
              << "QoS profile:\n"
              << "  Reliability: "
              << (e.qos.reliability == Reliability::Reliable ? "RELIABLE" : "BEST_EFFORT") << "\n"
              << "  History (Depth): UNKNOWN\n"
              << "  Durability: "
              << (e.qos.durability == Durability::Volatile ? "VOLATILE" : "TRANSIENT_LOCAL")
              << "\n\n";
  };
  if (verbose)
    for (const auto& e : pubs) print(e);
  std::cout << "Subscription count: " << subs.size() << "\n\n";
  if (verbose)
    for (const auto& e : subs) print(e);
  return 0;
}

}  // namespace

void add_topic_commands(CLI::App& root, int& rc) {
  auto* topic = root.add_subcommand("topic", "Inspect and use topics (as ros2 topic does).");
  topic->require_subcommand(1);

  static bool show_types = false, include_hidden = false;
  static double list_wait = 3.0;
  auto* list = topic->add_subcommand("list", "List the topics seen on the network.");
  list->add_flag("-t,--show-types", show_types, "Show each topic's type.");
  list->add_flag("-a,--include-hidden-topics", include_hidden, "Show hidden topics too.");
  list->add_option("--wait", list_wait, "Longest wait for discovery, in seconds.")
      ->capture_default_str();
  list->callback([&] { rc = topic_list(show_types, include_hidden, list_wait); });

  static EchoOptions eo;
  auto* echo = topic->add_subcommand("echo", "Print the messages of a topic as YAML.");
  echo->add_option("topic", eo.topic, "Topic name, e.g. /cmd_vel.")->required();
  echo->add_option("type", eo.type, "Message type (found from the graph when omitted).");
  echo->add_flag("--once", eo.once, "Print one message and exit.");
  echo->add_option("--count", eo.count, "Print N messages and exit.");
  echo->add_option("--timeout", eo.timeout_s,
                   "Give up after S seconds (exit 1 with --once/--count).");
  echo->add_option("--discovery-timeout", eo.discovery_s, "Seconds to find the type.")
      ->capture_default_str();
  echo->add_flag("--no-arr", eo.no_arr, "Do not print arrays.");
  echo->add_flag("--no-str", eo.no_str, "Do not print strings.");
  echo->add_flag("--flow-style", eo.flow_style, "Print in YAML flow style.");
  echo->add_option("--truncate-length", eo.truncate_length, "Truncate arrays and strings.");
  add_qos_flags(echo, eo.qos);
  echo->callback([&] { rc = topic_echo(eo); });

  static PubOptions po;
  auto* pub = topic->add_subcommand("pub", "Publish a message given as YAML.");
  pub->add_option("topic", po.topic, "Topic name.")->required();
  pub->add_option("type", po.type, "Message type, e.g. geometry_msgs/msg/Twist.")->required();
  pub->add_option("values", po.values, "Field values as YAML, e.g. \"{linear: {x: 0.2}}\".");
  pub->add_flag("-1,--once", po.once, "Publish once and exit.");
  pub->add_option("-t,--times", po.times, "Publish N times and exit.");
  pub->add_option("-r,--rate", po.rate, "Messages per second.")->capture_default_str();
  pub->add_option("-w,--wait-matching-subscriptions", po.wait_matching,
                  "Wait for N matched subscriptions first (1 with --once/--times).");
  pub->add_option("--max-wait-time-secs", po.max_wait_s, "How long to wait for them.")
      ->capture_default_str();
  add_qos_flags(pub, po.qos);
  pub->callback([&] { rc = topic_pub(po); });

  static std::string hz_topic;
  static int hz_window = 10000, hz_count = 0;
  static double hz_discovery = 5.0;
  auto* hz = topic->add_subcommand("hz", "Print the rate of a topic.");
  hz->add_option("topic", hz_topic, "Topic name.")->required();
  hz->add_option("-w,--window", hz_window, "Window size in messages.")->capture_default_str();
  hz->add_option("--count", hz_count, "Print N reports and exit.");
  hz->add_option("--discovery-timeout", hz_discovery, "Seconds to find the type.")
      ->capture_default_str();
  hz->callback([&] { rc = topic_hz(hz_topic, hz_window, hz_count, hz_discovery); });

  static std::string info_topic;
  static bool info_verbose = false;
  static double info_wait = 5.0;
  auto* info = topic->add_subcommand("info", "Print a topic's type, publishers and subscriptions.");
  info->add_option("topic", info_topic, "Topic name.")->required();
  info->add_flag("-v,--verbose", info_verbose, "Print every endpoint with node and QoS.");
  info->add_option("--wait", info_wait, "Longest wait for discovery, in seconds.")
      ->capture_default_str();
  info->callback([&] { rc = topic_info(info_topic, info_verbose, info_wait); });
}

}  // namespace veer::cli
