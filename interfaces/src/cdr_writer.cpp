#include "cdr_writer.hpp"

#include <utility>

namespace veer::introspection {
namespace {

constexpr size_t kHeaderSize = 4;

}  // namespace

CdrWriter::CdrWriter() : buffer_{0x00, 0x01, 0x00, 0x00} {}

void CdrWriter::write_string(const std::string& value) {
  write(static_cast<uint32_t>(value.size() + 1));
  buffer_.insert(buffer_.end(), value.begin(), value.end());
  buffer_.push_back(0);
}

void CdrWriter::write_wstring(const std::u16string& value) {
  write(static_cast<uint32_t>(value.size()));
  for (const char16_t unit : value) {
    write(static_cast<uint32_t>(unit));
  }
}

bool CdrWriter::host_is_little_endian() {
  const uint16_t probe = 1;
  uint8_t first;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

void CdrWriter::align(size_t alignment) {
  const size_t misalignment = (buffer_.size() - kHeaderSize) % alignment;
  if (misalignment != 0) {
    buffer_.insert(buffer_.end(), alignment - misalignment, 0);
  }
}

}  // namespace veer::introspection
