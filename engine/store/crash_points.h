#pragma once

namespace dyret {

/// Exit code of a process ended at a crash point.
inline constexpr int kCrashPointExitCode = 86;

/// A fault-injection hook for the kill tests. With DYRET_STORE_CRASH_AT=N the process ends at
/// once (`_exit`, nothing flushed, as a kill would) just before its N-th store commit; with
/// DYRET_STORE_CRASH_AT=N:after, just after it. Unset (always, outside tests): nothing happens.
class CrashPoints {
 public:
  static void beforeCommit();
  static void afterCommit();
};

}  // namespace dyret
