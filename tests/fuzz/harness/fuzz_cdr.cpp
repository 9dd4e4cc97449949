// CDR deserialization of every veer_interfaces type through the generic, registry-driven codec
// that `veer topic echo` uses. Input: "pkg/msg/Name\n" followed by one sample (encapsulation
// header included). The contract (dynamic_message.hpp): malformed input throws CodecError and
// never reads past the end; anything else escaping is a finding.
#include <veer_interfaces/dynamic_message.hpp>
#include <veer_interfaces/type_registry.hpp>

#include "fuzz_common.hpp"

namespace vi = veer::introspection;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string name;
  const uint8_t* body = nullptr;
  size_t body_size = 0;
  if (!veer_fuzz::split_type_name(data, size, name, body, body_size)) return 0;
  const vi::TypeDescription* type = vi::find_type(name);
  if (type == nullptr) return 0;
  YAML::Node decoded;
  try {
    decoded = vi::decode(*type, body, body_size);
  } catch (const vi::CodecError&) {
    return 0;
  }
  // What decoded also prints, in every style echo offers.
  (void)vi::to_yaml(*type, body, body_size);
  vi::YamlOptions o;
  o.flow_style = true;
  o.no_arr = true;
  o.truncate_length = 3;
  (void)vi::to_yaml(*type, body, body_size, o);
  // And what `topic pub` takes back: the decoded map encodes (a CodecError is allowed, e.g.
  // for a value the YAML form does not round-trip exactly).
  try {
    (void)vi::encode(*type, decoded);
  } catch (const vi::CodecError&) {
  }
  return 0;
}
