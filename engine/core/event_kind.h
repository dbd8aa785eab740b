#pragma once

#include <optional>
#include <string_view>

namespace dyret {

/// What a run's event log records. The run file keeps the names (eventKindName); code compares
/// these values, never the text.
enum class EventKind {
  // The run itself.
  kStart,
  kPause,
  kFinish,
  kResume,
  kTakeover,
  kRepair,
  kNote,
  // An evaluation's failure policy.
  kRetry,
  kScoredWorst,
  kDiscarded,
  kNoOperator,
  // The supervisor of a robot run.
  kAttempt,
  kScored,
  kFall,
  kScoredFallen,
  kInvalid,
  kCooldown,
  kLinkRestored,
  kServosRebooted,
  kVoltageWarning,
  kEmergencyStop,
  kInterrupted,
};

/// The name written to the run file ("scored_fallen").
std::string_view eventKindName(EventKind kind);
/// The kind of a name read from a run file; nullopt for a name this version does not know.
std::optional<EventKind> eventKindNamed(std::string_view name);

}  // namespace dyret
