// Private helper shared by the parameter file and launch file readers.
#pragma once

#include <string>

namespace veer::detail {

/// The whole content of the file at 'path'. Throws ConfigError(path, 0, "", "cannot open:
/// <strerror>") when it cannot be opened, and "cannot read: ..." when reading fails.
std::string read_text_file(const std::string& path);

}  // namespace veer::detail
