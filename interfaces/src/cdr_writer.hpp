// Writing of a little-endian XCDR1 (plain CDR) sample.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace veer::introspection {

// Appends primitives to a buffer that starts with the CDR_LE encapsulation
// header 00 01 00 00, aligning each primitive to its size relative to the
// first byte after the header.
class CdrWriter {
 public:
  CdrWriter();

  template <class T>
  void write(T value) {
    align(sizeof(T));
    uint8_t bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    if (!host_is_little_endian()) {
      for (size_t i = 0; i < sizeof(T) / 2; ++i) {
        std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
      }
    }
    buffer_.insert(buffer_.end(), bytes, bytes + sizeof(T));
  }

  // A string: its length including the NUL, its bytes, then the NUL.
  void write_string(const std::string& value);
  // A wstring: its count of UTF-16 code units, then each unit as a uint32.
  void write_wstring(const std::u16string& value);

  std::vector<uint8_t> take() { return std::move(buffer_); }

 private:
  static bool host_is_little_endian();
  void align(size_t alignment);

  std::vector<uint8_t> buffer_;
};

}  // namespace veer::introspection
