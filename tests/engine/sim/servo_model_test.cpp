#include "engine/sim/servo_model.h"

#include <gtest/gtest.h>

#include "engine/core/angles.h"

namespace dyret {
namespace {

TEST(ServoModel, TheMotorReproducesTheDatasheetPoints) {
  // One DC motor per servo type, fitted to both voltages' stall torque, stall current and
  // no-load speed: each datasheet figure within 3 %.
  for (const ServoSpec* spec : {&kMx64at, &kMx106}) {
    for (double v : {12.0, 14.8}) {
      const ServoModel servo(*spec, v);
      EXPECT_NEAR(servo.stallTorqueNm() / spec->stallTorqueNm(v), 1.0, 0.03) << spec->name << v;
      EXPECT_NEAR(servo.noLoadSpeedRadPerS() / rpmToRadPerSec(spec->noLoadRpm(v)), 1.0, 0.03)
          << spec->name << v;
      EXPECT_NEAR(servo.motorCurrentA(servo.stallTorqueNm()) / spec->stallCurrentA(v), 1.0, 0.03)
          << spec->name << v;
    }
  }
}

TEST(ServoModel, TorqueFallsLinearlyWithSpeedAndScalesWithTheSupply) {
  const ServoModel servo(kMx106, 14.8);
  const double stall = servo.stallTorqueNm();
  const double no_load = servo.noLoadSpeedRadPerS();
  EXPECT_NEAR(servo.maxTorqueNm(no_load / 2), stall / 2, 1e-9);
  EXPECT_NEAR(servo.maxTorqueNm(-no_load / 2), stall / 2, 1e-9);
  EXPECT_DOUBLE_EQ(servo.maxTorqueNm(2 * no_load), 0.0);
  // Physics, not the straight line through the datasheet: at 10 V both stall torque and no-load
  // speed are 10 / 14.8 of their 14.8 V values.
  const ServoModel low(kMx106, 10.0);
  EXPECT_NEAR(low.stallTorqueNm(), stall * 10.0 / 14.8, 1e-9);
  EXPECT_NEAR(low.noLoadSpeedRadPerS(), no_load * 10.0 / 14.8, 1e-9);
  // The torque for a given duty scales with the supply too (it did not with the old model).
  EXPECT_NEAR(low.torqueNm(0.1, 0.0), servo.torqueNm(0.1, 0.0) * 10.0 / 14.8, 1e-9);
  // Moving into the motion's direction at full duty: the back-EMF brakes.
  EXPECT_LT(servo.torqueNm(0.0, 1.0), 0.0);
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

TEST(ServoModel, ThePositionLoopIsTheDynamixels) {
  // K_P = 844 / 128 per pulse, 4096 pulses a turn, PWM 885 = 100 %.
  const double one_pulse = 2.0 * 3.14159265358979323846 / 4096.0;
  EXPECT_NEAR(positionLoopDuty(one_pulse, 844.0), 844.0 / 128.0 / 885.0, 1e-12);
  EXPECT_NEAR(positionLoopDuty(-one_pulse, 1024.0), -8.0 / 885.0, 1e-12);
  EXPECT_EQ(positionLoopDuty(1.0, 844.0), 1.0);  // saturated
  EXPECT_EQ(positionLoopDuty(-1.0, 844.0), -1.0);
  // At 15 V an MX-106 at P = 844 is about 50 N m/rad for small errors (the old hand-set figure).
  const ServoModel servo(kMx106, 15.0);
  const double stiffness = servo.torqueNm(positionLoopDuty(0.01, 844.0), 0.0) / 0.01;
  EXPECT_NEAR(stiffness, 50.0, 2.0);
}

TEST(ServoModel, AProtocol1GainGivesTheSameDutyInProtocol2Units) {
  // Protocol 1.0: Kp = P / 8 PWM counts per pulse, output 1023 = 100 %. P = 32 (its factory value)
  // is 4 counts a pulse, 4 / 1023 of full duty.
  const double one_pulse = 2.0 * 3.14159265358979323846 / 4096.0;
  EXPECT_NEAR(positionLoopDuty(one_pulse, protocol2PGainFromProtocol1(32.0)), 4.0 / 1023.0, 1e-12);
  EXPECT_NEAR(protocol2PGainFromProtocol1(86.0), 86.0 * 16.0 * 885.0 / 1023.0, 1e-9);
  EXPECT_EQ(protocol2PGainFromProtocol1(0.0), 0.0);
}

TEST(ServoModel, CurrentAndPower) {
  const ServoModel servo(kMx106, 14.8);
  const double k_t = servo.motor().torque_constant_nm_per_a;
  EXPECT_NEAR(servo.motorCurrentA(-5.0), 5.0 / k_t, 1e-12);
  // The supply sees the motor current for the duty's share of the time.
  EXPECT_NEAR(servo.supplyCurrentA(5.0, 0.25), 0.25 * 5.0 / k_t + ServoModel::kIdleCurrentA, 1e-12);
  EXPECT_NEAR(servo.electricalPowerW(0.0, 0.0), 14.8 * ServoModel::kIdleCurrentA, 1e-9);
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
