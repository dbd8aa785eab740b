#include "engine/core/build_info.h"

namespace dyret {

std::string buildInfo() {
  return std::string("dyret ") + DYRET_VERSION + " (commit " + DYRET_GIT_COMMIT + "); " +
         DYRET_LIBRARY_VERSIONS;
}

}  // namespace dyret
