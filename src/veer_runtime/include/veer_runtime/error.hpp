// Errors raised by the runtime. Every error names the thing and the reason.
#pragma once

#include <stdexcept>
#include <string>

namespace veer {

/// Base of every error the runtime raises on bad input or a failed operation.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// A configuration problem (parameter file, launch file, world file, command line).
/// The message has the form "FILE:LINE: KEY: REASON" where the parts are known.
class ConfigError : public Error {
 public:
  ConfigError(const std::string& file, int line, const std::string& key, const std::string& reason)
      : Error(format(file, line, key, reason)), file_(file), line_(line), key_(key) {}
  explicit ConfigError(const std::string& reason) : Error(reason), line_(0) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

  static std::string format(const std::string& file, int line, const std::string& key,
                            const std::string& reason) {
    std::string out;
    if (!file.empty()) out += file;
    if (line > 0) out += ":" + std::to_string(line);
    if (!out.empty()) out += ": ";
    if (!key.empty()) out += "'" + key + "': ";
    out += reason;
    return out;
  }

 private:
  std::string file_;
  int line_;
  std::string key_;
};

}  // namespace veer
