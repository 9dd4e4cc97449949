// A node: the handle a component uses for topics, services, timers, parameters, time and logs.
// Every node of a process shares the process's Context (one DDS participant).
#pragma once

#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "veer_runtime/clock.hpp"
#include "veer_runtime/context.hpp"
#include "veer_runtime/logger.hpp"
#include "veer_runtime/names.hpp"
#include "veer_runtime/parameter_file.hpp"
#include "veer_runtime/parameters.hpp"
#include "veer_runtime/publisher.hpp"
#include "veer_runtime/qos.hpp"
#include "veer_runtime/service.hpp"
#include "veer_runtime/subscription.hpp"
#include "veer_runtime/timer.hpp"

namespace veer::introspection {
struct TypeDescription;
}

namespace veer {

/// The introspection of message type `ros_type` ("geometry_msgs/msg/Twist"); throws
/// veer::Error naming it when interfaces/ has no such type.
const introspection::TypeDescription& find_message_type(const std::string& ros_type);

class ParameterService;
class ClockSubscriber;

struct NodeOptions {
  std::string name;
  std::string ns{"/"};
  /// Parameter values from files and the command line, for this node.
  ParameterOverrides parameter_overrides;
  /// Remapping rules "from:=to" of topics and services.
  std::vector<names::Remap> remaps;
  /// Offer the ROS 2 parameter services (<node>/get_parameters, ...).
  bool parameter_services{true};
};

class Node {
 public:
  /// Throws veer::Error on an invalid name or namespace.
  Node(std::shared_ptr<Context> context, NodeOptions options);
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  const std::string& name() const { return name_; }
  const std::string& ns() const { return ns_; }
  const std::string& fqn() const { return fqn_; }
  Context& context() { return *context_; }
  const std::shared_ptr<Context>& context_ptr() const { return context_; }
  Executor& executor() { return context_->executor(); }
  Parameters& parameters() { return *parameters_; }
  const Logger& logger() const { return logger_; }
  Logger& logger() { return logger_; }
  /// ROS time: sim time when use_sim_time is set, else system time.
  const Clock& clock() const { return clock_; }
  Time now() const { return clock_.now(); }

  /// Expands `name` for this node and applies its remappings.
  std::string resolve_name(const std::string& name) const;

  template <class T>
  std::shared_ptr<Publisher<T>> create_publisher(const std::string& topic, const QoS& qos) {
    return std::make_shared<Publisher<T>>(*this, resolve_name(topic), qos);
  }

  /// `callback` takes (std::shared_ptr<const T>), (const T&), or either plus (const MessageInfo&).
  template <class T, class F>
  std::shared_ptr<Subscription<T>> create_subscription(const std::string& topic, const QoS& qos,
                                                       F&& callback) {
    typename Subscription<T>::Callback cb;
    using Ptr = std::shared_ptr<const T>;
    if constexpr (std::is_invocable_v<F, const Ptr&, const MessageInfo&>) {
      cb = std::forward<F>(callback);
    } else if constexpr (std::is_invocable_v<F, const Ptr&>) {
      cb = [f = std::forward<F>(callback)](const Ptr& m, const MessageInfo&) { f(m); };
    } else if constexpr (std::is_invocable_v<F, const T&, const MessageInfo&>) {
      cb = [f = std::forward<F>(callback)](const Ptr& m, const MessageInfo& i) { f(*m, i); };
    } else {
      static_assert(std::is_invocable_v<F, const T&>, "unsupported subscription callback");
      cb = [f = std::forward<F>(callback)](const Ptr& m, const MessageInfo&) { f(*m); };
    }
    auto sub = std::make_shared<Subscription<T>>(*this, resolve_name(topic), qos, std::move(cb));
    sub->start();
    return sub;
  }

  std::shared_ptr<GenericPublisher> create_generic_publisher(const std::string& topic,
                                                             const std::string& ros_type,
                                                             const QoS& qos);
  std::shared_ptr<GenericSubscription> create_generic_subscription(
      const std::string& topic, const std::string& ros_type, const QoS& qos,
      GenericSubscription::Callback callback);

  /// A service server; `callback(const Request&, Response&)` runs on the executor.
  template <class S, class F>
  std::shared_ptr<Service<S>> create_service(const std::string& name, F&& callback) {
    auto s = std::make_shared<Service<S>>(*this, name, std::forward<F>(callback));
    s->start();
    return s;
  }
  /// A service whose callback answers later (DeferredService).
  template <class S, class F>
  std::shared_ptr<DeferredService<S>> create_deferred_service(const std::string& name,
                                                              F&& callback) {
    auto s = std::make_shared<DeferredService<S>>(*this, name, std::forward<F>(callback));
    s->start();
    return s;
  }
  template <class S>
  std::shared_ptr<Client<S>> create_client(const std::string& name) {
    return std::make_shared<Client<S>>(*this, name);
  }

  /// A timer on the node's ROS clock (follows sim time).
  std::shared_ptr<Timer> create_timer(Duration period, std::function<void()> callback);
  /// A timer on the steady clock, whatever use_sim_time says.
  std::shared_ptr<Timer> create_wall_timer(Duration period, std::function<void()> callback);

 private:
  std::shared_ptr<Context> context_;
  std::string name_;
  std::string ns_;
  std::string fqn_;
  std::vector<names::Remap> remaps_;
  Clock clock_;
  Logger logger_;
  std::unique_ptr<Parameters> parameters_;
  std::shared_ptr<ClockSubscriber> clock_subscriber_;
  std::unique_ptr<ParameterService> parameter_service_;
};

}  // namespace veer
