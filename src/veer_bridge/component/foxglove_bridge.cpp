// veer_bridge::FoxgloveBridge: the Foxglove WebSocket protocol v1 over the DDS graph, as
// foxglove_bridge serves ROS 2. Every topic of the graph that has a publisher (Veer's and any
// other ROS 2 participant's) is a channel (encoding cdr, schemaName the ROS type,
// schemaEncoding ros2msg, the .msg text with its dependencies); a subscribed channel gets the
// CDR bytes as they came off the wire, stamped with the bridge's ROS time on arrival. Clients
// may advertise channels and publish CDR on them (clientPublish) and get and set parameters
// through the nodes' parameter services ("/node.param"). On sim time the bridge sends a time
// frame on every /clock. The same port serves the files of web_root over HTTP.
//
// Topics: subscribes what clients subscribe, /clock on sim time; publishes what clients
//         advertise. Services: calls <node>/list_parameters, get_parameters, set_parameters.
// Parameters: declared in the constructor, one line each.
#include <dlfcn.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <map>
#include <mutex>
#include <rcl_interfaces/srv/get_parameters.hpp>
#include <rcl_interfaces/srv/list_parameters.hpp>
#include <rcl_interfaces/srv/set_parameters.hpp>
#include <rosgraph_msgs/msg/clock.hpp>
#include <set>
#include <thread>
#include <veer_interfaces/dynamic_message.hpp>
#include <veer_interfaces/type_registry.hpp>

#include "veer_bridge/bridge_core.hpp"
#include "veer_bridge/definitions.hpp"
#include "veer_bridge/parameter_json.hpp"
#include "veer_bridge/web_server.hpp"
#include "veer_runtime/component.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/graph.hpp"
#include "veer_runtime/names.hpp"
#include "veer_runtime/parameter_service.hpp"
#include "veer_runtime/timer.hpp"

namespace veer_bridge {

namespace fs = std::filesystem;
namespace srv = rcl_interfaces::srv;
using veer::IntegerRange;

namespace {

// share/veer_bridge/web of the install this library came from.
std::string installed_web_root() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&installed_web_root), &info) == 0 || !info.dli_fname) {
    return "";
  }
  return (fs::path(info.dli_fname).parent_path().parent_path() / "share" / "veer_bridge" / "web")
      .string();
}

// The core's transport: the server, once it exists (it needs the core's callbacks) and until
// it goes (set(nullptr) waits for a send in progress).
class Relay : public Transport {
 public:
  void set(Transport* target) {
    std::lock_guard<std::mutex> lock(mutex_);
    target_ = target;
  }
  void send_text(ClientId client, const std::string& text) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (target_) target_->send_text(client, text);
  }
  bool send_binary(ClientId client, const uint8_t* data, std::size_t size) override {
    std::lock_guard<std::mutex> lock(mutex_);
    return target_ && target_->send_binary(client, data, size);
  }

 private:
  std::mutex mutex_;
  Transport* target_{nullptr};
};

// One thread that runs queued jobs in order (the parameter calls, which wait for replies).
class Worker {
 public:
  Worker() : thread_([this] { run(); }) {}
  ~Worker() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  void post(std::function<void()> job) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      jobs_.push_back(std::move(job));
    }
    cv_.notify_all();
  }

 private:
  void run() {
    for (;;) {
      std::function<void()> job;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        cv_.wait(lock, [this] { return stop_ || !jobs_.empty(); });
        if (stop_) return;
        job = std::move(jobs_.front());
        jobs_.pop_front();
      }
      job();
    }
  }
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::function<void()>> jobs_;
  bool stop_{false};
  std::thread thread_;
};

}  // namespace

