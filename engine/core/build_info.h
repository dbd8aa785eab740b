#pragma once

#include <string>

namespace dyret {

/// "dyret 0.1.0 (commit abc1234); bullet 3.24, yaml-cpp 0.7.0, ...": the program and the
/// libraries it was built with, for About boxes and --version (no caller includes a library for
/// its version).
std::string buildInfo();

}  // namespace dyret
