// veer bench bridge: the Foxglove WebSocket bridge's cost on the running stack. The whole stack
// on a world in real time (scenario_nav.launch.yaml, driving between the world's goal and its
// start) and the bridge in a process of its own (veer run), then three phases of equal length:
// no client, 1 client and 3 clients subscribed to every channel. Each phase reports the CPU of
// the bridge's process and of the stack's processes (percent of one core, from /proc) and,
// with clients, the latency the bridge adds: a probe (std_msgs/msg/Header, 50 Hz, its sequence
// number in frame_id) is published from one participant of this process and received both by
// a plain DDS subscription of a second participant and, through the bridge, by the first
// WebSocket client; the added latency is the WebSocket arrival minus the DDS arrival of the same
// probe (median and p99), both on this process's steady clock.
#ifndef ASIO_STANDALONE
#define ASIO_STANDALONE
#endif
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <geometry_msgs/msg/pose_stamped.hpp>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <std_msgs/msg/header.hpp>
#include <thread>
#include <websocketpp/client.hpp>
#include <websocketpp/config/asio_no_tls_client.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "scenario.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/graph.hpp"
#include "veer_runtime/names.hpp"

extern char** environ;

namespace veer::cli {
namespace {

namespace fs = std::filesystem;
using Steady = std::chrono::steady_clock;
using WsClient = websocketpp::client<websocketpp::config::asio_client>;

double seconds_since(Steady::time_point t) {
  return std::chrono::duration<double>(Steady::now() - t).count();
}

// ------------------------------------------------------------------ child processes
// A `veer ...` child in a process group of its own; stopped with SIGINT, then SIGKILL.
class Child {
 public:
  explicit Child(const std::vector<std::string>& args) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attr, 0);
    const int err = posix_spawnp(&pid_, argv[0], nullptr, &attr, argv.data(), environ);
    posix_spawnattr_destroy(&attr);
    if (err != 0) throw Error("cannot start '" + args[0] + "': " + std::strerror(err));
  }
  ~Child() { stop(); }
  pid_t pid() const { return pid_; }
  bool alive() {
    if (pid_ <= 0) return false;
    int status = 0;
    return ::waitpid(pid_, &status, WNOHANG) == 0;
  }
  void stop() {
    if (pid_ <= 0) return;
    ::kill(-pid_, SIGINT);
    const auto deadline = Steady::now() + std::chrono::seconds(5);
    int status = 0;
    while (::waitpid(pid_, &status, WNOHANG) == 0 && Steady::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ::kill(-pid_, SIGKILL);
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_{-1};
};

// CPU seconds (user + system) of `pid` and every process below it.
double cpu_seconds_of_tree(pid_t root) {
  std::map<pid_t, std::vector<pid_t>> children;
  std::map<pid_t, double> cpu;
  const double tick = static_cast<double>(::sysconf(_SC_CLK_TCK));
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.empty() || !std::all_of(name.begin(), name.end(), ::isdigit)) continue;
    std::ifstream in(e.path() / "stat");
    std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto close = stat.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream fields(stat.substr(close + 2));
    std::vector<std::string> f;
    for (std::string x; fields >> x;) f.push_back(x);
    if (f.size() < 13) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(name));
    children[static_cast<pid_t>(std::stol(f[1]))].push_back(pid);
    cpu[pid] = (std::stod(f[11]) + std::stod(f[12])) / tick;
  }
  double total = 0;
  std::vector<pid_t> todo{root};
  while (!todo.empty()) {
    const pid_t p = todo.back();
    todo.pop_back();
    total += cpu.count(p) ? cpu[p] : 0.0;
    for (pid_t c : children[p]) todo.push_back(c);
  }
  return total;
}

