// Services in the rmw_fastrtps form: requests on rq/<name>Request, replies on rr/<name>Reply,
// the request identity carried in the RTPS sample identity (a client puts its reply reader's
// GUID in the request's related sample identity; the server answers with the request's sample
// identity as the reply's related sample identity). So ROS 2 clients and servers interoperate.
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>
#include <veer_interfaces/message_traits.hpp>

#include "veer_runtime/context.hpp"
#include "veer_runtime/detail/typed.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/intra_process.hpp"

namespace eprosima::fastdds::dds {
class DataWriter;
class DataReader;
class TopicDataType;
}  // namespace eprosima::fastdds::dds

namespace veer {

class Node;

/// Who asked: the request writer's gid and sequence number, and the client's reply reader.
struct RequestId {
  Gid writer_gid{};
  int64_t sequence{0};
  Gid reply_reader_gid{};
};

/// Types and names of one endpoint pair.
struct ServiceTypes {
  std::string request_dds_type;
  std::string request_hash;
  uint32_t request_size;
  std::string response_dds_type;
  std::string response_hash;
  uint32_t response_size;
};

template <class S>
ServiceTypes service_types() {
  using Req = typename S::Request;
  using Resp = typename S::Response;
  return ServiceTypes{MessageTraits<Req>::dds_name,   MessageTraits<Req>::type_hash,
                      detail::max_size_hint<Req>(),   MessageTraits<Resp>::dds_name,
                      MessageTraits<Resp>::type_hash, detail::max_size_hint<Resp>()};
}

class ServiceBase : public std::enable_shared_from_this<ServiceBase> {
 public:
  ServiceBase(Node& node, const std::string& service, const ServiceTypes& types);
  virtual ~ServiceBase();
  ServiceBase(const ServiceBase&) = delete;
  ServiceBase& operator=(const ServiceBase&) = delete;
  void start();
  const std::string& name() const { return name_; }

 protected:
  /// Sends the reply to request `id` now, from any thread: a deferred service's answer.
  void reply_later(const RequestId& id, const void* typed,
                   eprosima::fastdds::dds::TopicDataType* support) {
    send_reply(id, typed, support);
  }
  /// Deserializes, calls the user callback and returns the serialized reply (empty: no reply).
  virtual bool handle(const std::vector<uint8_t>& request, const RequestId& id,
                      const std::function<void(const void* typed,
                                               eprosima::fastdds::dds::TopicDataType*)>& reply) = 0;
  Node& node_;

 private:
  class RequestListener;
  class ReplyListener;
  void drain();
  void send_reply(const RequestId& id, const void* typed,
                  eprosima::fastdds::dds::TopicDataType* support);

  std::shared_ptr<Context> context_;
  std::string name_;
  ServiceTypes types_;
  std::unique_ptr<RequestListener> request_listener_;
  std::unique_ptr<ReplyListener> reply_listener_;
  eprosima::fastdds::dds::DataReader* reader_{nullptr};
  eprosima::fastdds::dds::DataWriter* writer_{nullptr};
  std::atomic<bool> drain_scheduled_{false};
  std::mutex matched_mutex_;
  std::condition_variable matched_cv_;
  std::set<Gid> matched_reply_readers_;
  std::string node_fqn_;
  Gid reader_gid_{};
  Gid writer_gid_{};
};

template <class S>
class DeferredService;

template <class S>
class Service : public ServiceBase {
 public:
  using Request = typename S::Request;
  using Response = typename S::Response;
  using SharedPtr = std::shared_ptr<Service<S>>;
  using Callback = std::function<void(const Request&, Response&)>;

  Service(Node& node, const std::string& service, Callback callback)
      : ServiceBase(node, service, service_types<S>()), callback_(std::move(callback)) {}

 protected:
  bool handle(const std::vector<uint8_t>& bytes, const RequestId&,
              const std::function<void(const void*, eprosima::fastdds::dds::TopicDataType*)>& reply)
      override {
    Request req;
    if (!detail::deserialize(bytes, req)) return false;
    Response resp;
    callback_(req, resp);
    reply(&resp, &detail::type_support<Response>());
    return true;
  }

