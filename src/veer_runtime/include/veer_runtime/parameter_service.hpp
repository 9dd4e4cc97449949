// The ROS 2 parameter services of a node (<node>/list_parameters, get_parameters,
// set_parameters, set_parameters_atomically, describe_parameters, get_parameter_types) and the
// /parameter_events publisher, so that `ros2 param` and `veer param` work on components.
// Conversions between veer::ParameterValue and rcl_interfaces messages live here too.
#pragma once

#include <memory>
#include <rcl_interfaces/msg/parameter_descriptor.hpp>
#include <rcl_interfaces/msg/parameter_event.hpp>
#include <rcl_interfaces/msg/parameter_value.hpp>
#include <rcl_interfaces/srv/describe_parameters.hpp>
#include <rcl_interfaces/srv/get_parameter_types.hpp>
#include <rcl_interfaces/srv/get_parameters.hpp>
#include <rcl_interfaces/srv/list_parameters.hpp>
#include <rcl_interfaces/srv/set_parameters.hpp>
#include <rcl_interfaces/srv/set_parameters_atomically.hpp>

#include "veer_runtime/parameter_value.hpp"
#include "veer_runtime/parameters.hpp"
#include "veer_runtime/publisher.hpp"
#include "veer_runtime/service.hpp"

namespace veer {

class Node;

rcl_interfaces::msg::ParameterValue to_msg(const ParameterValue& value);
ParameterValue from_msg(const rcl_interfaces::msg::ParameterValue& msg);
rcl_interfaces::msg::ParameterDescriptor to_msg(const ParameterDescriptor& d);

class ParameterService {
 public:
  explicit ParameterService(Node& node);
  ~ParameterService();

 private:
  void publish_event(const std::vector<Parameter>& changed);

  Node& node_;
  std::shared_ptr<Publisher<rcl_interfaces::msg::ParameterEvent>> events_;
  std::shared_ptr<Service<rcl_interfaces::srv::ListParameters>> list_;
  std::shared_ptr<Service<rcl_interfaces::srv::GetParameters>> get_;
  std::shared_ptr<Service<rcl_interfaces::srv::SetParameters>> set_;
  std::shared_ptr<Service<rcl_interfaces::srv::SetParametersAtomically>> set_atomically_;
  std::shared_ptr<Service<rcl_interfaces::srv::DescribeParameters>> describe_;
  std::shared_ptr<Service<rcl_interfaces::srv::GetParameterTypes>> get_types_;
};

}  // namespace veer
