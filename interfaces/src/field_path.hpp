// The path of the field being worked on, for error messages.
#pragma once

#include <string>
#include <vector>

#include "veer_interfaces/dynamic_message.hpp"

namespace veer::introspection {

// A stack of path parts such as "poses", "[2]", "pose": text() joins them as
// "poses[2].pose". The codecs push a part when they enter a field or element
// and pop it when they leave.
class FieldPath {
 public:
  void push_field(std::string_view name) { parts_.emplace_back(name); }
  void push_index(size_t index) { parts_.push_back("[" + std::to_string(index) + "]"); }
  void pop() { parts_.pop_back(); }

  std::string text() const {
    std::string out;
    for (const std::string& part : parts_) {
      if (!out.empty() && part.front() != '[') {
        out += '.';
      }
      out += part;
    }
    return out;
  }

  // Throws a CodecError whose message starts with the path.
  [[noreturn]] void fail(const std::string& message) const {
    const std::string where = text();
    throw CodecError((where.empty() ? std::string("message") : where) + ": " + message);
  }

 private:
  std::vector<std::string> parts_;
};

// Pushes a part on construction and pops it on destruction.
class PathScope {
 public:
  PathScope(FieldPath& path, std::string_view field) : path_(path) { path_.push_field(field); }
  PathScope(FieldPath& path, size_t index) : path_(path) { path_.push_index(index); }
  ~PathScope() { path_.pop(); }
  PathScope(const PathScope&) = delete;
  PathScope& operator=(const PathScope&) = delete;

 private:
  FieldPath& path_;
};

}  // namespace veer::introspection
