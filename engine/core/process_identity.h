#pragma once

#include <cstdint>
#include <string>

namespace dyret {

/// Who a process is, well enough to tell later whether it still runs: its pid, its host, and
/// when it started (boot id and start tick, so a reused pid is not mistaken for it).
struct ProcessIdentity {
  std::int64_t pid{0};
  std::string host;
  std::string start;
  bool operator==(const ProcessIdentity&) const = default;
};

/// This process.
ProcessIdentity currentProcess();

/// Seconds since the kernel started this process (its exec, loading and linking included), to
/// the kernel's clock tick (10 ms); negative where /proc cannot tell.
double secondsSinceProcessStart();

enum class ProcessLiveness { kRunning, kGone, kOnAnotherHost };

/// Whether the process still runs (a zombie, or another process under the same pid, is gone).
ProcessLiveness processLiveness(const ProcessIdentity& process);

}  // namespace dyret
