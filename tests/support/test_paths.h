// Paths the tests use: the bundled resources of this source tree and a scratch folder.
#pragma once

#include <filesystem>
#include <string>

namespace dyret::test {

inline std::filesystem::path resources() {
  return DYRET_RESOURCE_DIR_FOR_TESTS;
}
inline std::filesystem::path bundledUrdf() {
  return resources() / "robots/dyret/dyret.urdf";
}
inline std::filesystem::path gaitPreset(const std::string& name) {
  return resources() / "gaits" / (name + ".yaml");
}

/// A fresh, empty folder for one test.
inline std::filesystem::path scratchDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("dyret-test-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace dyret::test
