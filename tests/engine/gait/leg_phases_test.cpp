#include "engine/gait/leg_phases.h"

#include <gtest/gtest.h>

namespace dyret {
namespace {

TEST(LegPhases, OffsetsForwardAndReverse) {
  EXPECT_DOUBLE_EQ(legPhaseOffset(Leg::kFrontLeft, WalkDirection::kForward), 0.0);
  EXPECT_DOUBLE_EQ(legPhaseOffset(Leg::kFrontRight, WalkDirection::kForward), 0.5);
  EXPECT_DOUBLE_EQ(legPhaseOffset(Leg::kBackRight, WalkDirection::kForward), 0.75);
  EXPECT_DOUBLE_EQ(legPhaseOffset(Leg::kBackLeft, WalkDirection::kForward), 0.25);
  EXPECT_DOUBLE_EQ(legPhaseOffset(Leg::kFrontLeft, WalkDirection::kReverse), 0.75);
  EXPECT_DOUBLE_EQ(legPhaseOffset(Leg::kBackRight, WalkDirection::kReverse), 0.0);
  EXPECT_NEAR(legPhase(Leg::kBackRight, 1.5, WalkDirection::kForward), 0.25, 1e-12);
  EXPECT_NEAR(legPhase(Leg::kFrontLeft, -0.25, WalkDirection::kForward), 0.75, 1e-12);
}

TEST(LegPhases, ForwardLiftOrderIsBrFrBlFlAQuarterApart) {
  const LiftOrder order = liftOrder(0.2, WalkDirection::kForward);
  EXPECT_EQ(order.legs[0], Leg::kBackRight);
  EXPECT_EQ(order.legs[1], Leg::kFrontRight);
  EXPECT_EQ(order.legs[2], Leg::kBackLeft);
  EXPECT_EQ(order.legs[3], Leg::kFrontLeft);
  for (int i = 1; i < 4; ++i) {
    EXPECT_NEAR(order.lift_phase[i] - order.lift_phase[i - 1], 0.25, 1e-12);
  }
  const LiftOrder reverse = liftOrder(0.2, WalkDirection::kReverse);
  // Reverse: FL, BL, FR, BR (cyclically).
  const Leg expected[] = {Leg::kFrontLeft, Leg::kBackLeft, Leg::kFrontRight, Leg::kBackRight};
  int start = 0;
  while (reverse.legs[start] != Leg::kFrontLeft) {
    ++start;
  }
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(reverse.legs[(start + i) % 4], expected[i]);
  }
}

}  // namespace
}  // namespace dyret
