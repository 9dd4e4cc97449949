// The request/reply channels under an action's three services (send_goal, cancel_goal,
// get_result). They carry CDR bytes in the rmw_fastrtps form of services.hpp, and differ from a
// veer::Service in two ways an action needs: the server answers when it chooses to (get_result
// is answered once the goal ends), and a client and a server of the same process talk through
// the executor without DDS, so actions work in lockstep runs with DDS switched off.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "veer_runtime/service.hpp"

namespace eprosima::fastdds::dds {
class DataWriter;
class DataReader;
}  // namespace eprosima::fastdds::dds

namespace veer {
class Node;
}

namespace veer::detail {

using ReplyHandler = std::function<void(const std::vector<uint8_t>& response)>;

/// Where the answer to one request goes: a DDS client (`dds`), or a client of this process
/// (`intra`, run on the executor).
struct ReplyTarget {
  RequestId dds;
  ReplyHandler intra;
};

class ChannelServer : public std::enable_shared_from_this<ChannelServer> {
 public:
  /// Runs on the executor for each request (CDR bytes, encapsulation header included).
  using Handler = std::function<void(const std::vector<uint8_t>& request, const ReplyTarget&)>;

  /// `service` is the fully qualified service name.
  ChannelServer(Node& node, const std::string& service, const ServiceTypes& types, Handler handler);
  ~ChannelServer();
  ChannelServer(const ChannelServer&) = delete;
  ChannelServer& operator=(const ChannelServer&) = delete;

  /// Creates the DDS endpoints (when DDS is on) and offers the channel in this process.
  void start();
  const std::string& name() const { return name_; }
  /// Sends `response` (CDR bytes with header) to `target`.
  void reply(const ReplyTarget& target, const std::vector<uint8_t>& response);
  /// Queues a request of a client of this process on the executor.
  void request_intra(const std::vector<uint8_t>& request, ReplyHandler on_reply);

 private:
  class RequestListener;
  class ReplyListener;
  void drain();

  Node& node_;
  std::shared_ptr<Context> context_;
  std::string name_;
  ServiceTypes types_;
  Handler handler_;
  std::string node_fqn_;
  std::unique_ptr<RequestListener> request_listener_;
  std::unique_ptr<ReplyListener> reply_listener_;
  eprosima::fastdds::dds::DataReader* reader_{nullptr};
  eprosima::fastdds::dds::DataWriter* writer_{nullptr};
  Gid reader_gid_{};
  Gid writer_gid_{};
  std::atomic<bool> drain_scheduled_{false};
  std::mutex matched_mutex_;
  std::condition_variable matched_cv_;
  std::set<Gid> matched_reply_readers_;
  bool registered_{false};
};

class ChannelClient : public std::enable_shared_from_this<ChannelClient> {
 public:
  /// `service` is the fully qualified service name.
  ChannelClient(Node& node, const std::string& service, const ServiceTypes& types);
  ~ChannelClient();
  ChannelClient(const ChannelClient&) = delete;
  ChannelClient& operator=(const ChannelClient&) = delete;

  /// Creates the DDS endpoints when DDS is on.
  void start();
  const std::string& name() const { return name_; }
  /// True when a server of this process offers the channel, or a DDS server is matched.
  bool server_ready() const;
  /// Sends `request` (CDR bytes with header); `on_reply` runs on the executor with the answer.
  /// Throws veer::Error naming the service when no server can be reached (DDS off and none in
  /// this process) or DDS refuses the write.
  void send(const std::vector<uint8_t>& request, ReplyHandler on_reply);

 private:
  class RequestWriterListener;
  class ReplyListener;
  void on_replies();
  std::shared_ptr<ChannelServer> local_server() const;

  std::shared_ptr<Context> context_;
  std::string name_;
  ServiceTypes types_;
  std::string node_fqn_;
  std::unique_ptr<RequestWriterListener> writer_listener_;
  std::unique_ptr<ReplyListener> reader_listener_;
  eprosima::fastdds::dds::DataWriter* writer_{nullptr};
  eprosima::fastdds::dds::DataReader* reader_{nullptr};
  Gid writer_gid_{};
  Gid reader_gid_{};
  mutable std::mutex mutex_;
  int matched_request_readers_{0};
  int matched_reply_writers_{0};
  std::map<int64_t, ReplyHandler> pending_;
};

}  // namespace veer::detail
