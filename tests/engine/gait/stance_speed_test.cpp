#include "engine/gait/stance_speed.h"

#include <gtest/gtest.h>

#include "tests/support/gait_fixtures.h"

namespace dyret {
namespace {

using test::gaitWithoutWag;

// A foot on the ground for 80 % of the period covers its stroke in that time; the body moves at
// that speed all period long (some foot is always down): stroke x frequency / 0.8.
TEST(StanceSpeed, IsTheStrokeOverTheTimeOnTheGround) {
  const HighLevelGait gait = gaitWithoutWag();
  const double expected = 185.0 * 0.275 / 0.8 * 60.0 / 1000.0;  // 3.816 m/min
  EXPECT_NEAR(stanceSpeedMPerMin(GaitPlanner(gait, Morphology{})), expected, 0.005 * expected);
}

// The controller of January 2018 lifted every foot for 10 % of the period whatever the gait
// said: the same stroke in 90 % of the period.
TEST(StanceSpeed, FollowsTheControllersFixedLift) {
  ControllerRules rules;
  rules.fixed_lift_duration = 0.1;
  const double expected = 185.0 * 0.275 / 0.9 * 60.0 / 1000.0;  // 3.392 m/min
  EXPECT_NEAR(stanceSpeedMPerMin(GaitPlanner(gaitWithoutWag(), Morphology{}, rules)), expected,
              0.005 * expected);
}

TEST(StanceSpeed, ScalesWithFrequencyAndIsTheSameWalkingBack) {
  HighLevelGait gait = gaitWithoutWag();
  const double base = stanceSpeedMPerMin(GaitPlanner(gait, Morphology{}));
  gait.frequency_hz *= 2.0;
  EXPECT_NEAR(stanceSpeedMPerMin(GaitPlanner(gait, Morphology{})), 2.0 * base, 1e-9);
  const ControllerRules rules({}, -30.0);
  EXPECT_NEAR(stanceSpeedMPerMin(GaitPlanner(gait, Morphology{}, rules, WalkDirection::kReverse)),
              2.0 * base, 1e-6);
}

// The wag sways the body and back within a period: it moves the feet under the body but adds no
// distance.
TEST(StanceSpeed, TheWagAddsNoDistance) {
  const double still = stanceSpeedMPerMin(GaitPlanner(gaitWithoutWag(), Morphology{}));
  const double wagging = stanceSpeedMPerMin(GaitPlanner(HighLevelGait{}, Morphology{}));
  EXPECT_NEAR(wagging, still, 0.005 * still);
}

TEST(StanceSpeed, IsZeroForAStepInPlace) {
  HighLevelGait gait = gaitWithoutWag();
  gait.step_length_mm = 0.0;
  EXPECT_NEAR(stanceSpeedMPerMin(GaitPlanner(gait, Morphology{})), 0.0, 1e-9);
}

}  // namespace
}  // namespace dyret
