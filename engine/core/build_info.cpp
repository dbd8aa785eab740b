#include "engine/core/build_info.h"

namespace dyret {

// The only file compiled with the build's version and commit, so that a new commit recompiles
// this file and not the whole engine.

std::string programVersion() {
  return DYRET_VERSION;
}

std::string gitCommit() {
  return DYRET_GIT_COMMIT;
}

std::string libraryVersions() {
  return DYRET_LIBRARY_VERSIONS;
}

std::string buildInfo() {
  return "dyret " + programVersion() + " (commit " + gitCommit() + "); " + libraryVersions();
}

}  // namespace dyret
