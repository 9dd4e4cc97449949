// One control cycle of the local controller as the navigator reads it: did the controller
// stop, and why. The one place that classifies the local controller's dwa/diagnostics
// (veer_msgs/DwaDiagnostics) by its `state` field; no DDS here, the component passes the
// message's fields.
//
//   STATE_DRIVING, STATE_TURNING_AT_GOAL,  kNone: the controller drives
//   STATE_AT_GOAL
//   STATE_EVADING                          kEvading: nothing keeps clear of a moving obstacle
//                                          and the controller drives the sequence that meets
//                                          it latest: the robot is acting, not stuck, and a
//                                          recovery (a turn on the spot, backing up) that
//                                          does not see the movers would only undo it; the
//                                          progress check still holds
//   STATE_BLOCKED                          kBlocked: the window held nothing admissible, or
//                                          turning to the goal's heading would touch an
//                                          obstacle: the robot may be stuck, recoveries may
//                                          help
//   STATE_INPUT_STOP                       kInput: the controller stopped before its search,
//                                          on an input that is missing, stale or invalid: a
//                                          sensor fault, which moving the robot would not mend
//   any other value                        kOther: a state this navigator does not know (a
//                                          newer controller): it drives on, and says so
#pragma once

#include <cstdint>
#include <string>

namespace veer::nav {

/// The values of veer_msgs/DwaDiagnostics' STATE_ constants (the component checks that they
/// agree).
enum class ControllerState : uint8_t {
  kDriving = 0,
  kInputStop = 1,
  kBlocked = 2,
  kEvading = 3,
  kTurningAtGoal = 4,
  kAtGoal = 5,
};

enum class ControllerStop { kNone, kInput, kEvading, kBlocked, kOther };

struct ControllerReport {
  ControllerStop stop{ControllerStop::kNone};
  std::string reason;  ///< the controller's stop_reason, as it said it
};

/// Classifies one dwa/diagnostics message by its state (the table above).
inline ControllerReport classify_controller_cycle(uint8_t state, const std::string& stop_reason) {
  switch (static_cast<ControllerState>(state)) {
    case ControllerState::kDriving:
    case ControllerState::kTurningAtGoal:
    case ControllerState::kAtGoal:
      return {ControllerStop::kNone, stop_reason};
    case ControllerState::kEvading:
      return {ControllerStop::kEvading, stop_reason};
    case ControllerState::kBlocked:
      return {ControllerStop::kBlocked, stop_reason.empty() ? std::string("no admissible velocity") : stop_reason};
    case ControllerState::kInputStop:
      return {ControllerStop::kInput, stop_reason.empty() ? std::string("an input is missing or stale") : stop_reason};
  }
  return {ControllerStop::kOther, "controller state " + std::to_string(state) + " unknown to the navigator" +
                                      (stop_reason.empty() ? std::string() : ": " + stop_reason)};
}

}  // namespace veer::nav