class FoxgloveBridge : public veer::Component, private Backend {
 public:
  explicit FoxgloveBridge(const veer::ComponentOptions& options) : veer::Component(options) {
    auto& p = node().parameters();
    WebServerOptions server_options;
    server_options.address = p.declare<std::string>(
        "address", "127.0.0.1", "Address to listen on (127.0.0.1: this machine only).");
    server_options.port = static_cast<uint16_t>(
        p.declare<int>("port", 8765, "WebSocket and HTTP port (0: any free port, logged).",
                       IntegerRange{0, 65535}));
    server_options.web_root = p.declare<std::string>(
        "web_root", "", "Folder served over HTTP (empty: the installed share/veer_bridge/web).");
    CoreOptions core_options;
    core_options.max_message_size = static_cast<std::size_t>(
        p.declare<int>("max_message_size", 16 << 20, "Longest client message accepted (bytes).",
                       IntegerRange{1024, 1 << 28}));
    server_options.max_frame_size = 4 * core_options.max_message_size;
    server_options.send_buffer_limit = static_cast<std::size_t>(p.declare<int>(
        "send_buffer_limit", 8 << 20,
        "A client with more bytes than this waiting gets no new messages until it catches up.",
        IntegerRange{1024, 1 << 30}));
    const double graph_period = p.declare<double>(
        "graph_period", 0.25, "How often the DDS graph is checked for new and gone topics (s).",
        veer::FloatingPointRange{0.01, 10.0});
    service_timeout_ = std::chrono::milliseconds(static_cast<int64_t>(
        1000 * p.declare<double>("service_timeout", 2.0,
                                 "Longest wait for a node's parameter service (s).",
                                 veer::FloatingPointRange{0.01, 60.0})));
    if (server_options.web_root.empty()) server_options.web_root = installed_web_root();
    sim_time_ = node().clock().uses_sim_time();
    if (sim_time_) core_options.capabilities.push_back("time");

    core_ = std::make_unique<BridgeCore>(relay_, static_cast<Backend&>(*this), core_options);
    WebServerHandlers handlers;
    handlers.on_open = [this](ClientId c) { core_->on_open(c); };
    handlers.on_close = [this](ClientId c) { core_->on_close(c); };
    handlers.on_text = [this](ClientId c, const std::string& t) { core_->on_text(c, t); };
    handlers.on_binary = [this](ClientId c, const uint8_t* d, std::size_t n) {
      core_->on_binary(c, d, n);
    };
    try {
      server_ = std::make_unique<WebServer>(server_options, handlers);
    } catch (const std::runtime_error& e) {
      throw veer::ConfigError(node().fqn() + ": " + e.what());
    }
    relay_.set(server_.get());

    graph_timer_ = node().create_wall_timer(veer::Duration::from_seconds(graph_period),
                                            [this] { refresh_channels(); });
    flush_timer_ = node().create_wall_timer(veer::Duration::from_seconds(0.02),
                                            [this] { flush_client_publishers(); });
    if (sim_time_) {
      clock_sub_ = node().create_subscription<rosgraph_msgs::msg::Clock>(
          "/clock", veer::qos::clock(), [this](const rosgraph_msgs::msg::Clock& m) {
            core_->broadcast_time(static_cast<uint64_t>(
                veer::Time::from_msg(m.clock().sec(), m.clock().nanosec()).ns));
          });
    }
    server_->start();
    node().logger().info(
        "Foxglove WebSocket bridge on ws://" + server_options.address + ":" +
        std::to_string(server_->port()) + " (HTTP: " +
        (server_options.web_root.empty() ? std::string("no files") : server_options.web_root) +
        ")");
  }

  ~FoxgloveBridge() override {
    relay_.set(nullptr);
    server_.reset();  // no more client callbacks after this
    *alive_ = false;
  }

 private:
  struct ClientPublisher {
    std::shared_ptr<veer::GenericPublisher> publisher;
    std::string dds_topic;
    std::chrono::steady_clock::time_point created;
    std::deque<std::vector<uint8_t>> pending;  // until its readers have matched
  };

  // Runs `task` on the executor, unless the bridge is gone by then.
  void on_executor(std::function<void()> task) {
    std::weak_ptr<bool> alive = alive_;
    node().executor().post([alive, task = std::move(task)] {
      const auto a = alive.lock();
      if (a && *a) task();
    });
  }

