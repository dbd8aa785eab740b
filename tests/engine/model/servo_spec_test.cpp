#include "engine/model/servo_spec.h"

#include <gtest/gtest.h>

namespace dyret {
namespace {

TEST(ServoSpec, ReproducesTheDatasheetPoints) {
  EXPECT_DOUBLE_EQ(kMx64at.stallTorqueNm(12.0), 6.0);
  EXPECT_DOUBLE_EQ(kMx64at.stallTorqueNm(14.8), 7.3);
  EXPECT_DOUBLE_EQ(kMx64at.noLoadRpm(14.8), 78.0);
  EXPECT_DOUBLE_EQ(kMx106.noLoadRpm(12.0), 45.0);
  EXPECT_DOUBLE_EQ(kMx106.stallCurrentA(14.8), 6.3);
}

TEST(ServoSpec, LowerVoltageIsNeverStronger) {
  for (const ServoSpec* spec : {&kMx64at, &kMx106}) {
    for (double v = 10.0; v < 16.0; v += 0.1) {
      EXPECT_LE(spec->stallTorqueNm(v), spec->stallTorqueNm(v + 0.1));
      EXPECT_LE(spec->noLoadRpm(v), spec->noLoadRpm(v + 0.1));
      EXPECT_GT(spec->stallTorqueNm(v), 0.0);
    }
  }
  EXPECT_EQ(&servoForJoint(0), &kMx64at);
  EXPECT_EQ(&servoForJoint(2), &kMx106);
}

}  // namespace
}  // namespace dyret
