#include "cdr_reader.hpp"

namespace veer::introspection {
namespace {

constexpr size_t kHeaderSize = 4;

bool host_is_little_endian() {
  const uint16_t probe = 1;
  uint8_t first;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

}  // namespace

CdrReader::CdrReader(const uint8_t* data, size_t size, FieldPath& path)
    : data_(data), size_(size), path_(path) {
  if (data == nullptr && size != 0) {
    path_.fail("no data");
  }
  if (size < kHeaderSize) {
    path_.fail("the sample has " + std::to_string(size) +
               " bytes, fewer than the 4-byte encapsulation header");
  }
  // The first byte is 0; the second is 0x00 for CDR_BE and 0x01 for CDR_LE.
  if (data[0] != 0 || data[1] > 1) {
    path_.fail("unsupported encapsulation " + std::to_string(data[0]) + " " +
               std::to_string(data[1]) + ", expected CDR_LE (0 1) or CDR_BE (0 0)");
  }
  const bool little_endian = data[1] == 1;
  swap_ = little_endian != host_is_little_endian();
  offset_ = kHeaderSize;
  origin_ = kHeaderSize;
}

bool CdrReader::read_bool() {
  const auto value = read<uint8_t>();
  if (value > 1) {
    path_.fail("boolean byte is " + std::to_string(value) + ", expected 0 or 1");
  }
  return value == 1;
}

std::string CdrReader::read_string() {
  const auto length = read<uint32_t>();
  require(length, "the string");
  std::string value(reinterpret_cast<const char*>(data_ + offset_), length);
  offset_ += length;
  // The length counts the terminating NUL; a length of 0 is accepted too.
  if (!value.empty() && value.back() == '\0') {
    value.pop_back();
  }
  return value;
}

std::u16string CdrReader::read_wstring() {
  const uint32_t length = read_length(4);
  std::u16string value;
  value.reserve(length);
  for (uint32_t i = 0; i < length; ++i) {
    value.push_back(static_cast<char16_t>(read<uint32_t>()));
  }
  return value;
}

void CdrReader::skip(size_t count, size_t size) {
  if (count == 0) {
    return;
  }
  align(size);
  if (count > remaining() / size) {
    path_.fail("truncated: " + std::to_string(count) + " values need " +
               std::to_string(count * size) + " bytes, only " + std::to_string(remaining()) +
               " left");
  }
  offset_ += count * size;
}

uint32_t CdrReader::read_length(size_t min_element_size) {
  const auto length = read<uint32_t>();
  const size_t element = min_element_size == 0 ? 1 : min_element_size;
  if (length > remaining() / element) {
    path_.fail("sequence length " + std::to_string(length) + " needs at least " +
               std::to_string(static_cast<uint64_t>(length) * element) + " bytes, only " +
               std::to_string(remaining()) + " left");
  }
  return length;
}

void CdrReader::align(size_t alignment) {
  const size_t misalignment = (offset_ - origin_) % alignment;
  if (misalignment != 0) {
    const size_t padding = alignment - misalignment;
    require(padding, "alignment padding");
    offset_ += padding;
  }
}

void CdrReader::require(size_t bytes, const char* what) {
  if (bytes > remaining()) {
    path_.fail(std::string("truncated: ") + what + " needs " + std::to_string(bytes) +
               " bytes, only " + std::to_string(remaining()) + " left");
  }
}

}  // namespace veer::introspection
