// veer action list | info | send_goal: the ros2 action verbs on Veer's runtime.
//
// As rcl_action finds them, an action is a topic "<name>/_action/feedback" of a type
// "<pkg>/action/<T>_FeedbackMessage"; its servers are the nodes that write that topic, its
// clients the nodes that read it.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <veer_interfaces/dynamic_message.hpp>
#include <veer_interfaces/type_registry.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/generic_action_client.hpp"
#include "veer_runtime/graph.hpp"

namespace veer::cli {
namespace {

const std::string kFeedbackSuffix = "/_action/feedback";
const std::string kFeedbackTypeSuffix = "_FeedbackMessage";

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// One action seen on the graph: its types and the nodes serving and using it.
struct ActionSeen {
  std::set<std::string> types;
  std::set<std::string> servers;  // "node [type]"
  std::set<std::string> clients;
};

std::map<std::string, ActionSeen> actions_on_graph(const CliSession& s, bool with_types) {
  std::map<std::string, ActionSeen> actions;
  const Graph& graph = s.context->graph();
  for (const auto& e : graph.endpoints()) {
    const std::string topic = names::dds_to_topic(e.dds_topic);
    const std::string type = names::dds_to_ros_type(e.dds_type);
    if (!ends_with(topic, kFeedbackSuffix) || !ends_with(type, kFeedbackTypeSuffix)) continue;
    const std::string action = topic.substr(0, topic.size() - kFeedbackSuffix.size());
    const std::string action_type = type.substr(0, type.size() - kFeedbackTypeSuffix.size());
    ActionSeen& seen = actions[action];
    seen.types.insert(action_type);
    const NodeInfo node = graph.node_of(e.gid);
    if (node.name.empty() || node.name.rfind("_veer_cli_", 0) == 0) continue;
    const std::string who = node.fqn() + (with_types ? " [" + action_type + "]" : "");
    (e.is_writer ? seen.servers : seen.clients).insert(who);
  }
  return actions;
}

std::string fq_action(const std::string& a) { return names::expand(a, "_veer_cli", "/"); }

int action_list(bool show_types, double wait_s) {
  auto s = CliSession::create();
  s.settle(wait_s);
  for (const auto& [name, seen] : actions_on_graph(s, false)) {
    std::cout << name;
    if (show_types) {
      std::cout << " [";
      bool first = true;
      for (const auto& t : seen.types) {
        std::cout << (first ? "" : ", ") << t;
        first = false;
      }
      std::cout << "]";
    }
    std::cout << "\n";
  }
  return 0;
}

int action_info(const std::string& action_in, bool show_types, double wait_s) {
  const std::string action = fq_action(action_in);
  auto s = CliSession::create();
  s.settle(wait_s);
  const auto actions = actions_on_graph(s, show_types);
  auto it = actions.find(action);
  const ActionSeen empty;
  const ActionSeen& seen = it == actions.end() ? empty : it->second;
  std::cout << "Action: " << action << "\n";
  std::cout << "Action clients: " << seen.clients.size() << "\n";
  for (const auto& c : seen.clients) std::cout << "    " << c << "\n";
  std::cout << "Action servers: " << seen.servers.size() << "\n";
  for (const auto& c : seen.servers) std::cout << "    " << c << "\n";
  return 0;
}

struct SendGoalOptions {
  std::string action;
  std::string type;
  std::string goal{"{}"};
  bool feedback{false};
  double server_timeout_s{20.0};
  double timeout_s{0.0};
};

// Prints a decoded message (a YAML map) indented by four spaces, as ros2 action does.
void print_indented(const YAML::Node& node) {
  YAML::Emitter out;
  out << node;
  std::string text = out.c_str();
  if (node.IsMap() && node.size() == 0) text = "{}";
  std::string line;
  std::istringstream lines(text);
  while (std::getline(lines, line)) std::cout << "    " << line << "\n";
}

std::string hex_id(const GoalId& id) {
  std::string s = to_string(id);
  s.erase(std::remove(s.begin(), s.end(), '-'), s.end());
  return s;
}

YAML::Node id_node(const GoalId& id) {
  YAML::Node uuid(YAML::NodeType::Sequence);
  for (uint8_t b : id) uuid.push_back(static_cast<int>(b));
  YAML::Node node;
  node["uuid"] = uuid;
  return node;
}

GoalId id_of(const YAML::Node& goal_id) {
  GoalId id{};
  const YAML::Node uuid = goal_id["uuid"];
  for (std::size_t i = 0; i < id.size() && i < uuid.size(); ++i) {
    id[i] = static_cast<uint8_t>(uuid[i].as<int>());
  }
  return id;
}

const introspection::TypeDescription& part(const std::string& type, const std::string& suffix) {
  const auto* t = introspection::find_type(type + suffix);
  if (t == nullptr) throw Error("unknown action type '" + type + "'");
  return *t;
}

int action_send_goal(const SendGoalOptions& o) {
  if (o.type.find("/action/") == std::string::npos) {
    throw Error("'" + o.type + "' is not an action type (pkg/action/Name)");
  }
  const auto& request_type = part(o.type, "_SendGoal_Request");
  const auto& answer_type = part(o.type, "_SendGoal_Response");
  const auto& result_request_type = part(o.type, "_GetResult_Request");
  const auto& result_type = part(o.type, "_GetResult_Response");
  const auto& feedback_type = part(o.type, "_FeedbackMessage");
  YAML::Node goal;
  try {
    goal = YAML::Load(o.goal);
  } catch (const YAML::Exception& e) {
    throw Error("GOAL '" + o.goal + "' is not valid YAML: " + e.msg);
  }
  if (goal.IsNull()) goal = YAML::Node(YAML::NodeType::Map);
  if (!goal.IsMap()) throw Error("GOAL must be a YAML map such as \"{order: 5}\"");
  const GoalId id = random_goal_id();
  YAML::Node request;
  request["goal_id"] = id_node(id);
  request["goal"] = goal;
  std::vector<uint8_t> request_cdr;
  try {
    request_cdr = introspection::encode(request_type, request);
  } catch (const std::exception& e) {
    throw Error("GOAL does not fit " + o.type + "_Goal: " + e.what());
  }

  auto s = CliSession::create();
  const std::string action = fq_action(o.action);
  std::mutex m;
  std::vector<YAML::Node> feedback;
  std::optional<YAML::Node> answer;
  std::optional<YAML::Node> result;
  auto client = std::make_shared<GenericActionClient>(*s.node, action, o.type);
  client->start([&](const std::vector<uint8_t>& cdr) {
    if (!o.feedback) return;
    try {
      YAML::Node message = introspection::decode(feedback_type, cdr.data(), cdr.size());
      if (id_of(message["goal_id"]) != id) return;
      std::lock_guard<std::mutex> lock(m);
      feedback.push_back(message["feedback"]);
    } catch (const std::exception& e) {
      std::cerr << "veer: warning: malformed feedback on '" << action << "': " << e.what() << "\n";
    }
  });
  Executor::install_signal_handlers();
  Executor& executor = s.context->executor();
  std::cout << "Waiting for an action server to become available..." << std::endl;
  const auto server_deadline =
      std::chrono::milliseconds(static_cast<int64_t>(o.server_timeout_s * 1000));
  if (!client->wait_for_action_server(server_deadline)) {
    throw Error("no action server of '" + action + "' within " +
                std::to_string(o.server_timeout_s) + " s");
  }
  std::cout << "Sending goal:\n";
  print_indented(goal);
  std::cout << std::endl;
  client->send_goal(request_cdr, [&](const std::vector<uint8_t>& cdr) {
    std::lock_guard<std::mutex> lock(m);
    try {
      answer = introspection::decode(answer_type, cdr.data(), cdr.size());
    } catch (const std::exception& e) {
      std::cerr << "veer: warning: malformed answer from '" << action << "': " << e.what() << "\n";
      answer = YAML::Node();
    }
  });
  auto locked = [&m](auto f) {
    return [&m, f] {
      std::lock_guard<std::mutex> lock(m);
      return f() || Executor::interrupted();
    };
  };
  if (!executor.spin_until(locked([&] { return answer.has_value(); }), std::chrono::seconds(30))) {
    if (Executor::interrupted()) return 130;
    throw Error("the action server of '" + action + "' did not answer the goal within 30 s");
  }
  if (!answer.has_value()) return 130;
  if (!(*answer)["accepted"] || (*answer)["accepted"].as<std::string>() != "true") {
    std::cout << "Goal was rejected." << std::endl;
    return 1;
  }
  std::cout << "Goal accepted with ID: " << hex_id(id) << "\n" << std::endl;

  YAML::Node result_request;
  result_request["goal_id"] = id_node(id);
  client->get_result(introspection::encode(result_request_type, result_request),
                     [&](const std::vector<uint8_t>& cdr) {
                       std::lock_guard<std::mutex> lock(m);
                       try {
                         result = introspection::decode(result_type, cdr.data(), cdr.size());
                       } catch (const std::exception& e) {
                         std::cerr << "veer: warning: malformed result from '" << action
                                   << "': " << e.what() << "\n";
                         result = YAML::Node();
                       }
                     });
  const auto start = std::chrono::steady_clock::now();
  bool cancel_sent = false;
  while (true) {
    executor.spin_once(std::chrono::milliseconds(50));
    std::vector<YAML::Node> to_print;
    bool done = false;
    {
      std::lock_guard<std::mutex> lock(m);
      to_print.swap(feedback);
      done = result.has_value();
    }
    for (const auto& f : to_print) {
      std::cout << "Feedback:\n";
      print_indented(f);
      std::cout << std::endl;
    }
    if (done) break;
    const bool timed_out = o.timeout_s > 0 && std::chrono::steady_clock::now() - start >
                                                  std::chrono::duration<double>(o.timeout_s);
    if ((Executor::interrupted() || timed_out) && !cancel_sent) {
      std::cout << (timed_out ? "Timed out" : "Interrupted") << ": canceling the goal" << std::endl;
      client->async_cancel_goal(id, nullptr);
      cancel_sent = true;
    }
    if (cancel_sent && std::chrono::steady_clock::now() - start >
                           std::chrono::duration<double>(o.timeout_s + 30.0)) {
      throw Error("goal " + hex_id(id) + " of '" + action + "' did not end after its cancel");
    }
  }
  const YAML::Node r = *result;
  std::cout << "Result:\n";
  print_indented(r["result"] ? r["result"] : YAML::Node(YAML::NodeType::Map));
  std::cout << std::endl;
  const int status = r["status"] ? r["status"].as<int>() : 0;
  std::cout << "Goal finished with status: " << to_string(static_cast<GoalStatus>(status))
            << std::endl;
  return status == static_cast<int>(GoalStatus::Succeeded) ? 0 : 1;
}

}  // namespace

void add_action_commands(CLI::App& root, int& rc) {
  auto* action = root.add_subcommand("action", "Inspect and use actions (as ros2 action does).");
  action->require_subcommand(1);

  static bool list_types = false;
  static double list_wait = 3.0;
  auto* list = action->add_subcommand("list", "List the actions seen on the network.");
  list->add_flag("-t,--show-types", list_types, "Show each action's type.");
  list->add_option("--wait", list_wait, "Longest wait for discovery, in seconds.")
      ->capture_default_str();
  list->callback([&] { rc = action_list(list_types, list_wait); });

  static std::string info_action;
  static bool info_types = false;
  static double info_wait = 3.0;
  auto* info = action->add_subcommand("info", "Print an action's clients and servers.");
  info->add_option("action", info_action, "Action name, e.g. /navigate_to_pose.")->required();
  info->add_flag("-t,--show-types", info_types, "Show the action's type beside each node.");
  info->add_option("--wait", info_wait, "Longest wait for discovery, in seconds.")
      ->capture_default_str();
  info->callback([&] { rc = action_info(info_action, info_types, info_wait); });

  static SendGoalOptions so;
  auto* send = action->add_subcommand(
      "send_goal",
      "Send a goal and print the answer, the result and (with -f) the feedback; "
      "exit status 0 when the goal succeeded.");
  send->add_option("action", so.action, "Action name, e.g. /navigate_to_pose.")->required();
  send->add_option("type", so.type, "Action type, e.g. nav2_msgs/action/NavigateToPose.")
      ->required();
  send->add_option("goal", so.goal, "Goal as YAML, e.g. \"{pose: {header: {frame_id: map}}}\".");
  send->add_flag("-f,--feedback", so.feedback, "Print the goal's feedback.");
  send->add_option("--server-timeout", so.server_timeout_s,
                   "Seconds to wait for the action server.")
      ->capture_default_str();
  send->add_option("--timeout", so.timeout_s,
                   "Cancel the goal after S seconds (0: wait for its end).")
      ->capture_default_str();
  send->callback([&] { rc = action_send_goal(so); });
}

}  // namespace veer::cli
