// veer action ...: ROS 2 actions (list, info, send_goal).
#include "commands.hpp"

namespace veer::cli {

void add_action_commands(CLI::App& /*root*/, int& /*rc*/) {}

}  // namespace veer::cli
