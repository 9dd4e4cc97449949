// Logging to the console (as ROS 2 prints it) and to /rosout as rcl_interfaces/Log.
#pragma once

#include <cstdint>
#include <sstream>
#include <string>

#include "veer_runtime/clock.hpp"

namespace veer {

class Context;

enum class LogLevel : uint8_t { Debug = 10, Info = 20, Warn = 30, Error = 40, Fatal = 50 };

/// "DEBUG", "INFO", ...
const char* to_string(LogLevel level);
/// Parses "debug", "INFO", ...; throws veer::Error naming the value.
LogLevel parse_log_level(const std::string& text);

class Logger {
 public:
  /// `name` is the node's name as ROS prints it ("talker" or "ns.talker").
  Logger(std::string name, Context* context, Clock clock);
  const std::string& name() const { return name_; }
  void set_level(LogLevel level) { level_ = level; }
  LogLevel level() const { return level_; }
  bool enabled(LogLevel level) const { return level >= level_; }

  void log(LogLevel level, const std::string& msg, const char* file = "", const char* function = "",
           int line = 0) const;
  void debug(const std::string& msg) const { log(LogLevel::Debug, msg); }
  void info(const std::string& msg) const { log(LogLevel::Info, msg); }
  void warn(const std::string& msg) const { log(LogLevel::Warn, msg); }
  void error(const std::string& msg) const { log(LogLevel::Error, msg); }
  void fatal(const std::string& msg) const { log(LogLevel::Fatal, msg); }

 private:
  std::string name_;
  Context* context_;
  Clock clock_;
  LogLevel level_;
};

}  // namespace veer

#define VEER_LOG_AT(logger, level, stream_expr)                                  \
  do {                                                                           \
    if ((logger).enabled(level)) {                                               \
      std::ostringstream veer_log_stream_;                                       \
      veer_log_stream_ << stream_expr;                                           \
      (logger).log(level, veer_log_stream_.str(), __FILE__, __func__, __LINE__); \
    }                                                                            \
  } while (0)
#define VEER_DEBUG(logger, s) VEER_LOG_AT(logger, ::veer::LogLevel::Debug, s)
#define VEER_INFO(logger, s) VEER_LOG_AT(logger, ::veer::LogLevel::Info, s)
#define VEER_WARN(logger, s) VEER_LOG_AT(logger, ::veer::LogLevel::Warn, s)
#define VEER_ERROR(logger, s) VEER_LOG_AT(logger, ::veer::LogLevel::Error, s)
#define VEER_FATAL(logger, s) VEER_LOG_AT(logger, ::veer::LogLevel::Fatal, s)
