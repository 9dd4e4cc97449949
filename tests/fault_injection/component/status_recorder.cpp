// veer_fault_injection::StatusRecorder: writes what the stack says about itself while faults
// come and go, one JSON object a line, each time it changes: the DWA controller's stop_reason
// on dwa/diagnostics (empty while it drives) and the navigator's state and reason on
// navigation/status, each with the time on the node's clock (sim time under the simulator).
// The fault tests read it after a lockstep run; on a robot it is a log of why it stopped.
//
//   {"t": 3.55, "topic": "dwa/diagnostics", "stop_reason": "no scan for 0.500000 s"}
//   {"t": 0.05, "topic": "navigation/status", "state": "controlling", "reason": "following the plan"}
//
// Topics: subscribes dwa/diagnostics (veer_msgs/DwaDiagnostics), navigation/status
//         (veer_msgs/NavigationStatus)
// Parameters: output_file (required): the file to write (truncated at start).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>
#include <veer_msgs/msg/dwa_diagnostics.hpp>
#include <veer_msgs/msg/navigation_status.hpp>

#include "veer_runtime/component.hpp"
#include "veer_runtime/error.hpp"

namespace veer_fault_injection {

namespace {

const char* state_name(uint8_t state) {
  static const char* const kStates[] = {"idle",      "planning", "controlling", "recovering",
                                        "succeeded", "aborted",  "stopped",     "rejected"};
  return state < 8 ? kStates[state] : "unknown";
}

}  // namespace

class StatusRecorder : public veer::Component {
 public:
  explicit StatusRecorder(const veer::ComponentOptions& options) : veer::Component(options) {
    auto& p = node().parameters();
    const auto path = p.declare<std::string>("output_file", "", "The file to write (required).");
    if (path.empty()) throw veer::ConfigError(node().fqn() + ": output_file: no file given");
    file_.reset(std::fopen(path.c_str(), "w"));
    if (!file_) throw veer::Error(node().fqn() + ": output_file: cannot write '" + path + "'");
    auto& n = node();
    diag_sub_ = n.create_subscription<veer_msgs::msg::DwaDiagnostics>(
        "dwa/diagnostics", veer::qos::default_profile(), [this](const veer_msgs::msg::DwaDiagnostics& m) {
          if (stop_reason_ == m.stop_reason()) return;
          stop_reason_ = m.stop_reason();
          write({{"topic", "dwa/diagnostics"}, {"stop_reason", m.stop_reason()}});
        });
    nav_sub_ = n.create_subscription<veer_msgs::msg::NavigationStatus>(
        "navigation/status", veer::qos::default_profile(),
        [this](const veer_msgs::msg::NavigationStatus& m) {
          const std::string state = state_name(m.state());
          if (nav_ && nav_->first == state && nav_->second == m.reason()) return;
          nav_ = {state, m.reason()};
          write({{"topic", "navigation/status"}, {"state", state}, {"reason", m.reason()}});
        });
  }

 private:
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };

  void write(nlohmann::json line) {
    line["t"] = node().now().seconds();
    const std::string text = line.dump() + "\n";
    std::fputs(text.c_str(), file_.get());
    std::fflush(file_.get());  // changes are rare; a killed process leaves a complete file
  }

  std::unique_ptr<std::FILE, Closer> file_;
  std::optional<std::string> stop_reason_;
  std::optional<std::pair<std::string, std::string>> nav_;
  std::shared_ptr<veer::Subscription<veer_msgs::msg::DwaDiagnostics>> diag_sub_;
  std::shared_ptr<veer::Subscription<veer_msgs::msg::NavigationStatus>> nav_sub_;
};

}  // namespace veer_fault_injection

VEER_REGISTER_COMPONENT(veer_fault_injection::StatusRecorder)
