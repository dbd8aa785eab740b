#include "engine/core/resource_paths.h"

#include <cstdlib>
#include <system_error>
#include <vector>

#include "engine/core/error.h"

namespace dyret {

namespace {

std::filesystem::path executableDir() {
  std::error_code error;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path{} : exe.parent_path();
}

}  // namespace

std::filesystem::path resourceDir() {
  std::vector<std::filesystem::path> candidates;
  if (const char* env = std::getenv("DYRET_RESOURCE_DIR"); env != nullptr && *env != '\0') {
    candidates.emplace_back(env);
  }
  if (const auto exe_dir = executableDir(); !exe_dir.empty()) {
    candidates.push_back(exe_dir / ".." / DYRET_INSTALL_RESOURCE_DIR);
  }
  candidates.emplace_back(DYRET_SOURCE_RESOURCE_DIR);

  for (const auto& candidate : candidates) {
    std::error_code error;
    if (std::filesystem::is_directory(candidate / "robots", error)) {
      return std::filesystem::weakly_canonical(candidate, error);
    }
  }
  throw ConfigError(
      "cannot find the workbench resources (set DYRET_RESOURCE_DIR to the "
      "'resources' folder)");
}

std::filesystem::path bundledRobotUrdf() {
  return resourceDir() / "robots" / "dyret" / "dyret.urdf";
}

}  // namespace dyret
