#include "engine/robot_run/interrupted_attempts.h"

#include <map>

namespace dyret::hw {

std::vector<std::int64_t> recordInterruptedAttempts(RunStore& store,
                                                    const std::vector<std::int64_t>& in_flight,
                                                    Operator& op) {
  // An attempt is open when it is the last thing recorded of its individual.
  std::map<std::int64_t, bool> open;
  for (const StoredEvent& e : store.events()) {
    const std::optional<EventKind> kind = eventKindNamed(e.kind);
    if (kind == EventKind::kAttempt) {
      open[e.individual_id] = true;
    } else if (kind == EventKind::kScored || kind == EventKind::kScoredFallen ||
               kind == EventKind::kDiscarded || kind == EventKind::kInterrupted) {
      open[e.individual_id] = false;
    }
  }
  std::vector<std::int64_t> interrupted;
  for (std::int64_t id : in_flight) {
    if (open[id]) {
      const std::string text = "individual " + std::to_string(id) +
                               " was being evaluated when the run stopped; it is evaluated again "
                               "after the reset";
      store.recordEvent(EventKind::kInterrupted, id, text);
      op.show("resume", text);
      interrupted.push_back(id);
    }
  }
  return interrupted;
}

}  // namespace dyret::hw