// ------------------------------------------------------------------ WebSocket clients
// A Foxglove client that subscribes to every channel; the first one also times the probe.
class Viewer {
 public:
  Viewer(uint16_t port, const std::string& probe_topic, bool time_probe)
      : probe_topic_(probe_topic), time_probe_(time_probe) {
    client_.clear_access_channels(websocketpp::log::alevel::all);
    client_.clear_error_channels(websocketpp::log::elevel::all);
    client_.init_asio();
    client_.set_open_handler([this](websocketpp::connection_hdl) { open_ = true; });
    client_.set_message_handler(
        [this](websocketpp::connection_hdl h, WsClient::message_ptr m) { on_message(h, m); });
    websocketpp::lib::error_code ec;
    auto con = client_.get_connection("ws://127.0.0.1:" + std::to_string(port) + "/", ec);
    if (ec) throw Error("WebSocket client: " + ec.message());
    con->add_subprotocol("foxglove.websocket.v1");
    client_.connect(con);
    thread_ = std::thread([this] { client_.run(); });
  }
  ~Viewer() {
    client_.stop();
    thread_.join();
  }
  bool open() const { return open_; }
  std::size_t subscriptions() const { return subscribed_; }
  uint64_t bytes() const { return bytes_; }
  std::map<uint32_t, Steady::time_point> arrivals() {
    std::lock_guard<std::mutex> lock(mutex_);
    return arrivals_;
  }

 private:
  void on_message(websocketpp::connection_hdl h, const WsClient::message_ptr& m) {
    const std::string& p = m->get_payload();
    if (m->get_opcode() == websocketpp::frame::opcode::text) {
      const auto j = nlohmann::json::parse(p, nullptr, false);
      if (!j.is_object() || j.value("op", "") != "advertise") return;
      nlohmann::json subs = nlohmann::json::array();
      for (const auto& c : j["channels"]) {
        const uint32_t id = c["id"];
        subs.push_back({{"id", id}, {"channelId", id}});
        if (c["topic"] == probe_topic_) probe_subscription_ = id;
      }
      subscribed_ += subs.size();
      client_.send(h, nlohmann::json{{"op", "subscribe"}, {"subscriptions", subs}}.dump(),
                   websocketpp::frame::opcode::text);
      return;
    }
    bytes_ += p.size();
    if (!time_probe_ || p.size() < 13 + 4 + 8 + 4 || static_cast<uint8_t>(p[0]) != 1) return;
    uint32_t sub = 0;
    std::memcpy(&sub, p.data() + 1, 4);
    if (sub != probe_subscription_) return;
    // CDR of std_msgs/Header after the frame's 13 bytes: encapsulation (4), stamp (8),
    // frame_id (length, text).
    uint32_t n = 0;
    std::memcpy(&n, p.data() + 13 + 4 + 8, 4);
    if (p.size() < 13 + 16 + n || n == 0) return;
    const std::string frame_id(p.data() + 13 + 16, n - 1);
    std::lock_guard<std::mutex> lock(mutex_);
    arrivals_[static_cast<uint32_t>(std::stoul(frame_id))] = Steady::now();
  }

  WsClient client_;
  std::thread thread_;
  std::string probe_topic_;
  bool time_probe_;
  std::atomic<bool> open_{false};
  std::atomic<std::size_t> subscribed_{0};
  std::atomic<uint64_t> bytes_{0};
  std::atomic<uint32_t> probe_subscription_{UINT32_MAX};
  std::mutex mutex_;
  std::map<uint32_t, Steady::time_point> arrivals_;
};

