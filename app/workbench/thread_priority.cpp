#include "app/workbench/thread_priority.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace dyret {

void lowerCurrentThreadPriority(int nice) {
  // On Linux a nice value belongs to a thread (its tid); a failure only costs smoothness.
  const auto tid = static_cast<id_t>(::syscall(SYS_gettid));
  (void)::setpriority(PRIO_PROCESS, tid, nice);
}

}  // namespace dyret
