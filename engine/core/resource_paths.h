#pragma once

#include <filesystem>

namespace dyret {

/// The folder holding the bundled robot, gaits and experiment presets. Looked up in this order:
/// the DYRET_RESOURCE_DIR environment variable, the installed share folder next to the running
/// executable (../share/dyret-workbench/resources), the source tree the program was built from.
/// @throws ConfigError when none of them exists.
std::filesystem::path resourceDir();

/// resources/robots/dyret/dyret.urdf.
std::filesystem::path bundledRobotUrdf();

}  // namespace dyret
