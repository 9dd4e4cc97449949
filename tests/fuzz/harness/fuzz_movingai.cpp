// The MovingAI benchmark readers of veer_planner: a .map, a line "#SCEN", then a .scen. The
// readers throw std::runtime_error (or std::invalid_argument) on bad input.
#include <stdexcept>

#include "fuzz_common.hpp"
#include "veer_planner/movingai.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto [map, scen] = veer_fuzz::split(data, size, "\n#SCEN\n");
  const std::string map_path = veer_fuzz::write_file("fuzz.map", map);
  const std::string scen_path = veer_fuzz::write_file("fuzz.map.scen", scen);
  try {
    const auto m = veer::planner::load_movingai_map(map_path);
    (void)m.view();
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  try {
    (void)veer::planner::load_movingai_scenario(scen_path);
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