  // -------------------------------------------------------------- channels (executor thread)
  void refresh_channels() {
    std::map<std::pair<std::string, std::string>, bool> present;  // (topic, type)
    for (const auto& e : node().context().graph().endpoints()) {
      if (!e.is_writer) continue;
      const std::string topic = veer::names::dds_to_topic(e.dds_topic);
      if (topic.empty()) continue;
      present[{topic, veer::names::dds_to_ros_type(e.dds_type)}] = true;
    }
    for (auto it = channel_ids_.begin(); it != channel_ids_.end();) {
      if (present.count(it->first) != 0) {
        ++it;
        continue;
      }
      core_->remove_channel(it->second);
      subscriptions_.erase(it->second);
      it = channel_ids_.erase(it);
    }
    for (const auto& [key, unused] : present) {
      if (channel_ids_.count(key) != 0 || unsupported_.count(key) != 0) continue;
      Channel c;
      c.topic = key.first;
      c.encoding = "cdr";
      c.schema_name = key.second;
      c.schema_encoding = "ros2msg";
      try {
        c.schema = ros2msg_schema(key.second);
      } catch (const std::invalid_argument& e) {
        unsupported_.insert(key);
        node().logger().warn("topic '" + key.first + "' is not bridged: " + e.what());
        continue;
      }
      channel_ids_[key] = core_->add_channel(c);
    }
  }

  veer::QoS reader_qos(const std::string& topic) {
    veer::QoS q = veer::qos::default_profile();
    bool all_reliable = true, all_transient = true, any = false;
    for (const auto& e : node().context().graph().endpoints()) {
      if (!e.is_writer || e.dds_topic != veer::names::topic_to_dds(topic)) continue;
      any = true;
      all_reliable = all_reliable && e.qos.reliability == veer::Reliability::Reliable;
      all_transient = all_transient && e.qos.durability == veer::Durability::TransientLocal;
    }
    if (any && !all_reliable) q.best_effort();
    if (any && all_transient) q.transient_local();
    return q;
  }

  // ------------------------------------------------------------------ Backend (server thread)
  void start_channel(const Channel& channel) override {
    if (veer::introspection::find_type(channel.schema_name) == nullptr) {
      throw ProtocolError("channel " + std::to_string(channel.id) + " (" + channel.topic +
                          ") has a type the bridge cannot read");
    }
    on_executor([this, channel] {
      if (subscriptions_.count(channel.id) != 0) return;
      const uint32_t id = channel.id;
      subscriptions_[id] = node().create_generic_subscription(
          channel.topic, channel.schema_name, reader_qos(channel.topic),
          [this, id](const std::vector<uint8_t>& cdr, const veer::MessageInfo&) {
            core_->publish(id, static_cast<uint64_t>(node().now().ns), cdr.data(), cdr.size());
          });
    });
  }

  void stop_channel(uint32_t channel_id) override {
    on_executor([this, channel_id] {
      if (core_->subscriber_count(channel_id) == 0) subscriptions_.erase(channel_id);
    });
  }

  void client_advertise(ClientId client, const ClientChannel& channel) override {
    if (channel.encoding != "cdr") {
      throw ProtocolError("encoding '" + channel.encoding +
                          "' is not supported (this server takes cdr)");
    }
    const auto* type = veer::introspection::find_type(channel.schema_name);
    if (type == nullptr) throw ProtocolError("unknown message type '" + channel.schema_name + "'");
    try {
      veer::names::validate_topic_name(channel.topic);
    } catch (const veer::Error& e) {
      throw ProtocolError(e.what());
    }
    const std::string topic = channel.topic[0] == '/' ? channel.topic : "/" + channel.topic;
    {
      std::lock_guard<std::mutex> lock(client_types_mutex_);
      client_types_[{client, channel.id}] = type;
    }
    const std::string ros_type(type->ros_name);
    on_executor([this, client, id = channel.id, topic, ros_type] {
      ClientPublisher p;
      p.publisher = node().create_generic_publisher(topic, ros_type, veer::qos::default_profile());
      p.dds_topic = veer::names::topic_to_dds(topic);
      p.created = std::chrono::steady_clock::now();
      client_publishers_[{client, id}] = std::move(p);
    });
  }

