#include "engine/eval/calibration_fit.h"

#include <gtest/gtest.h>

#include "tests/support/evaluation_fixtures.h"

namespace dyret {
namespace {

/// The base gait measured much slower than the simulation walks it on the lab carpet.
MeasuredWalks slowBaseWalk() {
  MeasuredWalks walks;
  walks.protocol = "p4";
  MeasuredCell cell;
  cell.condition = "carpet";
  cell.label = "base";
  cell.candidate = test::preset("p2-base");
  cell.surface = test::labCarpet().surface;
  cell.voltage_v = 15.0;
  cell.n = 10;
  cell.mean_m_per_min = 2.0;
  cell.min_m_per_min = 1.9;
  cell.max_m_per_min = 2.1;
  walks.cells = {cell};
  return walks;
}

TEST(CalibrationFit, NamesItsParameters) {
  EXPECT_EQ(parseCalibrationParameter("friction"), CalibrationParameter::kFriction);
  EXPECT_EQ(parseCalibrationParameter("contact_stiffness"), CalibrationParameter::kContactStiffness);
  EXPECT_EQ(parseCalibrationParameter("servo_backlash"), CalibrationParameter::kServoBacklash);
  EXPECT_EQ(parseCalibrationParameter("servo_friction"), CalibrationParameter::kServoFriction);
  EXPECT_FALSE(parseCalibrationParameter("gravity"));
}

TEST(CalibrationFit, LowersTheLossAndIsTheSameAtAnyThreadCount) {
  EvaluationEnvironment noisy;
  noisy.noise.enabled = true;
  CalibrationFitOptions options;
  options.fit = {CalibrationParameter::kFriction};
  options.seeds = 2;
  options.max_evaluations = 6;
  options.threads = 1;
  const CalibrationFit one = fitCalibration(test::dyretModel(), slowBaseWalk(), noisy, options);
  options.threads = 2;
  const CalibrationFit two = fitCalibration(test::dyretModel(), slowBaseWalk(), noisy, options);
  EXPECT_EQ(one.calibration, two.calibration);
  EXPECT_EQ(one.loss, two.loss);
  EXPECT_LT(one.loss, one.start_loss);
  EXPECT_GE(one.objective_evaluations, 2);
  EXPECT_LE(one.objective_evaluations, 6);
  ASSERT_TRUE(one.calibration.surfaces.at("lab-carpet").friction);
  EXPECT_NE(*one.calibration.surfaces.at("lab-carpet").friction, test::labCarpet().surface.friction);
  // The loss it reports is the loss of the calibration it returns.
  EXPECT_EQ(calibrationLoss(test::dyretModel(), slowBaseWalk(), noisy, one.calibration, 2, 1),
            one.loss);
}

// `calibrate --from`: the fit begins at a calibration's values and keeps the ones it does not fit.
TEST(CalibrationFit, StartsFromAGivenCalibrationAndKeepsWhatItDoesNotFit) {
  EvaluationEnvironment noisy;
  noisy.noise.enabled = true;
  Calibration start;
  start.robot = "dyret-2018";
  start.surfaces["lab-carpet"].friction = 0.8;
  start.surfaces["lab-carpet"].contact_stiffness_n_per_m = 20000.0;
  start.servo_backlash_rad = 0.003;
  CalibrationFitOptions options;
  options.fit = {CalibrationParameter::kServoFriction};
  options.seeds = 1;
  options.max_evaluations = 3;
  options.start = start;
  const CalibrationFit fit = fitCalibration(test::dyretModel(), slowBaseWalk(), noisy, options);
  Calibration at_start = start;
  at_start.robot = slowBaseWalk().robot.name;
  at_start.servo_friction_nm = 0.0;  // the simulation's own gear friction
  EXPECT_EQ(fit.start_loss,
            calibrationLoss(test::dyretModel(), slowBaseWalk(), noisy, at_start, 1, 1));
  EXPECT_EQ(fit.calibration.surfaces.at("lab-carpet"), start.surfaces.at("lab-carpet"));
  EXPECT_EQ(fit.calibration.servo_backlash_rad, 0.003);
  ASSERT_TRUE(fit.calibration.servo_friction_nm);
  EXPECT_GE(fit.objective_evaluations, 2);  // it stepped away from the start
  EXPECT_LE(fit.loss, fit.start_loss);
}

// A fit walked with the servos' rotors is a calibration of that model: it says so.
TEST(CalibrationFit, AFitWithTheRotorsRecordsThem) {
  EvaluationEnvironment noisy;
  noisy.noise.enabled = true;
  noisy.sim.servo_rotor_inertia = true;
  CalibrationFitOptions options;
  options.fit = {CalibrationParameter::kServoBacklash};
  options.seeds = 1;
  options.max_evaluations = 2;
  const CalibrationFit fit = fitCalibration(test::dyretModel(), slowBaseWalk(), noisy, options);
  EXPECT_EQ(fit.calibration.servo_rotor_inertia, true);
  // Without them the same fit names none.
  noisy.sim.servo_rotor_inertia = false;
  EXPECT_FALSE(fitCalibration(test::dyretModel(), slowBaseWalk(), noisy, options)
                   .calibration.servo_rotor_inertia);
}

}  // namespace
}  // namespace dyret
