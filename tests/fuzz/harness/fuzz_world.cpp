// The world file parser of veer_sim (tests/scenario/worlds/*.yaml). Errors are WorldError.
#include "fuzz_common.hpp"
#include "veer_sim/world_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)veer::sim::parse_world(text, "fuzz.yaml");
  } catch (const veer::sim::WorldError&) {
  }
  return 0;
}