  void client_unadvertise(ClientId client, uint32_t channel_id) override {
    {
      std::lock_guard<std::mutex> lock(client_types_mutex_);
      client_types_.erase({client, channel_id});
    }
    on_executor([this, client, channel_id] { client_publishers_.erase({client, channel_id}); });
  }

  void client_publish(ClientId client, uint32_t channel_id, const uint8_t* data,
                      std::size_t size) override {
    const veer::introspection::TypeDescription* type = nullptr;
    {
      std::lock_guard<std::mutex> lock(client_types_mutex_);
      const auto it = client_types_.find({client, channel_id});
      if (it != client_types_.end()) type = it->second;
    }
    if (type == nullptr) {
      throw ProtocolError("message data on client channel " + std::to_string(channel_id) +
                          ", which this client has not advertised");
    }
    try {
      veer::introspection::decode(*type, data, size);
    } catch (const std::exception& e) {
      throw ProtocolError("message data on client channel " + std::to_string(channel_id) +
                          " is not a valid CDR " + std::string(type->ros_name) + ": " + e.what());
    }
    std::vector<uint8_t> cdr(data, data + size);
    on_executor([this, client, channel_id, cdr = std::move(cdr)]() mutable {
      const auto it = client_publishers_.find({client, channel_id});
      if (it == client_publishers_.end()) return;
      it->second.pending.push_back(std::move(cdr));
      flush(it->second);
    });
  }

  // Publishes what a client sent once the publisher's readers have matched (a volatile writer
  // would lose what it wrote before), or after a second whatever matched.
  void flush(ClientPublisher& p) {
    if (p.pending.empty()) return;
    const std::size_t readers = node().context().graph().count(p.dds_topic, false);
    const bool matched = p.publisher->subscription_count() >= readers;
    if (!matched && std::chrono::steady_clock::now() - p.created < std::chrono::seconds(1)) return;
    while (!p.pending.empty()) {
      p.publisher->publish(p.pending.front());
      p.pending.pop_front();
    }
  }

  void flush_client_publishers() {
    for (auto& [key, p] : client_publishers_) flush(p);
  }

  // --------------------------------------------------------------- parameters (worker thread)
  template <class S>
  std::shared_ptr<veer::Client<S>> client_for(const std::string& service) {
    std::lock_guard<std::mutex> lock(clients_mutex_);
    auto& slot = service_clients_[service];
    if (!slot) slot = node().create_client<S>(service);
    return std::static_pointer_cast<veer::Client<S>>(slot);
  }

  template <class S>
  typename S::Response call(const std::string& node_name, const std::string& service,
                            const typename S::Request& request) {
    auto client = client_for<S>(node_name + "/" + service);
    if (!client->service_is_ready() && !client->wait_for_service(service_timeout_)) {
      throw ProtocolError("node '" + node_name + "' not found (no " + service + " service)");
    }
    try {
      return client->call(request, service_timeout_);
    } catch (const veer::Error& e) {
      throw ProtocolError(e.what());
    }
  }

  // The values of `names` ("/node.param"; every parameter of every node when empty).
  std::vector<ParameterJson> read_parameters(ClientId client, const std::vector<std::string>& names,
                                             const std::string& op) {
    std::map<std::string, std::vector<std::string>> by_node;
    if (names.empty()) {
      for (const auto& n : node().context().graph().nodes()) {
        const std::string fqn = n.fqn();
        try {
          srv::ListParameters_Request req;
          by_node[fqn] = call<srv::ListParameters>(fqn, "list_parameters", req).result().names();
        } catch (const ProtocolError&) {
          // A node without parameter services has no parameters to show.
        }
      }
    } else {
      for (const auto& full : names) {
        try {
          const auto [node_name, param] = split_parameter_name(full);
          by_node[node_name].push_back(param);
        } catch (const ProtocolError& e) {
          core_->send_status(client, StatusLevel::Error, op + ": " + e.what());
        }
      }
    }
    std::vector<ParameterJson> out;
    for (const auto& [node_name, params] : by_node) {
      if (params.empty()) continue;
      try {
        srv::GetParameters_Request req;
        req.names(params);
        const auto resp = call<srv::GetParameters>(node_name, "get_parameters", req);
        for (std::size_t i = 0; i < params.size() && i < resp.values().size(); ++i) {
          const veer::ParameterValue v = veer::from_msg(resp.values()[i]);
          if (v.type() == veer::ParameterType::NotSet) {
            if (!names.empty()) {
              core_->send_status(
                  client, StatusLevel::Error,
                  op + ": node '" + node_name + "' has no parameter '" + params[i] + "'");
            }
            continue;
          }
          out.push_back(to_parameter_json(node_name + "." + params[i], v));
        }
      } catch (const ProtocolError& e) {
        core_->send_status(client, StatusLevel::Error, op + ": " + e.what());
      }
    }
    return out;
  }