 private:
  Callback callback_;
};

/// A service that answers later: its callback gets the request and a `respond` function to
/// call once, from any thread, with the response (a request whose respond is never called
/// gets no reply, and its client's call times out). Nav2's lifecycle manager answers so, once
/// the transitions it asked other nodes for are done.
template <class S>
class DeferredService : public ServiceBase {
 public:
  using Request = typename S::Request;
  using Response = typename S::Response;
  using Respond = std::function<void(const Response&)>;
  using Callback = std::function<void(const Request&, Respond)>;

  DeferredService(Node& node, const std::string& service, Callback callback)
      : ServiceBase(node, service, service_types<S>()), callback_(std::move(callback)) {}

 protected:
  bool handle(const std::vector<uint8_t>& bytes, const RequestId& id,
              const std::function<void(const void*, eprosima::fastdds::dds::TopicDataType*)>&)
      override {
    Request req;
    if (!detail::deserialize(bytes, req)) return false;
    std::weak_ptr<ServiceBase> weak = shared_from_this();
    callback_(req, [weak, id](const Response& resp) {
      if (auto self = weak.lock()) {
        static_cast<DeferredService<S>*>(self.get())
            ->reply_later(id, &resp, &detail::type_support<Response>());
      }
    });
    return true;
  }

 private:
  Callback callback_;
};

class ClientBase {
 public:
  ClientBase(Node& node, const std::string& service, const ServiceTypes& types);
  virtual ~ClientBase();
  ClientBase(const ClientBase&) = delete;
  ClientBase& operator=(const ClientBase&) = delete;

  const std::string& name() const { return name_; }
  /// True once a server's request reader and reply writer are both matched.
  bool service_is_ready() const;
  /// Waits (without spinning any executor) for a server; true if one is there.
  bool wait_for_service(std::chrono::milliseconds timeout) const;

 protected:
  using ReplyHandler = std::function<void(const std::vector<uint8_t>&)>;
  /// Writes the request and registers `handler` for its reply (run on a DDS thread).
  void send(const void* typed, eprosima::fastdds::dds::TopicDataType* support,
            ReplyHandler handler);
  std::shared_ptr<Context> context_;

 private:
  class RequestWriterListener;
  class ReplyListener;
  void on_replies();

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
  mutable std::condition_variable cv_;
  int matched_request_readers_{0};
  int matched_reply_writers_{0};
  std::map<int64_t, ReplyHandler> pending_;
};

template <class S>
class Client : public ClientBase {
 public:
  using Request = typename S::Request;
  using Response = typename S::Response;
  using SharedPtr = std::shared_ptr<Client<S>>;

  Client(Node& node, const std::string& service) : ClientBase(node, service, service_types<S>()) {}

  /// Sends `request`; the future holds the reply (or an exception for a malformed one).
  std::future<Response> async_send_request(const Request& request) {
    auto promise = std::make_shared<std::promise<Response>>();
    auto future = promise->get_future();
    send(&request, &detail::type_support<Request>(),
         [promise, name = name()](const std::vector<uint8_t>& bytes) {
           Response resp;
           if (detail::deserialize(bytes, resp)) {
             promise->set_value(std::move(resp));
           } else {
             promise->set_exception(
                 std::make_exception_ptr(Error("malformed reply from service '" + name + "'")));
           }
         });
    return future;
  }

  /// Sends `request` and waits for the reply; throws veer::Error naming the service on timeout.
  Response call(const Request& request, std::chrono::milliseconds timeout) {
    if (!service_is_ready() && !wait_for_service(timeout)) {
      throw Error("service '" + name() + "' is not available");
    }
    auto future = async_send_request(request);
    if (future.wait_for(timeout) != std::future_status::ready) {
      throw Error("service '" + name() + "' did not answer within " +
                  std::to_string(timeout.count()) + " ms");
    }
    return future.get();
  }
};

}  // namespace veer
