#include "engine/core/event_kind.h"

#include <array>
#include <utility>

namespace dyret {

namespace {

constexpr std::array<std::pair<EventKind, std::string_view>, 22> kNames = {{
    {EventKind::kStart, "start"},
    {EventKind::kPause, "pause"},
    {EventKind::kFinish, "finish"},
    {EventKind::kResume, "resume"},
    {EventKind::kTakeover, "takeover"},
    {EventKind::kRepair, "repair"},
    {EventKind::kNote, "note"},
    {EventKind::kRetry, "retry"},
    {EventKind::kScoredWorst, "scored_worst"},
    {EventKind::kDiscarded, "discarded"},
    {EventKind::kNoOperator, "no_operator"},
    {EventKind::kAttempt, "attempt"},
    {EventKind::kScored, "scored"},
    {EventKind::kFall, "fall"},
    {EventKind::kScoredFallen, "scored_fallen"},
    {EventKind::kInvalid, "invalid"},
    {EventKind::kCooldown, "cooldown"},
    {EventKind::kLinkRestored, "link_restored"},
    {EventKind::kServosRebooted, "servos_rebooted"},
    {EventKind::kVoltageWarning, "voltage_warning"},
    {EventKind::kEmergencyStop, "emergency_stop"},
    {EventKind::kInterrupted, "interrupted"},
}};

}  // namespace

std::string_view eventKindName(EventKind kind) {
  for (const auto& [k, name] : kNames) {
    if (k == kind) {
      return name;
    }
  }
  return "note";
}

std::optional<EventKind> eventKindNamed(std::string_view name) {
  for (const auto& [k, n] : kNames) {
    if (n == name) {
      return k;
    }
  }
  return std::nullopt;
}

}  // namespace dyret
