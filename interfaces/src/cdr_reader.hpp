// Bounds-checked reading of an XCDR1 (plain CDR) body.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>

#include "field_path.hpp"

namespace veer::introspection {

// Reads primitives from a byte buffer, aligning each to its size relative to
// the start of the body and swapping bytes when the sample is big-endian.
// Every read is checked against the end of the buffer: a short buffer is a
// CodecError naming the field being read, never an overread.
class CdrReader {
 public:
  // data and size cover the whole sample, encapsulation header included; the
  // header is read and checked here.
  CdrReader(const uint8_t* data, size_t size, FieldPath& path);

  template <class T>
  T read() {
    align(sizeof(T));
    require(sizeof(T), "a value");
    T value;
    std::memcpy(&value, data_ + offset_, sizeof(T));
    offset_ += sizeof(T);
    return swap_ ? byte_swapped(value) : value;
  }

  bool read_bool();
  std::string read_string();
  std::u16string read_wstring();

  // Skips count primitives of the given size, aligned like a read of them.
  void skip(size_t count, size_t size);

  // Reads a sequence length and checks that the buffer can hold that many
  // elements of at least min_element_size bytes each.
  uint32_t read_length(size_t min_element_size);

  size_t remaining() const { return size_ - offset_; }

 private:
  void align(size_t alignment);
  void require(size_t bytes, const char* what);

  template <class T>
  static T byte_swapped(T value) {
    uint8_t bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    for (size_t i = 0; i < sizeof(T) / 2; ++i) {
      std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
    }
    std::memcpy(&value, bytes, sizeof(T));
    return value;
  }

  const uint8_t* data_;
  size_t size_;
  size_t offset_ = 0;
  size_t origin_ = 0;
  bool swap_ = false;
  FieldPath& path_;
};

}  // namespace veer::introspection
