#include "callback_fault.hpp"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "veer_runtime/error.hpp"
#include "veer_runtime/logger.hpp"

namespace veer::detail {
namespace {

std::atomic<unsigned long> g_faults{0};

std::string describe(std::exception_ptr error) {
  try {
    if (error) std::rethrow_exception(error);
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "an exception that is not a std::exception";
  }
  return "an unknown error";
}

}  // namespace

OnException on_exception_policy() {
  const char* v = std::getenv("VEER_ON_EXCEPTION");
  if (v == nullptr || *v == '\0' || std::strcmp(v, "continue") == 0) return OnException::Continue;
  if (std::strcmp(v, "exit") == 0) return OnException::Exit;
  throw Error(std::string("VEER_ON_EXCEPTION: '") + v + "' is neither 'continue' nor 'exit'");
}

void report_callback_fault(const Logger* logger, const std::string& where,
                           std::exception_ptr error) {
  g_faults.fetch_add(1);
  OnException policy = OnException::Continue;
  try {
    policy = on_exception_policy();
  } catch (const std::exception&) {
    policy = OnException::Exit;  // checked at the container's start; be safe if it changed
  }
  const std::string what = describe(error);
  const std::string action = policy == OnException::Exit
                                 ? "exiting (VEER_ON_EXCEPTION=exit)"
                                 : "the callback is abandoned, the process runs on";
  const std::string msg = where + " threw: " + what + "; " + action;
  try {
    if (logger != nullptr) {
      logger->log(policy == OnException::Exit ? LogLevel::Fatal : LogLevel::Error,
                  "callback fault in node '" + logger->name() + "': " + msg);
    } else {
      std::fprintf(stderr, "[ERROR] [veer_runtime]: callback fault: %s\n", msg.c_str());
    }
  } catch (...) {
    std::fprintf(stderr, "[ERROR] [veer_runtime]: callback fault: %s\n", msg.c_str());
  }
  if (policy == OnException::Exit) {
    std::fflush(stdout);
    std::fflush(stderr);
    std::_Exit(kCallbackFaultExitStatus);
  }
}

unsigned long callback_fault_count() { return g_faults.load(); }

}  // namespace veer::detail
