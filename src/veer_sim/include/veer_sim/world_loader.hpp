// Loads world files (shared/docs/world-format.md) into World, strictly.
//
// Required keys: name, robot.start (x, y, yaw), goal (x, y). Optional keys and defaults:
//   frame: map (it must be map when given); bounds: none; walls: false (needs bounds);
//   robot.profile: paper (or barn); goal.yaw, goal.yaw_tolerance: none;
//   goal.xy_tolerance: 0.25 m (the seed paper's value); limits.time_s: 60 s (the seed
//   paper's runs); reference_path_length: none; obstacles, dynamic_obstacles: none;
//   a rectangle's yaw: 0; a moving obstacle's mode: once and start_time_s: 0.
// Unknown keys at any level are errors. The robot's start must not lie inside any static
// obstacle or wall.
#pragma once

#include <stdexcept>
#include <string>

#include "veer_sim/world.hpp"

namespace veer::sim {

/// A bad world file. The message reads "FILE:LINE: 'KEY': REASON", where LINE is 1-based
/// (0 when there is no line, as for a missing file) and KEY is the dotted path of the key
/// at fault, such as 'obstacles[2].radius' (empty for malformed YAML).
class WorldError : public std::runtime_error {
 public:
  WorldError(const std::string& file, int line, const std::string& key,
             const std::string& reason);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string reason_;
};

/// Reads and parses the world file at `path`; source_file is set to `path`.
World load_world(const std::string& path);

/// Parses world YAML text; `name_for_errors` stands for the file in error messages and
/// becomes source_file.
World parse_world(const std::string& yaml_text, const std::string& name_for_errors);

}  // namespace veer::sim
