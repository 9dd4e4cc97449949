#include "veer_runtime/logger.hpp"

#include <cstdio>
#include <cstdlib>
#include <mutex>

#include "veer_runtime/context.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/rosout.hpp"

namespace veer {
namespace {

std::mutex g_console_mutex;

LogLevel default_level() {
  const char* v = std::getenv("VEER_LOG_LEVEL");
  if (v == nullptr || *v == '\0') return LogLevel::Info;
  try {
    return parse_log_level(v);
  } catch (const Error&) {
    return LogLevel::Info;
  }
}

}  // namespace

const char* to_string(LogLevel level) {
  switch (level) {
    case LogLevel::Debug:
      return "DEBUG";
    case LogLevel::Info:
      return "INFO";
    case LogLevel::Warn:
      return "WARN";
    case LogLevel::Error:
      return "ERROR";
    case LogLevel::Fatal:
      return "FATAL";
  }
  return "INFO";
}

LogLevel parse_log_level(const std::string& text) {
  std::string t;
  for (char c : text) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (t == "debug") return LogLevel::Debug;
  if (t == "info") return LogLevel::Info;
  if (t == "warn" || t == "warning") return LogLevel::Warn;
  if (t == "error") return LogLevel::Error;
  if (t == "fatal") return LogLevel::Fatal;
  throw Error("unknown log level '" + text + "': expected debug, info, warn, error or fatal");
}

Logger::Logger(std::string name, Context* context, Clock clock)
    : name_(std::move(name)),
      context_(context),
      clock_(std::move(clock)),
      level_(default_level()) {}

void Logger::log(LogLevel level, const std::string& msg, const char* file, const char* function,
                 int line) const {
  if (!enabled(level)) return;
  const Time stamp = clock_.now();
  {
    std::lock_guard<std::mutex> lock(g_console_mutex);
    std::fprintf(stderr, "[%s] [%d.%09u] [%s]: %s\n", to_string(level), stamp.sec(),
                 stamp.nanosec(), name_.c_str(), msg.c_str());
  }
  if (context_ != nullptr) {
    // /rosout carries system time, as rcutils stamps every log line (even on sim time); the
    // console shows the node's clock, which is what a simulated run's log wants.
    context_->rosout().write(Clock::system_now(), static_cast<uint8_t>(level), name_, msg, file ? file : "",
                             function ? function : "", static_cast<uint32_t>(line));
  }
}

}  // namespace veer
