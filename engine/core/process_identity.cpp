#include "engine/core/process_identity.h"

#include <signal.h>
#include <unistd.h>

#include <time.h>

#include <cerrno>
#include <fstream>
#include <sstream>

namespace dyret {

namespace {

std::string firstLine(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

/// Field `index` (1-based, as in proc(5)) of /proc/PID/stat; fields after the command name,
/// which may hold spaces, are counted from its closing parenthesis.
std::string statField(std::int64_t pid, int index) {
  const std::string stat = firstLine("/proc/" + std::to_string(pid) + "/stat");
  const auto close = stat.rfind(')');
  if (close == std::string::npos) {
    return {};
  }
  std::istringstream rest(stat.substr(close + 1));
  std::string field;
  for (int i = 3; i <= index && rest >> field; ++i) {
    if (i == index) {
      return field;
    }
  }
  return {};
}

std::string hostName() {
  char name[256] = {};
  if (gethostname(name, sizeof(name) - 1) != 0) {
    return "unknown-host";
  }
  return name;
}

std::string startOf(std::int64_t pid) {
  const std::string tick = statField(pid, 22);
  if (tick.empty()) {
    return {};
  }
  return firstLine("/proc/sys/kernel/random/boot_id") + ":" + tick;
}

}  // namespace

double secondsSinceProcessStart() {
  const std::string tick = statField(getpid(), 22);  // start time in ticks after boot
  const long ticks_per_s = sysconf(_SC_CLK_TCK);
  timespec now{};
  if (tick.empty() || ticks_per_s <= 0 || clock_gettime(CLOCK_BOOTTIME, &now) != 0) {
    return -1.0;
  }
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec) -
         std::stod(tick) / static_cast<double>(ticks_per_s);
}

ProcessIdentity currentProcess() {
  const std::int64_t pid = getpid();
  return {pid, hostName(), startOf(pid)};
}

ProcessLiveness processLiveness(const ProcessIdentity& process) {
  if (process.host != hostName()) {
    return ProcessLiveness::kOnAnotherHost;
  }
  if (process.pid <= 0 || (kill(static_cast<pid_t>(process.pid), 0) != 0 && errno == ESRCH)) {
    return ProcessLiveness::kGone;
  }
  if (statField(process.pid, 3) == "Z") {
    return ProcessLiveness::kGone;  // killed, not yet reaped
  }
  const std::string start = startOf(process.pid);
  if (!process.start.empty() && !start.empty() && start != process.start) {
    return ProcessLiveness::kGone;  // the pid was reused
  }
  return ProcessLiveness::kRunning;
}

}  // namespace dyret
