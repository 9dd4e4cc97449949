#include "veer_runtime/node.hpp"

#include "callback_fault.hpp"

#include <rosgraph_msgs/msg/clock.hpp>
#include <veer_interfaces/type_registry.hpp>

#include "veer_runtime/error.hpp"
#include "veer_runtime/graph.hpp"
#include "veer_runtime/parameter_service.hpp"
#include "veer_runtime/rosout.hpp"

namespace veer {

/// Feeds /clock into the process's time source when use_sim_time is set.
class ClockSubscriber {
 public:
  explicit ClockSubscriber(Node& node) {
    sub_ = node.create_subscription<rosgraph_msgs::msg::Clock>(
        "/clock", qos::clock(),
        [ts = node.context().time_source()](const rosgraph_msgs::msg::Clock& msg) {
          ts->set_sim_time(Time::from_msg(msg.clock().sec(), msg.clock().nanosec()));
        });
  }

 private:
  std::shared_ptr<Subscription<rosgraph_msgs::msg::Clock>> sub_;
};

namespace {

std::string logger_name(const std::string& ns, const std::string& name) {
  // ROS prints "ns.name" for a node in a namespace.
  std::string n = names::normalize_namespace(ns);
  if (n == "/") return name;
  std::string out;
  for (std::size_t i = 1; i < n.size(); ++i) out += n[i] == '/' ? '.' : n[i];
  return out + "." + name;
}

}  // namespace

Node::Node(std::shared_ptr<Context> context, NodeOptions options)
    : context_(std::move(context)),
      name_(options.name),
      ns_(names::normalize_namespace(options.ns)),
      fqn_(names::node_fqn(options.ns, options.name)),
      remaps_(std::move(options.remaps)),
      clock_(ClockType::Ros, context_->time_source()),
      logger_(logger_name(options.ns, options.name), context_.get(), clock_) {
  names::validate_node_name(name_);
  names::validate_namespace(ns_);
  parameters_ = std::make_unique<Parameters>(fqn_, std::move(options.parameter_overrides));
  context_->graph().add_node(ns_, name_);
  if (context_->dds_enabled()) {
    context_->graph().add_endpoint(fqn_, context_->rosout().gid(), true);
  }
  const bool use_sim_time = parameters_->declare<bool>(
      "use_sim_time", false, "Read time from /clock (sim time) instead of the system clock.");
  if (use_sim_time) {
    context_->time_source()->set_active(true);
    if (context_->dds_enabled()) clock_subscriber_ = std::make_shared<ClockSubscriber>(*this);
  }
  if (options.parameter_services && context_->dds_enabled()) {
    parameter_service_ = std::make_unique<ParameterService>(*this);
  }
}

Node::~Node() {
  parameter_service_.reset();
  clock_subscriber_.reset();
  context_->graph().remove_node(ns_, name_);
}

std::string Node::resolve_name(const std::string& name) const {
  return names::remap(names::expand(name, name_, ns_), remaps_, name_, ns_);
}

const introspection::TypeDescription& find_message_type(const std::string& ros_type) {
  const auto* t = introspection::find_type(ros_type);
  if (t == nullptr) {
    throw Error("unknown message type '" + ros_type +
                "' (known types are those of interfaces/, e.g. geometry_msgs/msg/Twist)");
  }
  return *t;
}

std::shared_ptr<GenericPublisher> Node::create_generic_publisher(const std::string& topic,
                                                                 const std::string& ros_type,
                                                                 const QoS& qos) {
  const auto& t = find_message_type(ros_type);
  return std::make_shared<GenericPublisher>(*this, resolve_name(topic), std::string(t.dds_name),
                                            std::string(t.type_hash), qos);
}

std::shared_ptr<GenericSubscription> Node::create_generic_subscription(
    const std::string& topic, const std::string& ros_type, const QoS& qos,
    GenericSubscription::Callback callback) {
  const auto& t = find_message_type(ros_type);
  auto sub =
      std::make_shared<GenericSubscription>(*this, resolve_name(topic), std::string(t.dds_name),
                                            std::string(t.type_hash), qos, std::move(callback));
  sub->start();
  return sub;
}

namespace {

// A timer's callback that reports what it throws with the node's name (callback_fault.hpp).
std::function<void()> guarded(const Logger& logger, std::function<void()> callback) {
  return [logger, callback = std::move(callback)] {
    try {
      callback();
    } catch (...) {
      detail::report_callback_fault(&logger, "a timer", std::current_exception());
    }
  };
}

}  // namespace

std::shared_ptr<Timer> Node::create_timer(Duration period, std::function<void()> callback) {
  auto t = std::make_shared<Timer>(clock_, period, guarded(logger_, std::move(callback)));
  context_->executor().add_timer(t);
  return t;
}

std::shared_ptr<Timer> Node::create_wall_timer(Duration period, std::function<void()> callback) {
  auto t = std::make_shared<Timer>(Clock(ClockType::Steady, context_->time_source()), period,
                                   guarded(logger_, std::move(callback)));
  context_->executor().add_timer(t);
  return t;
}

}  // namespace veer
