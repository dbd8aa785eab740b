#include "engine/core/text_file.h"

#include <fstream>
#include <sstream>
#include <system_error>

#include "engine/core/error.h"

namespace dyret {

std::optional<std::string> readWholeFile(const std::filesystem::path& path,
                                         std::size_t max_bytes) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    return std::nullopt;
  }
  const auto size = std::filesystem::file_size(path, error);
  if (!error && size > max_bytes) {
    throw ConfigError(path.string() + ": " + std::to_string(size) +
                      " bytes; input files are limited to " + std::to_string(max_bytes >> 20) +
                      " MiB");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str().size() > max_bytes) {  // grew while read
    throw ConfigError(path.string() + ": input files are limited to " +
                      std::to_string(max_bytes >> 20) + " MiB");
  }
  return text.str();
}

std::string excerpt(const std::string& value, std::size_t max) {
  if (value.size() <= max) {
    return value;
  }
  return value.substr(0, max) + "...";
}

void writeFileAtomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw ConfigError(path.string() + ": cannot be written");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw ConfigError(path.string() + ": cannot be written");
  }
}

}  // namespace dyret
