#pragma once

#include <string>

namespace dyret {

/// "dyret 0.1.0 (commit abc1234); bullet 3.24, yaml-cpp 0.7.0, ...": the program and the
/// libraries it was built with, for About boxes and --version (no caller includes a library for
/// its version).
std::string buildInfo();

/// "0.1.0": the program's version, as run files and exported gaits record it.
std::string programVersion();

/// The commit the program was built from ("unknown" outside a git checkout).
std::string gitCommit();

/// "bullet 3.24, yaml-cpp 0.7.0, ...": the libraries the program was built with.
std::string libraryVersions();

}  // namespace dyret
