#include "engine/core/angles.h"

#include <gtest/gtest.h>

namespace dyret {
namespace {

TEST(WrapAngle, MapsToMinusPiToPi) {
  EXPECT_DOUBLE_EQ(wrapAngle(0.5), 0.5);
  EXPECT_NEAR(wrapAngle(2 * kPi + 0.25), 0.25, 1e-12);
  EXPECT_NEAR(wrapAngle(-2 * kPi - 0.25), -0.25, 1e-12);
  EXPECT_NEAR(wrapAngle(kPi), -kPi, 1e-12);  // [-pi, pi): pi itself maps to -pi
  for (double a = -20.0; a < 20.0; a += 0.37) {
    const double w = wrapAngle(a);
    EXPECT_GE(w, -kPi);
    EXPECT_LT(w, kPi);
    EXPECT_NEAR(std::remainder(a - w, 2 * kPi), 0.0, 1e-9);
  }
}

TEST(Rpm, ConvertsBothWays) {
  EXPECT_NEAR(radPerSecToRpm(2 * kPi), 60.0, 1e-12);
  EXPECT_NEAR(rpmToRadPerSec(60.0), 2 * kPi, 1e-12);
}

}  // namespace
}  // namespace dyret
