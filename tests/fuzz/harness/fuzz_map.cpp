// The map_server loader of veer_localization: a map YAML and its PGM. Input: the YAML text, a
// line "#PGM", then the PGM bytes; they are written as map.yaml and map.pgm side by side (the
// seeds' YAML says `image: map.pgm`). Errors are MapError.
#include "fuzz_common.hpp"
#include "veer_localization/map_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace L = veer::localization;
  const auto [yaml, pgm] = veer_fuzz::split(data, size, "\n#PGM\n");
  const std::string yaml_path = veer_fuzz::write_file("map.yaml", yaml);
  const std::string pgm_path = veer_fuzz::write_file("map.pgm", pgm);
  try {
    (void)L::read_pgm(pgm_path);
  } catch (const L::MapError&) {
  }
  try {
    (void)L::load_map(yaml_path);
  } catch (const L::MapError&) {
  }
  return 0;
}
