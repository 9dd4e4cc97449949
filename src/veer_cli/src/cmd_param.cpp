// veer param list | get | set: the ROS 2 parameter services of running nodes.
#include <iostream>
#include <rcl_interfaces/srv/get_parameters.hpp>
#include <rcl_interfaces/srv/list_parameters.hpp>
#include <rcl_interfaces/srv/set_parameters.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/parameter_service.hpp"

namespace veer::cli {
namespace {

namespace srv = rcl_interfaces::srv;

std::string node_name(const std::string& n) { return n.empty() || n[0] == '/' ? n : "/" + n; }

std::chrono::milliseconds timeout_ms(double s) {
  return std::chrono::milliseconds(static_cast<int64_t>(s * 1000));
}

template <class S>
typename S::Response call(CliSession& s, const std::string& node, const std::string& service,
                          const typename S::Request& req, double timeout_s) {
  auto client = s.node->create_client<S>(node_name(node) + "/" + service);
  if (!client->wait_for_service(timeout_ms(timeout_s))) {
    throw Error("node '" + node_name(node) + "' not found (no " + service + " service within " +
                std::to_string(timeout_s).substr(0, 4) + " s)");
  }
  return client->call(req, timeout_ms(timeout_s));
}

const char* type_label(ParameterType t) {
  switch (t) {
    case ParameterType::Bool:
      return "Boolean";
    case ParameterType::Integer:
      return "Integer";
    case ParameterType::Double:
      return "Double";
    case ParameterType::String:
      return "String";
    case ParameterType::ByteArray:
      return "Byte array";
    case ParameterType::BoolArray:
      return "Boolean array";
    case ParameterType::IntegerArray:
      return "Integer array";
    case ParameterType::DoubleArray:
      return "Double array";
    case ParameterType::StringArray:
      return "String array";
    default:
      return "Not set";
  }
}

}  // namespace

void add_param_commands(CLI::App& root, int& rc) {
  auto* param = root.add_subcommand("param", "Get and set parameters of running nodes.");
  param->require_subcommand(1);
  static std::string node, name, value;
  static double timeout_s = 5.0;

  auto* list = param->add_subcommand("list", "List a node's parameters.");
  list->add_option("node", node, "Node name, e.g. /talker.")->required();
  list->add_option("--timeout", timeout_s, "Seconds to wait for the node.")->capture_default_str();
  list->callback([&] {
    auto s = CliSession::create();
    srv::ListParameters_Request req;
    const auto resp = call<srv::ListParameters>(s, node, "list_parameters", req, timeout_s);
    auto names = resp.result().names();
    std::sort(names.begin(), names.end());
    for (const auto& n : names) std::cout << "  " << n << "\n";
    rc = 0;
  });

  auto* get = param->add_subcommand("get", "Print one parameter's value.");
  get->add_option("node", node, "Node name.")->required();
  get->add_option("name", name, "Parameter name.")->required();
  get->add_option("--timeout", timeout_s, "Seconds to wait for the node.")->capture_default_str();
  get->callback([&] {
    auto s = CliSession::create();
    srv::GetParameters_Request req;
    req.names({name});
    const auto resp = call<srv::GetParameters>(s, node, "get_parameters", req, timeout_s);
    if (resp.values().empty() || resp.values()[0].type() == 0) {
      rc = fail("parameter '" + name + "' is not set on node '" + node_name(node) + "'");
      return;
    }
    const ParameterValue v = from_msg(resp.values()[0]);
    std::cout << type_label(v.type()) << " value is: " << v.to_yaml_string() << "\n";
    rc = 0;
  });

  auto* set = param->add_subcommand("set", "Set one parameter (validated by the node).");
  set->add_option("node", node, "Node name.")->required();
  set->add_option("name", name, "Parameter name.")->required();
  set->add_option("value", value, "New value, typed as YAML (1.5, true, [1, 2], text).")
      ->required();
  set->add_option("--timeout", timeout_s, "Seconds to wait for the node.")->capture_default_str();
  set->callback([&] {
    const ParameterValue v = ParameterValue::parse(value);
    auto s = CliSession::create();
    srv::SetParameters_Request req;
    rcl_interfaces::msg::Parameter p;
    p.name(name);
    p.value(to_msg(v));
    req.parameters().push_back(p);
    const auto resp = call<srv::SetParameters>(s, node, "set_parameters", req, timeout_s);
    if (resp.results().empty() || !resp.results()[0].successful()) {
      rc = fail("setting parameter '" + name + "' failed: " +
                (resp.results().empty() ? std::string("no result") : resp.results()[0].reason()));
      return;
    }
    std::cout << "Set parameter successful\n";
    rc = 0;
  });
}

}  // namespace veer::cli