uint16_t free_port() {
  asio::io_context io;
  asio::ip::tcp::acceptor a(io, asio::ip::tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  return a.local_endpoint().port();
}

bool port_open(uint16_t port) {
  asio::io_context io;
  asio::ip::tcp::socket s(io);
  asio::error_code ec;
  s.connect(asio::ip::tcp::endpoint(asio::ip::make_address("127.0.0.1"), port), ec);
  return !ec;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(
      std::min<double>(v.size() - 1, std::floor(q * (v.size() - 1) + 0.5)));
  return v[k];
}

struct BenchOptions {
  std::string world;
  double phase_s{10.0};
  std::string out;
};

int run_bridge_bench(const BenchOptions& o) {
  if (o.world.empty() || !fs::is_regular_file(o.world)) {
    throw Error("--world names no file ('" + o.world +
                "'); e.g. ../shared/data/scenarios/paper_case2.yaml");
  }
  if (!(o.phase_s >= 1.0)) throw Error("--phase-seconds must be at least 1");
  const std::string share = veer_share_dir();
  const uint16_t port = free_port();
  Child stack({"veer", "launch", share + "/launch-scripts/scenario_nav.launch.yaml",
               "world:=" + o.world, "robot_params:=" + share + "/params/robot_paper.yaml",
               "weights:=" + share + "/params/paper_case2.yaml"});
  Child bridge({"veer", "run", "veer_bridge", "veer_bridge::FoxgloveBridge", "-p",
                "port:=" + std::to_string(port), "-p", "use_sim_time:=true"});

  // Two participants: the probe's publisher (and the goals), and its plain DDS subscriber.
  auto a = CliSession::create();
  auto b_context = Context::create();
  NodeOptions bo;
  bo.name = "_veer_bench_probe_" + std::to_string(::getpid());
  bo.parameter_services = false;
  Node b(b_context, bo);
  const std::string probe_topic = "/veer_bench_bridge/probe";
  std::mutex dds_mutex;
  std::map<uint32_t, Steady::time_point> dds_arrivals;
  auto probe_sub = b.create_subscription<std_msgs::msg::Header>(
      probe_topic, qos::default_profile(), [&](const std_msgs::msg::Header& h) {
        std::lock_guard<std::mutex> lock(dds_mutex);
        dds_arrivals[static_cast<uint32_t>(std::stoul(h.frame_id()))] = Steady::now();
      });
  auto probe_pub =
      a.node->create_publisher<std_msgs::msg::Header>(probe_topic, qos::default_profile());
  auto goal_pub = a.node->create_publisher<geometry_msgs::msg::PoseStamped>("/goal_pose",
                                                                            qos::default_profile());
  std::thread spin_a([&] { a.context->executor().spin(); });
  std::thread spin_b([&] { b_context->executor().spin(); });
  Executor::install_signal_handlers();
  std::atomic<bool> stop{false};
  std::atomic<uint32_t> seq{0};
  std::thread prober([&] {
    auto next = Steady::now();
    while (!stop) {
      std_msgs::msg::Header h;
      const Time now = Clock::system_now();
      h.stamp().sec(static_cast<int32_t>(now.ns / 1000000000));
      h.stamp().nanosec(static_cast<uint32_t>(now.ns % 1000000000));
      h.frame_id(std::to_string(seq++));
      probe_pub->publish(h);
      next += std::chrono::milliseconds(20);
      std::this_thread::sleep_until(next);
    }
  });
  auto finish = [&] {
    stop = true;
    prober.join();
    a.context->executor().shutdown();
    b_context->executor().shutdown();
    spin_a.join();
    spin_b.join();
  };
  try {
    const auto t0 = Steady::now();
    while (!(port_open(port) && a.context->graph().count(names::topic_to_dds("/odom"), true) > 0 &&
             a.context->graph().count(names::topic_to_dds("/goal_pose"), false) > 0)) {
      if (seconds_since(t0) > 90 || !stack.alive() || !bridge.alive() || Executor::interrupted()) {
        throw Error("the stack or the bridge did not come up within 90 s");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    std::this_thread::sleep_for(std::chrono::seconds(2));
    const std::pair<double, double> goals[] = {{9.0, 3.0}, {1.0, 3.0}};
    int goal_index = 0;
    auto send_goal = [&] {
      geometry_msgs::msg::PoseStamped g;
      g.header().frame_id("map");
      g.pose().position().x(goals[goal_index % 2].first);
      g.pose().position().y(goals[goal_index % 2].second);
      ++goal_index;
      goal_pub->publish(g);
    };
    nlohmann::json results = nlohmann::json::array();
    std::cout << std::fixed << std::setprecision(2);
    std::cout << "clients  bridge CPU %  stack CPU %  added latency median ms  p99 ms  probes  "
                 "MB/s to clients\n";
    for (int clients : {0, 1, 3}) {
      std::vector<std::unique_ptr<Viewer>> viewers;
      for (int i = 0; i < clients; ++i)
        viewers.push_back(std::make_unique<Viewer>(port, probe_topic, i == 0));
      const auto c0 = Steady::now();
      while (!std::all_of(viewers.begin(), viewers.end(),
                          [](const auto& v) { return v->open() && v->subscriptions() > 0; })) {
        if (seconds_since(c0) > 30) throw Error("a WebSocket client got no channels within 30 s");
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      send_goal();
      std::this_thread::sleep_for(std::chrono::seconds(1));  // subscriptions settle
      const uint32_t first_seq = seq;
      uint64_t bytes0 = 0;
      for (const auto& v : viewers) bytes0 += v->bytes();
      const double bridge0 = cpu_seconds_of_tree(bridge.pid());
      const double stack0 = cpu_seconds_of_tree(stack.pid());
      const auto w0 = Steady::now();
      std::this_thread::sleep_for(std::chrono::duration<double>(o.phase_s));
      const double wall = seconds_since(w0);
      const double bridge_cpu = 100.0 * (cpu_seconds_of_tree(bridge.pid()) - bridge0) / wall;
      const double stack_cpu = 100.0 * (cpu_seconds_of_tree(stack.pid()) - stack0) / wall;
      const uint32_t last_seq = seq;
      uint64_t bytes1 = 0;
      for (const auto& v : viewers) bytes1 += v->bytes();
      std::vector<double> added_ms;
      if (!viewers.empty()) {
        const auto ws = viewers.front()->arrivals();
        std::lock_guard<std::mutex> lock(dds_mutex);
        for (uint32_t s = first_seq; s < last_seq; ++s) {
          const auto w = ws.find(s);
          const auto d = dds_arrivals.find(s);
          if (w != ws.end() && d != dds_arrivals.end()) {
            added_ms.push_back(
                std::chrono::duration<double, std::milli>(w->second - d->second).count());
          }
        }
      }
      const double median = percentile(added_ms, 0.5), p99 = percentile(added_ms, 0.99);
      const double mbps = static_cast<double>(bytes1 - bytes0) / wall / 1e6;
      std::cout << std::setw(7) << clients << std::setw(14) << bridge_cpu << std::setw(13)
                << stack_cpu << std::setw(26) << median << std::setw(8) << p99 << std::setw(8)
                << added_ms.size() << std::setw(17) << mbps << std::endl;
      results.push_back(
          {{"clients", clients},
           {"bridge_cpu_percent", bridge_cpu},
           {"stack_cpu_percent", stack_cpu},
           {"added_latency_median_ms", clients ? nlohmann::json(median) : nlohmann::json()},
           {"added_latency_p99_ms", clients ? nlohmann::json(p99) : nlohmann::json()},
           {"probes_timed", added_ms.size()},
           {"mb_per_s_to_clients", mbps},
           {"seconds", wall}});
      if (Executor::interrupted()) break;
    }
    finish();
    if (!o.out.empty()) {
      std::ofstream(o.out) << nlohmann::json{{"world", o.world},
                                             {"phase_seconds", o.phase_s},
                                             {"phases", results}}
                                  .dump(2)
                           << "\n";
    }
  } catch (...) {
    finish();
    throw;
  }
  return 0;
}

}  // namespace

void add_bench_bridge_command(CLI::App& bench, int& rc) {
  static BenchOptions o;
  auto* b = bench.add_subcommand(
      "bridge",
      "The Foxglove bridge's CPU and added latency on the live stack, with 0, 1 and 3 clients.");
  b->add_option("--world", o.world,
                "World of the stack (e.g. ../shared/data/scenarios/paper_case2.yaml).")
      ->required();
  b->add_option("--phase-seconds", o.phase_s, "Length of each phase.")->capture_default_str();
  b->add_option("--out", o.out, "Write the results as JSON to this file.");
  b->callback([&] { rc = run_bridge_bench(o); });
}

}  // namespace veer::cli
