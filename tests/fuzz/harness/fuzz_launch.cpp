// The YAML launch file reader (launch-scripts/*.launch.yaml). The input is written as a file
// (includes and `from:` parameter files are resolved relative to it); find-pkg-share points
// at the same scratch directory. Errors are veer::Error (ConfigError with file, line, key).
#include "fuzz_common.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/launch_description.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = veer_fuzz::write_file("fuzz.launch.yaml", data, size);
  const std::string share = veer_fuzz::scratch_dir().string();
  try {
    (void)veer::load_launch_file(path, {}, [&](const std::string&) { return share; });
  } catch (const veer::Error&) {
  }
  try {
    (void)veer::load_launch_file(path, {{"world", "w.yaml"}, {"use_sim_time", "true"}},
                                 [&](const std::string&) { return share; });
  } catch (const veer::Error&) {
  }
  return 0;
}
