// What happens when a callback (subscription, timer, service) throws: the fault is reported
// with the node's name and the exception's what(), on the console and /rosout, and then,
// by VEER_ON_EXCEPTION:
//   continue (the default)  the callback is abandoned; the executor runs the other callbacks
//                           of this and every other component on, so a container keeps its
//                           healthy components (and the simulator's base its brake) running;
//   exit                    the process exits at once with status 70 (EX_SOFTWARE), so that a
//                           supervisor (systemd, `veer launch`) sees a failure and restarts it.
// Private to veer_runtime (not installed): changing it rebuilds no other package.
#pragma once

#include <exception>
#include <string>

namespace veer {

class Logger;

namespace detail {

enum class OnException { Continue, Exit };

/// Exit status of a process that VEER_ON_EXCEPTION=exit ends.
constexpr int kCallbackFaultExitStatus = 70;

/// The policy of VEER_ON_EXCEPTION; throws veer::Error naming the variable for a bad value.
OnException on_exception_policy();

/// Reports the exception being handled (call from a catch block): `where` says which callback
/// ("timer", "subscription on '/scan'", ...). With `logger` null the node is unknown.
void report_callback_fault(const Logger* logger, const std::string& where,
                           std::exception_ptr error);

/// How many callback faults this process reported (tests).
unsigned long callback_fault_count();

}  // namespace detail
}  // namespace veer
