#include "veer_runtime/lifecycle_manager.hpp"

#include "veer_runtime/lifecycle.hpp"
#include "veer_runtime/logger.hpp"

namespace veer {

namespace {

namespace M = nav2_msgs::srv::ManageLifecycleNodes_Request_Constants;

using S = LifecycleState;

// lifecycle_msgs/msg/Transition's ids the manager asks for, the state each leads to, and the
// other state in which there is nothing to do (a node already active needs no configure).
struct TransitionInfo {
  uint8_t id;
  const char* label;
  S goal;
  S also_done;
};

const TransitionInfo* find_info(uint8_t id) {
  static const TransitionInfo table[] = {
      {1, "configure", S::Inactive, S::Active},
      {2, "cleanup", S::Unconfigured, S::Unconfigured},
      {3, "activate", S::Active, S::Active},
      {4, "deactivate", S::Inactive, S::Unconfigured},
      {5, "shutdown", S::Finalized, S::Finalized},
  };
  for (const auto& t : table) {
    if (t.id == id) return &t;
  }
  return nullptr;
}

const char* command_name(uint8_t command) {
  switch (command) {
    case M::STARTUP: return "STARTUP";
    case M::PAUSE: return "PAUSE";
    case M::RESUME: return "RESUME";
    case M::RESET: return "RESET";
    case M::SHUTDOWN: return "SHUTDOWN";
    case M::CONFIGURE: return "CONFIGURE";
    case M::CLEANUP: return "CLEANUP";
  }
  return nullptr;
}

}  // namespace

LifecycleManager::LifecycleManager(Node& node, LifecycleManagerOptions options)
    : node_(node), options_(std::move(options)) {
  for (const auto& name : options_.node_names) {
    NodeClients n;
    n.name = name;
    n.change_state = node_.create_client<lifecycle_msgs::srv::ChangeState>(name + "/change_state");
    n.get_state = node_.create_client<lifecycle_msgs::srv::GetState>(name + "/get_state");
    nodes_.push_back(std::move(n));
  }
  using Manage = nav2_msgs::srv::ManageLifecycleNodes;
  manage_nodes_ = node_.create_deferred_service<Manage>(
      "~/manage_nodes", [this](const Manage::Request& q, DeferredService<Manage>::Respond respond) {
        request(q.command(), [respond](bool ok) {
          Manage::Response r;
          r.success(ok);
          respond(r);
        });
      });
  using Trigger = std_srvs::srv::Trigger;
  is_active_service_ = node_.create_service<Trigger>(
      "~/is_active",
      [this](const Trigger::Request&, Trigger::Response& r) { r.success(is_active()); });
  worker_ = std::thread([this] { work(); });
}

LifecycleManager::~LifecycleManager() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    queue_.clear();
  }
  cv_.notify_all();
  worker_.join();
}

void LifecycleManager::request(uint8_t command, std::function<void(bool)> done) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.emplace_back(command, std::move(done));
  }
  cv_.notify_all();
}

bool LifecycleManager::is_active() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return active_;
}

void LifecycleManager::work() {
  for (;;) {
    std::pair<uint8_t, std::function<void(bool)>> item;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      item = std::move(queue_.front());
      queue_.pop_front();
    }
    const bool ok = run(item.first);
    if (item.second) item.second(ok);
  }
}

bool LifecycleManager::run(uint8_t command) {
  const char* name = command_name(command);
  if (name == nullptr) {
    VEER_WARN(node_.logger(), "manage_nodes: unknown command " << static_cast<int>(command)
                                  << " (STARTUP 0, PAUSE 1, RESUME 2, RESET 3, SHUTDOWN 4, "
                                     "CONFIGURE 5, CLEANUP 6)");
    return false;
  }
  std::vector<Step> steps;
  switch (command) {
    case M::STARTUP: steps = {{1, false}, {3, false}}; break;
    case M::PAUSE: steps = {{4, true}}; break;
    case M::RESUME: steps = {{3, false}}; break;
    case M::RESET: steps = {{4, true}, {2, true}}; break;
    case M::SHUTDOWN: steps = {{4, true}, {2, true}, {5, true}}; break;
    case M::CONFIGURE: steps = {{1, false}}; break;
    default: steps = {{2, true}}; break;  // CLEANUP
  }
  const bool brings_up = command == M::STARTUP || command == M::RESUME;
  if (!brings_up && command != M::CONFIGURE) {
    std::lock_guard<std::mutex> lock(mutex_);
    active_ = false;
  }
  VEER_INFO(node_.logger(), "manage_nodes: " << name << " of " << nodes_.size() << " nodes");
  for (const auto& step : steps) {
    if (!run_step(step)) {
      VEER_ERROR(node_.logger(), "manage_nodes: " << name << " failed");
      std::lock_guard<std::mutex> lock(mutex_);
      active_ = false;
      return false;
    }
  }
  if (brings_up) {
    std::lock_guard<std::mutex> lock(mutex_);
    active_ = true;
  }
  VEER_INFO(node_.logger(), "manage_nodes: " << name << " done");
  return true;
}

bool LifecycleManager::run_step(const Step& step) {
  const size_t n = nodes_.size();
  for (size_t i = 0; i < n; ++i) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stopping_) return false;
    }
    if (!transition(nodes_[step.reverse ? n - 1 - i : i], step.transition)) return false;
  }
  return true;
}

bool LifecycleManager::transition(NodeClients& n, uint8_t id) {
  const TransitionInfo* t = find_info(id);
  const auto timeout = options_.service_timeout;
  try {
    auto state = static_cast<S>(n.get_state->call({}, timeout).current_state().id());
    if (state == t->goal || state == t->also_done) return true;
    lifecycle_msgs::srv::ChangeState_Request q;
    q.transition().id(id);
    const bool accepted = n.change_state->call(q, timeout).success();
    state = static_cast<S>(n.get_state->call({}, timeout).current_state().id());
    if (!accepted || state != t->goal) {
      VEER_ERROR(node_.logger(), "manage_nodes: " << t->label << " of '" << n.name
                                     << "' did not succeed: it is '" << to_string(state)
                                     << "', not '" << to_string(t->goal) << "'");
      return false;
    }
    VEER_INFO(node_.logger(), "manage_nodes: '" << n.name << "' is " << to_string(state));
    return true;
  } catch (const Error& e) {
    VEER_ERROR(node_.logger(), "manage_nodes: " << t->label << " of '" << n.name
                                   << "': " << e.what());
    return false;
  }
}

}  // namespace veer
