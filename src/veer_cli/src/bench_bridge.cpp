// veer bench bridge: the Foxglove WebSocket bridge's cost on the running stack.
#include "commands.hpp"

namespace veer::cli {

void add_bench_bridge_command(CLI::App& /*bench*/, int& /*rc*/) {}

}  // namespace veer::cli
