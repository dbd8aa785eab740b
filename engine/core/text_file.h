#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace dyret {

/// The largest input file (config, gait, surface, URDF, script) read: 4 MiB, far above any real
/// one, so a wrong or hostile file is refused before it is parsed.
inline constexpr std::size_t kMaxInputFileBytes = 4u << 20;

/// The whole content of a regular file, or nullopt when it does not exist or cannot be read
/// (callers report that with their own error type).
/// @throws ConfigError naming the file when it is larger than `max_bytes`
std::optional<std::string> readWholeFile(const std::filesystem::path& path,
                                         std::size_t max_bytes = kMaxInputFileBytes);

/// Writes `text` beside `path`, then renames it there, so a failed write never leaves half a
/// file. @throws ConfigError "<path>: cannot be written"
void writeFileAtomically(const std::filesystem::path& path, const std::string& text);

/// At most `max` characters of a value, for echoing it in a message ("..." when cut).
std::string excerpt(const std::string& value, std::size_t max = 60);

}  // namespace dyret
