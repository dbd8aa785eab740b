#include "engine/core/leg.h"

#include <gtest/gtest.h>

namespace dyret {
namespace {

TEST(Leg, OrderAndNamesFollowTheRobot) {
  EXPECT_EQ(legIndex(Leg::kFrontLeft), 0);
  EXPECT_EQ(legIndex(Leg::kBackLeft), 3);
  EXPECT_EQ(legCode(Leg::kBackRight), "BR");
  EXPECT_EQ(legPrefix(Leg::kFrontRight), "fr");
  EXPECT_TRUE(isRightLeg(Leg::kFrontRight));
  EXPECT_TRUE(isRightLeg(Leg::kBackRight));
  EXPECT_FALSE(isRightLeg(Leg::kBackLeft));
  EXPECT_TRUE(isFrontLeg(Leg::kFrontLeft));
  EXPECT_FALSE(isFrontLeg(Leg::kBackLeft));
}

TEST(Leg, ParsesAnyCaseAndRejectsOthers) {
  EXPECT_EQ(parseLeg("fl"), Leg::kFrontLeft);
  EXPECT_EQ(parseLeg("Br"), Leg::kBackRight);
  EXPECT_FALSE(parseLeg("XX").has_value());
  EXPECT_FALSE(parseLeg("").has_value());
}

}  // namespace
}  // namespace dyret
