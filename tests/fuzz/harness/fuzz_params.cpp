// The ROS 2 parameter file parser (params/*.yaml, --params-file). Errors are veer::Error
// (ConfigError with file, line and key).
#include "fuzz_common.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/parameter_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const veer::ParameterFile f = veer::ParameterFile::parse(text, "fuzz.yaml");
    for (const auto& key : f.node_keys()) (void)f.for_node(key);
    (void)f.for_node("/navigator");
    (void)f.for_node("/robot1/local_costmap");
    (void)f.wildcard_entries();
  } catch (const veer::Error&) {
  }
  return 0;
}
