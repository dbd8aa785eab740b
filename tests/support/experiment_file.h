// Writes an experiment config for a test (the format line added).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace dyret::test {

inline std::filesystem::path writeConfig(const std::filesystem::path& dir, const std::string& name,
                                         const std::string& body) {
  const auto path = dir / name;
  std::ofstream(path) << "format: dyret-experiment/1\n" << body;
  return path;
}

}  // namespace dyret::test
