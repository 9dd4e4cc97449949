// One control cycle of the local controller as the navigator reads it: did the controller
// stop, and why. The one place that classifies the DWA controller's dwa/diagnostics
// (veer_msgs/DwaDiagnostics); no DDS here, the component passes the message's fields.
//
// The convention, kept by veer_dwa's DwaController (src/veer_dwa/component/dwa_controller.cpp,
// whose tests check it) without a field of its own in the message:
//
//   candidates > 0, admissible == 0,       kEvading: no arc keeps clear of a moving obstacle
//     stop_reason "evading a moving ..."   and the controller drives the one that meets it
//                                          latest: the robot is acting, not stuck, and a
//                                          recovery (a turn on the spot, backing up) that
//                                          does not see the movers would only undo it; the
//                                          progress check still holds
//   candidates > 0, admissible == 0        kBlocked: the window held no admissible velocity
//                                          (stop_reason "no admissible velocity: ...", or
//                                          "turning to the goal's heading would touch an
//                                          obstacle"): the robot may be stuck, recoveries may
//                                          help
//   candidates == 0, stop_reason not empty kInput: the controller stopped before its search,
//                                          on an input that is missing, stale or invalid
//                                          ("no odometry for 0.5 s", "odometry on '/odom' is
//                                          frozen: ...", "no scan for ...", "the robot's pose
//                                          is stale", "no local costmap ...", ...): a sensor
//                                          fault, which moving the robot would not mend
//   stop_reason empty                      kNone: the controller drives
//   anything else                          kOther: a reason beside a command it chose
//                                          among admissible ones (none such today): it drives
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace veer::nav {

enum class ControllerStop { kNone, kInput, kEvading, kBlocked, kOther };

struct ControllerReport {
  ControllerStop stop{ControllerStop::kNone};
  std::string reason;  ///< the controller's stop_reason, as it said it
};

/// Classifies one dwa/diagnostics message by the convention above.
inline ControllerReport classify_controller_cycle(uint32_t candidates, uint32_t admissible,
                                                  const std::string& stop_reason) {
  if (candidates > 0 && admissible == 0) {
    // veer_dwa's kEvadingReason (veer_dwa/dwa.hpp; this package does not depend on it).
    constexpr std::string_view kEvading = "evading a moving obstacle";
    if (std::string_view(stop_reason).substr(0, kEvading.size()) == kEvading) {
      return {ControllerStop::kEvading, stop_reason};
    }
    return {ControllerStop::kBlocked,
            stop_reason.empty() ? std::string("no admissible velocity") : stop_reason};
  }
  if (stop_reason.empty()) return {ControllerStop::kNone, {}};
  if (candidates == 0) return {ControllerStop::kInput, stop_reason};
  return {ControllerStop::kOther, stop_reason};
}

}  // namespace veer::nav
