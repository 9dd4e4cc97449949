// Helpers shared by the harnesses.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace veer_fuzz {

// A directory of this process under TMPDIR, made once and reused by every input.
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    const char* t = std::getenv("TMPDIR");
    std::filesystem::path d = std::filesystem::path(t && *t ? t : "/tmp") /
                              ("veer_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::string write_file(const std::string& name, const void* data, size_t size) {
  const auto path = scratch_dir() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path.string();
}

inline std::string write_file(const std::string& name, std::string_view text) {
  return write_file(name, text.data(), text.size());
}

// Splits an input at the first `separator`: {before, after}; after is empty without one.
inline std::pair<std::string_view, std::string_view> split(const uint8_t* data, size_t size,
                                                           std::string_view separator) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const auto at = all.find(separator);
  if (at == std::string_view::npos) return {all, {}};
  return {all.substr(0, at), all.substr(at + separator.size())};
}

// "pkg/msg/Name\n" then the CDR bytes: the format of the CDR corpora.
inline bool split_type_name(const uint8_t* data, size_t size, std::string& name,
                            const uint8_t*& body, size_t& body_size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const auto nl = all.find('\n');
  if (nl == std::string_view::npos || nl > 200) return false;
  name.assign(all.substr(0, nl));
  body = data + nl + 1;
  body_size = size - nl - 1;
  return true;
}

}  // namespace veer_fuzz