  void get_parameters(ClientId client, const GetParametersRequest& request) override {
    worker_.post([this, client, request] {
      const auto values = read_parameters(client, request.names, "getParameters");
      core_->send_text(client, parameter_values_json(values, request.id));
    });
  }

  void set_parameters(ClientId client, const SetParametersRequest& request) override {
    // Checked here, so that a malformed request changes nothing.
    std::map<std::string, std::vector<rcl_interfaces::msg::Parameter>> by_node;
    std::vector<std::string> names;
    for (const auto& p : request.parameters) {
      const auto [node_name, param] = split_parameter_name(p.name);
      rcl_interfaces::msg::Parameter m;
      m.name(param);
      m.value(veer::to_msg(from_parameter_json(p)));
      by_node[node_name].push_back(m);
      names.push_back(p.name);
    }
    worker_.post([this, client, request, by_node, names] {
      for (const auto& [node_name, params] : by_node) {
        try {
          srv::SetParameters_Request req;
          req.parameters(params);
          const auto resp = call<srv::SetParameters>(node_name, "set_parameters", req);
          for (std::size_t i = 0; i < params.size(); ++i) {
            if (i < resp.results().size() && resp.results()[i].successful()) continue;
            core_->send_status(
                client, StatusLevel::Error,
                "setParameters: " + node_name + "." + params[i].name() + ": " +
                    (i < resp.results().size() ? resp.results()[i].reason() : "no result"));
          }
        } catch (const ProtocolError& e) {
          core_->send_status(client, StatusLevel::Error, std::string("setParameters: ") + e.what());
        }
      }
      if (request.id) {
        core_->send_text(client, parameter_values_json(
                                     read_parameters(client, names, "setParameters"), request.id));
      }
    });
  }

  std::shared_ptr<bool> alive_{std::make_shared<bool>(true)};
  bool sim_time_{false};
  std::chrono::milliseconds service_timeout_{2000};
  Relay relay_;
  std::unique_ptr<BridgeCore> core_;
  std::unique_ptr<WebServer> server_;
  std::shared_ptr<veer::Timer> graph_timer_;
  std::shared_ptr<veer::Timer> flush_timer_;
  std::shared_ptr<veer::Subscription<rosgraph_msgs::msg::Clock>> clock_sub_;
  // Executor thread only.
  std::map<std::pair<std::string, std::string>, uint32_t> channel_ids_;
  std::set<std::pair<std::string, std::string>> unsupported_;
  std::map<uint32_t, std::shared_ptr<veer::GenericSubscription>> subscriptions_;
  std::map<std::pair<ClientId, uint32_t>, ClientPublisher> client_publishers_;
  // Server thread (written) and executor thread (read).
  std::mutex client_types_mutex_;
  std::map<std::pair<ClientId, uint32_t>, const veer::introspection::TypeDescription*>
      client_types_;
  // Worker thread.
  std::mutex clients_mutex_;
  std::map<std::string, std::shared_ptr<veer::ClientBase>> service_clients_;
  Worker worker_;
};

}  // namespace veer_bridge

VEER_REGISTER_COMPONENT(veer_bridge::FoxgloveBridge)
