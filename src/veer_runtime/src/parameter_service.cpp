#include "veer_runtime/parameter_service.hpp"

#include "veer_runtime/node.hpp"

namespace veer {

namespace msg = rcl_interfaces::msg;
namespace srv = rcl_interfaces::srv;

msg::ParameterValue to_msg(const ParameterValue& value) {
  msg::ParameterValue m;
  m.type(static_cast<uint8_t>(value.type()));
  switch (value.type()) {
    case ParameterType::NotSet:
      break;
    case ParameterType::Bool:
      m.bool_value(value.as_bool());
      break;
    case ParameterType::Integer:
      m.integer_value(value.as_integer());
      break;
    case ParameterType::Double:
      m.double_value(value.as_double());
      break;
    case ParameterType::String:
      m.string_value(value.as_string());
      break;
    case ParameterType::ByteArray:
      m.byte_array_value(value.as_byte_array());
      break;
    case ParameterType::BoolArray:
      m.bool_array_value(value.as_bool_array());
      break;
    case ParameterType::IntegerArray:
      m.integer_array_value(value.as_integer_array());
      break;
    case ParameterType::DoubleArray:
      m.double_array_value(value.as_double_array());
      break;
    case ParameterType::StringArray:
      m.string_array_value(value.as_string_array());
      break;
  }
  return m;
}

ParameterValue from_msg(const msg::ParameterValue& m) {
  switch (static_cast<ParameterType>(m.type())) {
    case ParameterType::NotSet:
      return ParameterValue();
    case ParameterType::Bool:
      return ParameterValue(m.bool_value());
    case ParameterType::Integer:
      return ParameterValue(static_cast<int64_t>(m.integer_value()));
    case ParameterType::Double:
      return ParameterValue(m.double_value());
    case ParameterType::String:
      return ParameterValue(m.string_value());
    case ParameterType::ByteArray:
      return ParameterValue(m.byte_array_value());
    case ParameterType::BoolArray:
      return ParameterValue(m.bool_array_value());
    case ParameterType::IntegerArray:
      return ParameterValue(
          std::vector<int64_t>(m.integer_array_value().begin(), m.integer_array_value().end()));
    case ParameterType::DoubleArray:
      return ParameterValue(m.double_array_value());
    case ParameterType::StringArray:
      return ParameterValue(m.string_array_value());
  }
  throw Error("parameter value of unknown type " + std::to_string(m.type()));
}

msg::ParameterDescriptor to_msg(const ParameterDescriptor& d) {
  msg::ParameterDescriptor m;
  m.name(d.name);
  m.type(static_cast<uint8_t>(d.type));
  m.description(d.description);
  m.additional_constraints(d.additional_constraints);
  m.read_only(d.read_only);
  m.dynamic_typing(false);
  if (d.integer_range) {
    msg::IntegerRange r;
    r.from_value(d.integer_range->from);
    r.to_value(d.integer_range->to);
    r.step(d.integer_range->step);
    m.integer_range().push_back(r);
  }
  if (d.floating_point_range) {
    msg::FloatingPointRange r;
    r.from_value(d.floating_point_range->from);
    r.to_value(d.floating_point_range->to);
    r.step(d.floating_point_range->step);
    m.floating_point_range().push_back(r);
  }
  return m;
}

namespace {

std::vector<Parameter> from_msgs(const std::vector<msg::Parameter>& in) {
  std::vector<Parameter> out;
  for (const auto& p : in) out.push_back(Parameter{p.name(), from_msg(p.value())});
  return out;
}

msg::SetParametersResult to_msg(const SetParametersResult& r) {
  msg::SetParametersResult m;
  m.successful(r.successful);
  m.reason(r.reason);
  return m;
}

}  // namespace

ParameterService::ParameterService(Node& node) : node_(node) {
  const std::string base = node.fqn() + "/";
  events_ =
      node.create_publisher<msg::ParameterEvent>("/parameter_events", qos::parameter_events());
  list_ = std::make_shared<Service<srv::ListParameters>>(
      node, base + "list_parameters",
      [this](const srv::ListParameters_Request& req, srv::ListParameters_Response& resp) {
        const auto result = node_.parameters().list(req.prefixes(), req.depth());
        resp.result().names(result.names);
        resp.result().prefixes(result.prefixes);
      });
  get_ = std::make_shared<Service<srv::GetParameters>>(
      node, base + "get_parameters",
      [this](const srv::GetParameters_Request& req, srv::GetParameters_Response& resp) {
        for (const auto& name : req.names()) {
          // An undeclared name gets a PARAMETER_NOT_SET value, as rclcpp answers.
          resp.values().push_back(node_.parameters().has(name)
                                      ? to_msg(node_.parameters().get(name))
                                      : msg::ParameterValue());
        }
      });
  set_ = std::make_shared<Service<srv::SetParameters>>(
      node, base + "set_parameters",
      [this](const srv::SetParameters_Request& req, srv::SetParameters_Response& resp) {
        for (const auto& p : from_msgs(req.parameters())) {
          const auto r = node_.parameters().set({p});
          if (r.successful) publish_event({p});
          resp.results().push_back(to_msg(r));
        }
      });
  set_atomically_ = std::make_shared<Service<srv::SetParametersAtomically>>(
      node, base + "set_parameters_atomically",
      [this](const srv::SetParametersAtomically_Request& req,
             srv::SetParametersAtomically_Response& resp) {
        const auto params = from_msgs(req.parameters());
        const auto r = node_.parameters().set_atomically(params);
        if (r.successful) publish_event(params);
        resp.result(to_msg(r));
      });
  describe_ = std::make_shared<Service<srv::DescribeParameters>>(
      node, base + "describe_parameters",
      [this](const srv::DescribeParameters_Request& req, srv::DescribeParameters_Response& resp) {
        for (const auto& name : req.names()) {
          if (node_.parameters().has(name)) {
            resp.descriptors().push_back(to_msg(node_.parameters().descriptor(name)));
          } else {
            msg::ParameterDescriptor d;
            d.name(name);
            resp.descriptors().push_back(d);
          }
        }
      });
  get_types_ = std::make_shared<Service<srv::GetParameterTypes>>(
      node, base + "get_parameter_types",
      [this](const srv::GetParameterTypes_Request& req, srv::GetParameterTypes_Response& resp) {
        for (const auto& name : req.names()) {
          resp.types().push_back(node_.parameters().has(name)
                                     ? static_cast<uint8_t>(node_.parameters().get(name).type())
                                     : 0);
        }
      });
  for (auto* s : std::initializer_list<ServiceBase*>{list_.get(), get_.get(), set_.get(),
                                                     set_atomically_.get(), describe_.get(),
                                                     get_types_.get()}) {
    s->start();
  }
}

ParameterService::~ParameterService() = default;

void ParameterService::publish_event(const std::vector<Parameter>& changed) {
  msg::ParameterEvent ev;
  const Time now = node_.now();
  ev.stamp().sec(now.sec());
  ev.stamp().nanosec(now.nanosec());
  ev.node(node_.fqn());
  for (const auto& p : changed) {
    msg::Parameter m;
    m.name(p.name);
    m.value(to_msg(p.value));
    ev.changed_parameters().push_back(m);
  }
  events_->publish(ev);
}

}  // namespace veer
