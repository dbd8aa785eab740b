#include "engine/core/event_kind.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace dyret {
namespace {

TEST(EventKind, EveryKindHasItsOwnNameAndReadsBack) {
  std::set<std::string> names;
  for (int k = 0; k <= static_cast<int>(EventKind::kInterrupted); ++k) {
    const auto kind = static_cast<EventKind>(k);
    const std::string name(eventKindName(kind));
    EXPECT_TRUE(names.insert(name).second) << name << " is used twice";
    EXPECT_EQ(eventKindNamed(name), kind) << name;
  }
}

TEST(EventKind, TheNamesAreThoseOfExistingRunFiles) {
  // Run files written before the kinds were typed hold these words; they must still read.
  EXPECT_EQ(eventKindNamed("scored_fallen"), EventKind::kScoredFallen);
  EXPECT_EQ(eventKindNamed("emergency_stop"), EventKind::kEmergencyStop);
  EXPECT_EQ(eventKindNamed("scored_worst"), EventKind::kScoredWorst);
  EXPECT_EQ(eventKindNamed("attempt"), EventKind::kAttempt);
  EXPECT_EQ(eventKindNamed("Attempt"), std::nullopt);
  EXPECT_EQ(eventKindNamed(""), std::nullopt);
}

}  // namespace
}  // namespace dyret
