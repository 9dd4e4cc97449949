// veer bag ...: recordings in rosbag2's MCAP layout (record, info, play).
#include "commands.hpp"

namespace veer::cli {

void add_bag_commands(CLI::App& /*root*/, int& /*rc*/) {}

}  // namespace veer::cli
