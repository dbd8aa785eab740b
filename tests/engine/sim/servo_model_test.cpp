#include "engine/sim/servo_model.h"

#include <gtest/gtest.h>

#include "engine/core/angles.h"

namespace dyret {
namespace {

TEST(ServoModel, TorqueSpeedLine) {
  const ServoModel servo(kMx106, 14.8);
  EXPECT_DOUBLE_EQ(servo.maxTorqueNm(0.0), 10.0);
  const double no_load = rpmToRadPerSec(55.0);
  EXPECT_NEAR(servo.maxTorqueNm(no_load / 2), 5.0, 1e-9);
  EXPECT_NEAR(servo.maxTorqueNm(-no_load / 2), 5.0, 1e-9);
  EXPECT_DOUBLE_EQ(servo.maxTorqueNm(2 * no_load), 0.0);
}

TEST(ServoModel, LowerVoltageIsNeverStronger) {
  for (const ServoSpec* spec : {&kMx64at, &kMx106}) {
    for (double v = 10.0; v < 16.0; v += 0.25) {
      const ServoModel low(*spec, v);
      const ServoModel high(*spec, v + 0.25);
      for (double w = 0.0; w < 10.0; w += 0.5) {
        EXPECT_LE(low.maxTorqueNm(w), high.maxTorqueNm(w)) << spec->name << " " << v << " V " << w;
      }
    }
  }
}

TEST(ServoModel, CurrentAndPower) {
  const ServoModel servo(kMx106, 14.8);
  // k_t = 10 N m / 6.3 A: stall torque draws the stall current (plus idle).
  EXPECT_NEAR(servo.currentA(10.0), 6.3 + ServoModel::kIdleCurrentA, 1e-9);
  EXPECT_NEAR(servo.currentA(-5.0), 3.15 + ServoModel::kIdleCurrentA, 1e-9);
  EXPECT_NEAR(servo.electricalPowerW(0.0), 14.8 * ServoModel::kIdleCurrentA, 1e-9);
}

TEST(ServoThermalModel, HeatsUnderLoadAndCoolsBack) {
  ServoThermalModel model;
  for (int i = 0; i < 6000; ++i) {
    model.advance(3.0, 2.3, 0.1);
  }
  const double hot = model.temperatureC();
  EXPECT_GT(hot, 40.0);
  for (int i = 0; i < 60000; ++i) {
    model.advance(0.0, 2.3, 0.1);
  }
  EXPECT_LT(model.temperatureC(), 26.0);
}

}  // namespace
}  // namespace dyret
