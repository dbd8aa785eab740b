#include "engine/gait/ground_height.h"

#include <gtest/gtest.h>

namespace dyret {
namespace {

TEST(GroundHeight, RulesFollowTheLegs) {
  const LegExtension shortest{0, 0};
  const LegExtension longest{50, 100};
  EXPECT_DOUBLE_EQ(GroundHeightRule::thesis().heightMm(shortest), -430.0);
  EXPECT_DOUBLE_EQ(GroundHeightRule::thesis().heightMm(longest), -430.0 - 120.0);
  // The robot's 2019 comment: -487.5 at (0, 0), -637.5 at femur 50 / tibia 100.
  EXPECT_DOUBLE_EQ(GroundHeightRule::dyret2019().heightMm(shortest), -487.5);
  EXPECT_DOUBLE_EQ(GroundHeightRule::dyret2019().heightMm(longest), -637.5);
  EXPECT_DOUBLE_EQ(GroundHeightRule::fixed(-470).heightMm(longest), -470.0);
  EXPECT_EQ(GroundHeightRule{}, GroundHeightRule::thesis());
}

}  // namespace
}  // namespace dyret
