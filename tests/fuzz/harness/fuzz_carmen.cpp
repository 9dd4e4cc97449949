// The CARMEN log reader of veer_localization (FLASER / ROBOTLASER1 / ODOM lines). Bad lines are
// skipped as issues, or throw CarmenError with stop_on_error.
#include "fuzz_common.hpp"
#include "veer_localization/carmen_log.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = veer_fuzz::write_file("fuzz.log", data, size);
  veer::localization::CarmenOptions o;
  try {
    (void)veer::localization::read_carmen_log(path, o);
  } catch (const veer::localization::CarmenError&) {
  }
  o.stop_on_error = true;
  try {
    (void)veer::localization::read_carmen_log(path, o);
  } catch (const veer::localization::CarmenError&) {
  }
  return 0;
}
