#include "engine/store/crash_points.h"

#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <string>

namespace dyret {

namespace {

struct CrashPlan {
  long at{0};  ///< 0: never
  bool after{false};
};

CrashPlan plan() {
  static const CrashPlan parsed = [] {
    CrashPlan p;
    const char* text = std::getenv("DYRET_STORE_CRASH_AT");
    if (text != nullptr) {
      p.at = std::strtol(text, nullptr, 10);
      p.after = std::strstr(text, ":after") != nullptr;
    }
    return p;
  }();
  return parsed;
}

std::atomic<long> g_commits{0};

}  // namespace

void CrashPoints::beforeCommit() {
  const CrashPlan p = plan();
  if (p.at > 0 && !p.after && g_commits + 1 == p.at) {
    _exit(kCrashPointExitCode);
  }
}

void CrashPoints::afterCommit() {
  const CrashPlan p = plan();
  const long n = ++g_commits;
  if (p.at > 0 && p.after && n == p.at) {
    _exit(kCrashPointExitCode);
  }
}

}  // namespace dyret
