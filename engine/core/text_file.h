#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace dyret {

/// The whole content of a regular file, or nullopt when it does not exist or cannot be read
/// (callers report that with their own error type).
std::optional<std::string> readWholeFile(const std::filesystem::path& path);

}  // namespace dyret
